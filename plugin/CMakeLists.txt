# The bioloco library: one concept per file, folders by architecture layer.
file(GLOB_RECURSE BIOLOCO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bioloco/*.cpp)
# render/ (VTK scenes, charts, movies) is built only with VTK.
if(NOT BIOLOCO_WITH_VTK)
  list(FILTER BIOLOCO_SOURCES EXCLUDE REGEX "/bioloco/render/")
endif()
file(GLOB_RECURSE BIOLOCO_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bioloco/*.h)

add_library(bioloco SHARED ${BIOLOCO_SOURCES} ${BIOLOCO_HEADERS})
add_library(bioloco::bioloco ALIAS bioloco)
target_include_directories(bioloco PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(bioloco
  PUBLIC SimTKsimbody SimTKmath SimTKcommon Eigen3::Eigen Threads::Threads
  PRIVATE Ceres::ceres yaml-cpp)
target_compile_options(bioloco PRIVATE -Wall -Wextra -Wno-unused-parameter)
# Debian's Simbody 3.7 is built without NDEBUG, and the layout of SimTK::CacheEntryInfo (StateImpl.h) depends
# on NDEBUG: code that includes Simbody headers with -DNDEBUG (CMake's Release default) corrupts the heap in
# System::realizeTopology(). Every target that links bioloco therefore compiles with NDEBUG as Simbody was built:
# undefined for Debian's library, defined for the optimized build (BIOLOCO_FAST_SIMBODY_PREFIX).
if(BIOLOCO_SIMBODY_NDEBUG)
  target_compile_options(bioloco PUBLIC -DNDEBUG)
else()
  target_compile_options(bioloco PUBLIC -UNDEBUG)
endif()
if(BIOLOCO_WITH_VTK)
  target_link_libraries(bioloco PRIVATE ${VTK_LIBRARIES})
  target_compile_definitions(bioloco PUBLIC BIOLOCO_WITH_VTK=1)
  vtk_module_autoinit(TARGETS bioloco MODULES ${VTK_LIBRARIES})
endif()
set_target_properties(bioloco PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

install(TARGETS bioloco EXPORT biolocoTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/bioloco DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h")
install(EXPORT biolocoTargets NAMESPACE bioloco:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bioloco)

include(CMakePackageConfigHelpers)
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/biolocoConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/biolocoConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bioloco)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/biolocoConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/biolocoConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/biolocoConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bioloco)
