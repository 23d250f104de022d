# Regenerates one configuration's header into a scratch folder with ftcsynth and compares it
# byte for byte with the committed one in generated/ (CI fails on any drift).
#   cmake -DEXE=ftcsynth -DCONFIG=models/hexa.yaml -DEXPECTED=generated/hexa.hpp -DOUT=dir -P ...
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
execute_process(COMMAND "${EXE}" --config "${CONFIG}" --quiet --output-dir "${OUT}"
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
