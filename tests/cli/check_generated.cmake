# Regenerates one configuration's header into a scratch folder with ftcsynth and compares it
# byte for byte with the committed one in generated/ (CI fails on any drift).
#   cmake -DEXE=ftcsynth -DCONFIG=models/hexa.yaml -DEXPECTED=generated/hexa.hpp -DOUT=dir
#         [-DTHREADS=n] -P ...
# The run's header and JSON report stay in OUT for check_deterministic.cmake (same bytes with
# another thread count).
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
set(thread_args "")
if(DEFINED THREADS)
  set(thread_args --threads "${THREADS}")
endif()
execute_process(COMMAND "${EXE}" --config "${CONFIG}" --quiet ${thread_args} --output-dir "${OUT}"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ftcsynth --config ${CONFIG} exited with ${rc}")
endif()
get_filename_component(name "${EXPECTED}" NAME)
execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${OUT}/${name}" "${EXPECTED}"
                RESULT_VARIABLE diff)
if(NOT diff EQUAL 0)
  message(FATAL_ERROR "${EXPECTED} is out of date: regenerate it with "
                      "`build/ftcsynth --config ${CONFIG}` and commit it (fresh copy in ${OUT})")
endif()
