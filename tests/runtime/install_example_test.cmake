# ctest script: install the runtime into a fresh prefix and build/run the example out of tree.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()
run(${CMAKE_COMMAND} -S ${RUNTIME_SOURCE_DIR} -B ${WORK_DIR}/runtime-build
    -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_INSTALL_PREFIX=${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} --install ${WORK_DIR}/runtime-build)
if(NOT EXISTS ${WORK_DIR}/prefix/lib/cmake/ftc_runtime/ftc_runtimeConfig.cmake)
  message(FATAL_ERROR "ftc_runtimeConfig.cmake was not installed")
endif()
run(${CMAKE_COMMAND} -S ${EXAMPLE_SOURCE_DIR} -B ${WORK_DIR}/example-build
    -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix
    -DFTC_AIRFRAME_HEADER=${AIRFRAME_HEADER} -DFTC_AIRFRAME_NAMESPACE=${AIRFRAME_NAMESPACE})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/example-build)
run(${WORK_DIR}/example-build/hover_fault)
