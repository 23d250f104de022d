# Determinism of `ftcsynth --config` (docs/decisions.md): runs the configuration again with
# THREADS threads into OUT and compares every file of an earlier run's folder FIRST (the header
# and the JSON report, written there by check_generated.cmake with another thread count) byte
# for byte with the new one. Fails naming the file that differs.
#   cmake -DEXE=ftcsynth -DCONFIG=models/hexa.yaml -DFIRST=dir1 -DOUT=dir2 -DTHREADS=1 -P ...
foreach(v EXE CONFIG FIRST OUT THREADS)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "check_deterministic.cmake: -D${v}=... is required")
  endif()
endforeach()
file(GLOB first_files RELATIVE "${FIRST}" "${FIRST}/*")
if(NOT first_files)
  message(FATAL_ERROR "no outputs of the first run in ${FIRST} (run generated_*_up_to_date first)")
endif()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
execute_process(COMMAND "${EXE}" --config "${CONFIG}" --quiet --threads "${THREADS}"
                        --output-dir "${OUT}"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ftcsynth --config ${CONFIG} --threads ${THREADS} exited with ${rc}")
endif()
file(GLOB second_files RELATIVE "${OUT}" "${OUT}/*")
list(SORT first_files)
list(SORT second_files)
if(NOT first_files STREQUAL second_files)
  message(FATAL_ERROR "the runs wrote different files: '${first_files}' and '${second_files}'")
endif()
foreach(f ${first_files})
  execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${FIRST}/${f}" "${OUT}/${f}"
                  RESULT_VARIABLE diff)
  if(NOT diff EQUAL 0)
    message(FATAL_ERROR "${f} differs between two runs of ${CONFIG} (threads: first run vs "
                        "${THREADS}): diff ${FIRST}/${f} ${OUT}/${f}")
  endif()
endforeach()
list(LENGTH first_files n)
message(STATUS "${n} files identical across the two runs: ${first_files}")
