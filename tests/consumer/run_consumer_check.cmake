# Installs the build tree into WORK_DIR/prefix, then builds and runs the consumer project against it.
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BIOLOCO_BINARY_DIR} --prefix ${WORK_DIR}/prefix
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${WORK_DIR}/build -G ${CMAKE_GENERATOR}
  -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the consumer project failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the consumer project failed (${rc})")
endif()
execute_process(COMMAND ${WORK_DIR}/build/bioloco_consumer RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the consumer program failed (${rc})")
endif()
if(NOT out MATCHES "consumer ok")
  message(FATAL_ERROR "the consumer program did not report success")
endif()

# The installed Python module imports from its install folder and loads the installed library next to it.
if(PYTHON_EXECUTABLE)
  set(module_dir ${WORK_DIR}/prefix/${PYTHON_MODULE_DIR})
  execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${module_dir} ${PYTHON_EXECUTABLE} -c
    "import bioloco, os; print('python module', bioloco.__file__); assert bioloco.__file__.startswith('${module_dir}'); m = bioloco.Model('${CONSUMER_SOURCE_DIR}/../../models/gh2010_walker.yaml'); print('python ok', m.total_mass_kg)"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${out}${err}")
  if(NOT rc EQUAL 0 OR NOT out MATCHES "python ok")
    message(FATAL_ERROR "the installed Python module did not import (${rc})")
  endif()
endif()
