# The `bioloco` Python extension module (pybind11 from Debian: pybind11-dev, python3-numpy; tools/setup.sh).
# Built into build/tools/python/, so `PYTHONPATH=build/tools/python python3 -c "import bioloco"` works without
# installing; `cmake --install` puts it into <prefix>/lib/python3/dist-packages next to the library.
# Python and pybind11 are found by the top-level CMakeLists.txt.

file(GLOB BIOLOCO_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(bioloco_python MODULE ${BIOLOCO_PYTHON_SOURCES})
set_target_properties(bioloco_python PROPERTIES
  OUTPUT_NAME bioloco
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  # Found next to the library both in the build tree and installed (<prefix>/lib/python3/dist-packages → <prefix>/lib).
  BUILD_RPATH "$<TARGET_FILE_DIR:bioloco>"
  INSTALL_RPATH "$ORIGIN/../..")
target_link_libraries(bioloco_python PRIVATE bioloco)
target_compile_options(bioloco_python PRIVATE -Wall -Wextra -Wno-unused-parameter)
set(BIOLOCO_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages" CACHE STRING
    "Where cmake --install puts the bioloco Python module (relative to the prefix)")
install(TARGETS bioloco_python LIBRARY DESTINATION ${BIOLOCO_PYTHON_INSTALL_DIR})
