# Installs odyn from BUILD_DIR into a scratch prefix, then configures, builds and runs the
# consumer project against it.
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "install failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${WORK_DIR}/build" -G Ninja
                        "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}"
                        "-DCMAKE_EXE_LINKER_FLAGS=${LINK_FLAGS}"
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "consumer configure failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK_DIR}/build" RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "consumer build failed: ${rc}")
endif()
execute_process(COMMAND "${WORK_DIR}/build/consumer" RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "consumer run failed: ${rc}")
endif()
execute_process(COMMAND "${WORK_DIR}/build/consumer_modelfile" "${MODEL_FILE}" RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "model-file consumer run failed: ${rc}")
endif()
# The exported targets name no library file of the build machine (issue 11).
file(GLOB exported "${WORK_DIR}/prefix/lib*/cmake/odyn/odynTargets.cmake")
file(READ "${exported}" targets)
if(targets MATCHES "/usr/lib[^;\"]*\\.so")
  message(FATAL_ERROR "the exported targets name a library path: ${CMAKE_MATCH_0}")
endif()
# The README's commands from the installed prefix: the installed odyn runs an installed model
# (its parts and tire file found beside it), and the installed plot tool plots the results.
set(prefix "${WORK_DIR}/prefix")
execute_process(COMMAND "${prefix}/bin/odyn" run "${prefix}/share/odyn/models/vehicle14_step_steer.yaml"
                        -o "${WORK_DIR}/steer" --t-end 0.2 --quiet --no-metrics
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc OR NOT EXISTS "${WORK_DIR}/steer/vehicle14_step_steer.csv")
  message(FATAL_ERROR "the installed odyn could not run the installed car model (${rc}):\n${out}${err}")
endif()
if(PLOT_PYTHON)
  execute_process(COMMAND "${PLOT_PYTHON}" "${prefix}/share/odyn/tools/plot.py" "${WORK_DIR}/steer/vehicle14_step_steer.csv"
                          -c vehicle.yaw_rate -c vehicle.roll --degrees -o "${WORK_DIR}/steer.png"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc OR NOT EXISTS "${WORK_DIR}/steer.png")
    message(FATAL_ERROR "the installed plot tool failed (${rc}):\n${out}${err}")
  endif()
endif()
