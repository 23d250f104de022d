# Runs ftccodegen with ARGS (separated by |) and checks the documented bad-input contract: exit status
# 2 and exactly one line on stderr matching EXPECT (a regular expression).
#   cmake -DTOOL=<ftccodegen> "-DARGS=a|b|c" -DEXPECT=<regex> -P tool_exit_test.cmake
string(REPLACE "|" ";" args "${ARGS}")
execute_process(COMMAND "${TOOL}" ${args} RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "ftccodegen: expected exit 2, got '${rc}'; stderr: ${err}")
endif()
string(REGEX MATCHALL "\n" newlines "${err}")
list(LENGTH newlines n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "ftccodegen: expected one line on stderr, got ${n}: ${err}")
endif()
if(NOT err MATCHES "${EXPECT}")
  message(FATAL_ERROR "ftccodegen: stderr '${err}' does not match '${EXPECT}'")
endif()
