# The `bioloco` command-line program: one executable, one file per subcommand.
file(GLOB BIOLOCO_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bioloco/*.cpp)
add_executable(bioloco_cli ${BIOLOCO_CLI_SOURCES})
set_target_properties(bioloco_cli PROPERTIES OUTPUT_NAME bioloco)
target_link_libraries(bioloco_cli PRIVATE bioloco)
target_compile_options(bioloco_cli PRIVATE -Wall -Wextra -Wno-unused-parameter)
if(MPI_CXX_FOUND)
  target_link_libraries(bioloco_cli PRIVATE MPI::MPI_CXX)
  target_compile_definitions(bioloco_cli PRIVATE BIOLOCO_WITH_MPI=1)
endif()
install(TARGETS bioloco_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

file(GLOB BIOLOCO_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
foreach(src ${BIOLOCO_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE bioloco)
  target_compile_definitions(${name} PRIVATE BIOLOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# The `bioloco` Python module (tools/python, docs/python.md).
if(BIOLOCO_WITH_PYTHON)
  add_subdirectory(python)
endif()
