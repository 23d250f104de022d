# Regenerates (MODE=update) or checks (MODE=check) the ftccodegen headers of generated/manifest.txt.
#   cmake -DTOOL=<ftccodegen> -DSOURCE_DIR=<repo> -DMODE=check -DWORK_DIR=<tmp> -P this_file
# check: writes each header into WORK_DIR and compares it byte for byte with generated/NAME.hpp;
# any difference (or a missing header) fails, naming the header and the fix.
foreach(v TOOL SOURCE_DIR MODE)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "generated_headers.cmake: -D${v}=... is required")
  endif()
endforeach()
if(MODE STREQUAL "check")
  if(NOT DEFINED WORK_DIR)
    message(FATAL_ERROR "generated_headers.cmake: -DWORK_DIR=... is required for MODE=check")
  endif()
  file(REMOVE_RECURSE "${WORK_DIR}")
  file(MAKE_DIRECTORY "${WORK_DIR}")
  set(out_dir "${WORK_DIR}")
elseif(MODE STREQUAL "update")
  set(out_dir "${SOURCE_DIR}/generated")
else()
  message(FATAL_ERROR "generated_headers.cmake: MODE must be check or update")
endif()

include("${CMAKE_CURRENT_LIST_DIR}/../cmake/ftc_generated.cmake")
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
    execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files
                            "${out_dir}/${name}.hpp" "${SOURCE_DIR}/generated/${name}.hpp"
                    RESULT_VARIABLE same)
    if(NOT same EQUAL 0)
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
