# Runs one model file with PECE and with IDA and compares the two runs' channels.
#   -DODYN= -DCOMPARE= -DMODEL= -DSTEM= -DOUT= -DCHANNELS="a=tol;..."
foreach(integ pece ida)
  execute_process(COMMAND "${ODYN}" run "${MODEL}" -o "${OUT}/${integ}" --integrator ${integ} --quiet RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "odyn run ${MODEL} --integrator ${integ} exited with ${rc}")
  endif()
endforeach()
execute_process(COMMAND "${COMPARE}" "${OUT}/pece/${STEM}.csv" "${OUT}/ida/${STEM}.csv" ${CHANNELS} RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "PECE and IDA results of ${MODEL} differ")
endif()
