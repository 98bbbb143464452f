# Runs `odyn check` on a bad model file and checks the exit code (3, bad input) and that the
# message matches the expectation written in the file's first line:
#   # expect: <regular expression>
file(STRINGS "${MODEL}" first LIMIT_COUNT 1)
string(REGEX REPLACE "^# expect: " "" expected "${first}")
execute_process(COMMAND "${ODYN}" check "${MODEL}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 3)
  message(FATAL_ERROR "expected exit code 3 (bad input), got '${rc}'\n${out}${err}")
endif()
if(NOT err MATCHES "${expected}")
  message(FATAL_ERROR "message does not match\n  expected: ${expected}\n  got:      ${err}")
endif()
message(STATUS "ok: ${err}")
