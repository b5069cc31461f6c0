# Runs aqmesh with a metric array that does not exist and checks that it fails without leaving the
# output file (or its temporary) behind.
file(REMOVE "${OUT}" "${OUT}.part")
execute_process(COMMAND "${AQMESH}" "${INPUT}" --packed "${OUT}" --tensors NoSuchArray
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if (rc EQUAL 0)
  message(FATAL_ERROR "aqmesh succeeded on a missing array")
endif ()
if (EXISTS "${OUT}" OR EXISTS "${OUT}.part")
  message(FATAL_ERROR "aqmesh left an output file behind after an error")
endif ()
message(STATUS "failed as expected (${rc}): ${err}")
