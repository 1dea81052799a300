# bioloco: biologically-based locomotion controllers on Simbody.
# Debian 12 packages only (see tools/setup.sh). VTK 9.1's Debian config needs the C language enabled
# and MPI found before VTK.
cmake_minimum_required(VERSION 3.20)
project(bioloco VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BIOLOCO_BUILD_TESTS "Build the GoogleTest suite" ON)
option(BIOLOCO_WITH_MPI "Build MPI support into the optimizer" ON)
option(BIOLOCO_WITH_VTK "Build VTK rendering and plots" ON)
option(BIOLOCO_WITH_PYTHON "Build the bioloco Python module (tools/python; required unless turned off)" ON)

include(GNUInstallDirs)

# Simbody: Debian's libsimbody-dev (built without NDEBUG) unless BIOLOCO_FAST_SIMBODY_PREFIX names an optimized
# Simbody 3.7 built by tools/build_fast_simbody.sh (-O3 -DNDEBUG; tools/build.sh --fast-simbody; docs/benchmarks.md).
set(BIOLOCO_FAST_SIMBODY_PREFIX "" CACHE PATH
    "Prefix of an optimized Simbody 3.7 from tools/build_fast_simbody.sh; empty: Debian's libsimbody-dev")
if(NOT "${BIOLOCO_FAST_SIMBODY_PREFIX}" STREQUAL "${BIOLOCO_SIMBODY_PREFIX_USED}")
  unset(Simbody_DIR CACHE)  # another Simbody than the cached one
  set(BIOLOCO_SIMBODY_PREFIX_USED "${BIOLOCO_FAST_SIMBODY_PREFIX}" CACHE INTERNAL "")
endif()
if(BIOLOCO_FAST_SIMBODY_PREFIX)
  if(NOT EXISTS "${BIOLOCO_FAST_SIMBODY_PREFIX}/share/bioloco-fast-simbody.txt")
    message(FATAL_ERROR "BIOLOCO_FAST_SIMBODY_PREFIX=${BIOLOCO_FAST_SIMBODY_PREFIX} holds no Simbody built by "
                        "tools/build_fast_simbody.sh (no share/bioloco-fast-simbody.txt): run that script first")
  endif()
  find_package(Simbody 3.7 REQUIRED CONFIG PATHS "${BIOLOCO_FAST_SIMBODY_PREFIX}" NO_DEFAULT_PATH)
  # Simbody's compiled layout depends on NDEBUG (plugin/CMakeLists.txt): this build has it, so bioloco and every
  # consumer compile with it; installed binaries keep the prefix in their RUNPATH, since the Debian library has the
  # same soname.
  set(BIOLOCO_SIMBODY_NDEBUG ON)
  set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)
  file(STRINGS "${BIOLOCO_FAST_SIMBODY_PREFIX}/share/bioloco-fast-simbody.txt" _fast_simbody LIMIT_COUNT 1)
  message(STATUS "bioloco: optimized Simbody from ${BIOLOCO_FAST_SIMBODY_PREFIX} (${_fast_simbody})")
else()
  find_package(Simbody 3.7 REQUIRED)
  set(BIOLOCO_SIMBODY_NDEBUG OFF)
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
if(BIOLOCO_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(BIOLOCO_WITH_VTK)
  find_package(VTK COMPONENTS
    RenderingCore RenderingOpenGL2 RenderingFreeType InteractionStyle IOImage IOXML
    ChartsCore ViewsContext2D RenderingContext2D RenderingContextOpenGL2 FiltersSources CommonColor
    FiltersCore IOMovie IOOggTheora RenderingAnnotation)
  if(NOT VTK_FOUND)
    message(WARNING "VTK not found: rendering and plots are disabled")
    set(BIOLOCO_WITH_VTK OFF)
  endif()
endif()
if(BIOLOCO_WITH_PYTHON)
  # The Python module (tools/python). Debian's interpreter is the one tools/setup.sh equips with numpy and pytest;
  # another python3 earlier on PATH (e.g. a pyenv shim) usually has neither, so it is used only when named:
  # -DPython3_EXECUTABLE=/path/to/python3.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the bioloco module and its tests")
  endif()
  find_package(Python3 3.9 COMPONENTS Interpreter Development.Module NumPy)
  if(NOT Python3_FOUND)
    message(FATAL_ERROR "The bioloco Python module needs Python 3 with its headers and NumPy (python3-dev, "
                        "python3-numpy): run `bash tools/setup.sh` as root, or configure with -DBIOLOCO_WITH_PYTHON=OFF")
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "pybind11 not found (Debian package pybind11-dev): run `bash tools/setup.sh` as root, or "
                        "configure with -DBIOLOCO_WITH_PYTHON=OFF")
  endif()
  if(BIOLOCO_BUILD_TESTS)
    execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE BIOLOCO_PYTEST_MISSING
                    OUTPUT_QUIET ERROR_QUIET)
    if(BIOLOCO_PYTEST_MISSING)
      message(FATAL_ERROR "${Python3_EXECUTABLE} has no pytest (Debian package python3-pytest), which the Python "
                          "tests need: run `bash tools/setup.sh` as root")
    endif()
  endif()
endif()

add_subdirectory(plugin)
add_subdirectory(tools)

if(BIOLOCO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
