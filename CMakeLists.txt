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

include(GNUInstallDirs)

find_package(Simbody 3.7 REQUIRED)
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

add_subdirectory(plugin)
add_subdirectory(tools)

if(BIOLOCO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
