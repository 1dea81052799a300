# GoogleTest suite, one executable, registered with CTest test by test.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE BIOLOCO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp)
add_executable(bioloco_tests ${BIOLOCO_TEST_SOURCES})
target_link_libraries(bioloco_tests PRIVATE bioloco GTest::gtest GTest::gtest_main)
target_compile_definitions(bioloco_tests PRIVATE
  BIOLOCO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BIOLOCO_BINARY_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(bioloco_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

# The installed package works for a consumer: install into a scratch prefix, then configure, build and run
# a tiny project that links bioloco::bioloco through find_package(bioloco).
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBIOLOCO_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${PROJECT_BINARY_DIR}/consumer_check
    -DCMAKE_GENERATOR=${CMAKE_GENERATOR}
    "-DPYTHON_EXECUTABLE=$<$<BOOL:${BIOLOCO_WITH_PYTHON}>:${Python3_EXECUTABLE}>"
    -DPYTHON_MODULE_DIR=${BIOLOCO_PYTHON_INSTALL_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_check.cmake)

# The binaries load the Simbody they were compiled for (Debian's or the optimized build: the same soname).
add_test(NAME simbody_library_loaded
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/support/simbody_loaded.sh $<TARGET_FILE:bioloco_cli>
    "${BIOLOCO_FAST_SIMBODY_PREFIX}")

# Distributed optimization: 2 MPI ranks give the same result as 2 threads (Open MPI, --oversubscribe).
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  add_test(NAME optimize_mpi_matches_threads
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/optimization/mpi_matches_threads.sh
      $<TARGET_FILE:bioloco_cli> ${MPIEXEC_EXECUTABLE} ${PROJECT_BINARY_DIR}/test_output/mpi)
  set_tests_properties(optimize_mpi_matches_threads PROPERTIES TIMEOUT 300)
  # A SIGTERM to mpiexec stops every rank cleanly (exit 130, a checkpoint); --resume finishes as a straight run.
  add_test(NAME optimize_mpi_stop_resumes
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/optimization/mpi_stop_resumes.sh
      $<TARGET_FILE:bioloco_cli> ${MPIEXEC_EXECUTABLE} ${PROJECT_BINARY_DIR}/test_output/mpi_stop)
  set_tests_properties(optimize_mpi_stop_resumes PROPERTIES TIMEOUT 300)
endif()

# The Python module's tests (tests/python, pytest): importable from the build tree, the CLI next to it to compare.
if(BIOLOCO_WITH_PYTHON)
  add_test(NAME python_module
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_module PROPERTIES
    ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:bioloco_python>;BIOLOCO_CLI=$<TARGET_FILE:bioloco_cli>;PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 300)
endif()
