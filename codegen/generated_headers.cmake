# Regenerates the committed headers of generated/ and compares them, byte for byte, in one of
# four modes (the list of headers: generated/manifest.txt, read by codegen/ftc_generated.cmake):
#
#   MODE=update         the ftccodegen lines: rewrite generated/NAME.hpp (the
#                       regenerate_generated_headers target; review the diff, then commit)
#     cmake -DMODE=update -DTOOL=<ftccodegen> -DSOURCE_DIR=<repo> -P this_file
#   MODE=check          the ftccodegen lines: write each header into WORK_DIR and compare it with
#                       generated/NAME.hpp (ctest codegen_generated_up_to_date)
#     cmake -DMODE=check -DTOOL=<ftccodegen> -DSOURCE_DIR=<repo> -DWORK_DIR=<tmp> -P this_file
#   MODE=config         one `NAME CONFIG` line: run `ftcsynth --config CONFIG` into OUT and compare
#                       its header with EXPECTED (ctest generated_NAME_up_to_date). The run's
#                       header and JSON report stay in OUT for MODE=deterministic.
#     cmake -DMODE=config -DEXE=<ftcsynth> -DCONFIG=models/hexa.yaml
#           -DEXPECTED=generated/hexa.hpp -DOUT=<dir> [-DTHREADS=n] -P this_file
#   MODE=deterministic  run the configuration again with THREADS threads into OUT and compare
#                       every file of the earlier run's folder FIRST with the new one
#                       (docs/decisions.md, determinism; ctest generated_NAME_deterministic)
#     cmake -DMODE=deterministic -DEXE=<ftcsynth> -DCONFIG=models/hexa.yaml -DFIRST=<dir1>
#           -DOUT=<dir2> -DTHREADS=1 -P this_file
# Any difference (or a missing file, or a tool that fails) is a FATAL_ERROR naming the file and
# the fix.

function(require)
  foreach(v ${ARGN})
    if(NOT DEFINED ${v})
      message(FATAL_ERROR "generated_headers.cmake: MODE=${MODE} needs -D${v}=...")
    endif()
  endforeach()
endfunction()

# same_bytes(A B RESULT): RESULT is TRUE when files A and B are byte for byte the same.
function(same_bytes a b result)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${a}" "${b}" RESULT_VARIABLE rc)
  if(rc EQUAL 0)
    set(${result} TRUE PARENT_SCOPE)
  else()
    set(${result} FALSE PARENT_SCOPE)
  endif()
endfunction()

# run_config(THREADS_OR_EMPTY): `ftcsynth --config CONFIG --quiet` into a fresh OUT.
function(run_config threads)
  file(REMOVE_RECURSE "${OUT}")
  file(MAKE_DIRECTORY "${OUT}")
  set(thread_args "")
  if(NOT threads STREQUAL "")
    set(thread_args --threads "${threads}")
  endif()
  execute_process(COMMAND "${EXE}" --config "${CONFIG}" --quiet ${thread_args} --output-dir "${OUT}"
                  RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "ftcsynth --config ${CONFIG} ${thread_args} exited with ${rc}")
  endif()
endfunction()

if(NOT DEFINED MODE)
  message(FATAL_ERROR "generated_headers.cmake: -DMODE=update|check|config|deterministic is required")
endif()

if(MODE STREQUAL "update" OR MODE STREQUAL "check")
  require(TOOL SOURCE_DIR)
  if(MODE STREQUAL "check")
    require(WORK_DIR)
    file(REMOVE_RECURSE "${WORK_DIR}")
    file(MAKE_DIRECTORY "${WORK_DIR}")
    set(out_dir "${WORK_DIR}")
  else()
    set(out_dir "${SOURCE_DIR}/generated")
  endif()
  include("${CMAKE_CURRENT_LIST_DIR}/ftc_generated.cmake")
  ftc_generated_headers(manifest "${SOURCE_DIR}")
  set(failed "")
  set(count 0)
  foreach(name IN LISTS manifest_CODEGEN_NAMES)
    set(airframe "${manifest_${name}_AIRFRAME}")
    set(gains "${manifest_${name}_GAINS}")
    execute_process(
      COMMAND "${TOOL}" --airframe "${SOURCE_DIR}/${airframe}" --gains "${SOURCE_DIR}/${gains}"
              --name "${name}" --out "${out_dir}/${name}.hpp"
      RESULT_VARIABLE rc ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(SEND_ERROR "ftccodegen failed for ${name} (exit ${rc}): ${err}")
      list(APPEND failed "${name}")
      continue()
    endif()
    math(EXPR count "${count} + 1")
    if(MODE STREQUAL "check")
      same_bytes("${out_dir}/${name}.hpp" "${SOURCE_DIR}/generated/${name}.hpp" same)
      if(NOT same)
        message(SEND_ERROR
          "generated/${name}.hpp is not what ftccodegen makes from ${airframe} and ${gains}.\n"
          "  diff: diff ${SOURCE_DIR}/generated/${name}.hpp ${out_dir}/${name}.hpp\n"
          "  fix:  cmake --build <build> --target regenerate_generated_headers, review, commit")
        list(APPEND failed "${name}")
      endif()
    endif()
  endforeach()
  if(failed)
    message(FATAL_ERROR "generated headers: ${failed}")
  endif()
  message(STATUS "generated headers (${MODE}): ${count} ok")

elseif(MODE STREQUAL "config")
  require(EXE CONFIG EXPECTED OUT)
  if(DEFINED THREADS)
    run_config("${THREADS}")
  else()
    run_config("")
  endif()
  get_filename_component(name "${EXPECTED}" NAME)
  same_bytes("${OUT}/${name}" "${EXPECTED}" same)
  if(NOT same)
    message(FATAL_ERROR "${EXPECTED} is out of date: regenerate it with "
                        "`build/ftcsynth --config ${CONFIG}` and commit it (fresh copy in ${OUT})")
  endif()

elseif(MODE STREQUAL "deterministic")
  require(EXE CONFIG FIRST OUT THREADS)
  file(GLOB first_files RELATIVE "${FIRST}" "${FIRST}/*")
  if(NOT first_files)
    message(FATAL_ERROR "no outputs of the first run in ${FIRST} (run generated_*_up_to_date first)")
  endif()
  run_config("${THREADS}")
  file(GLOB second_files RELATIVE "${OUT}" "${OUT}/*")
  list(SORT first_files)
  list(SORT second_files)
  if(NOT first_files STREQUAL second_files)
    message(FATAL_ERROR "the runs wrote different files: '${first_files}' and '${second_files}'")
  endif()
  foreach(f ${first_files})
    same_bytes("${FIRST}/${f}" "${OUT}/${f}" same)
    if(NOT same)
      message(FATAL_ERROR "${f} differs between two runs of ${CONFIG} (threads: first run vs "
                          "${THREADS}): diff ${FIRST}/${f} ${OUT}/${f}")
    endif()
  endforeach()
  list(LENGTH first_files n)
  message(STATUS "${n} files identical across the two runs: ${first_files}")

else()
  message(FATAL_ERROR "generated_headers.cmake: MODE must be update, check, config or deterministic")
endif()
