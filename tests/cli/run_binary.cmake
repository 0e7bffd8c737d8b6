# Runs the real dpcheck binary and checks its exit status and streams, for the ctests that
# exercise main() rather than run_cli.
#   -DEXE=path -DARGS="a;b" -DEXPECT_STATUS=N [-DEXPECT_STDOUT_REGEX=re] [-DEXPECT_EMPTY_STDOUT=ON]
#   [-DEXPECT_STDERR_LINES=N] [-DEXPECT_STDERR_REGEX=re]
execute_process(COMMAND "${EXE}" ${ARGS} RESULT_VARIABLE status OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT status EQUAL EXPECT_STATUS)
  message(FATAL_ERROR "dpcheck ${ARGS}: status ${status}, expected ${EXPECT_STATUS}\nstderr: ${err}")
endif()
if(EXPECT_EMPTY_STDOUT AND NOT out STREQUAL "")
  message(FATAL_ERROR "dpcheck ${ARGS}: stdout should be empty, got: ${out}")
endif()
if(DEFINED EXPECT_STDOUT_REGEX AND NOT out MATCHES "${EXPECT_STDOUT_REGEX}")
  message(FATAL_ERROR "dpcheck ${ARGS}: stdout '${out}' does not match '${EXPECT_STDOUT_REGEX}'")
endif()
if(DEFINED EXPECT_STDERR_LINES)
  string(REGEX MATCHALL "\n" newlines "${err}")
  list(LENGTH newlines n)
  if(NOT n EQUAL EXPECT_STDERR_LINES OR (n GREATER 0 AND NOT err MATCHES "\n$"))
    message(FATAL_ERROR "dpcheck ${ARGS}: ${n} stderr lines, expected ${EXPECT_STDERR_LINES}: ${err}")
  endif()
endif()
if(DEFINED EXPECT_STDERR_REGEX AND NOT err MATCHES "${EXPECT_STDERR_REGEX}")
  message(FATAL_ERROR "dpcheck ${ARGS}: stderr '${err}' does not match '${EXPECT_STDERR_REGEX}'")
endif()
