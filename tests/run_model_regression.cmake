# Runs a model file through the odyn binary, then compares channels with a reference file.
#   -DODYN= -DCOMPARE= -DMODEL= -DOUT= -DNAME= -DREFERENCE= -DCHANNELS="a=tol;b=tol" [-DOPTIONS="..."]
separate_arguments(opts UNIX_COMMAND "${OPTIONS}")
execute_process(COMMAND "${ODYN}" run "${MODEL}" -o "${OUT}" --quiet ${opts} RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "odyn run ${MODEL} exited with ${rc}")
endif()
execute_process(COMMAND "${COMPARE}" "${OUT}/${NAME}.csv" "${REFERENCE}" ${CHANNELS} RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "results of ${MODEL} differ from ${REFERENCE}")
endif()
