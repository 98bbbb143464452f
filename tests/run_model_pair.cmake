# Runs two model files that describe the same system and compares channels of the two runs.
#   -DODYN= -DCOMPARE= -DMODEL_A= -DNAME_A= -DMODEL_B= -DNAME_B= -DOUT= -DCHANNELS="a=tol;..." [-DOPTIONS="..."]
separate_arguments(opts UNIX_COMMAND "${OPTIONS}")
foreach(m A B)
  execute_process(COMMAND "${ODYN}" run "${MODEL_${m}}" -o "${OUT}" --quiet ${opts} RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "odyn run ${MODEL_${m}} exited with ${rc}")
  endif()
endforeach()
execute_process(COMMAND "${COMPARE}" "${OUT}/${NAME_A}.csv" "${OUT}/${NAME_B}.csv" ${CHANNELS} RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "${MODEL_A} and ${MODEL_B} differ")
endif()
