find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(odyn_unit_tests
  unit/test_rotation_and_functions.cpp
  unit/test_maneuver_metrics.cpp
  unit/test_constraint_jacobians.cpp
  unit/test_force_consistency.cpp
  unit/test_kinematic_analyses.cpp
  unit/test_static_equilibrium.cpp
  unit/test_model_validation.cpp
  unit/test_integrators.cpp
  unit/test_integrator_events.cpp
  unit/test_powertrain.cpp
  unit/test_model_files.cpp
  unit/test_tire.cpp
  unit/test_vehicle.cpp
  unit/test_driver_models.cpp
  unit/test_vehicle_maneuvers.cpp
  unit/test_coupling.cpp
  unit/test_integration_trust.cpp
  unit/test_hardening.cpp
  unit/test_override_sweep.cpp
  unit/test_element_registry.cpp
  unit/test_torque_converter.cpp
  unit/test_condition_estimate.cpp
  unit/test_dof_analysis.cpp
  unit/test_simulator.cpp
  unit/test_fmu_export.cpp
  unit/test_fixed_step.cpp
  unit/test_linearization.cpp
  unit/test_joint_stop.cpp
  unit/test_point_mass_and_planar.cpp
  unit/test_joint_channels.cpp
  unit/test_couplers.cpp
  unit/test_urdf_joint_data.cpp
  unit/test_vehicle_modes.cpp
  unit/test_sparse_lu.cpp
  unit/test_results_and_shapes.cpp
  unit/test_spelling.cpp
  unit/test_report.cpp
)
target_link_libraries(odyn_unit_tests PRIVATE odyn odyn_modelfile odyn_fmi odyn_warnings GTest::gtest GTest::gtest_main
                      nlohmann_json::nlohmann_json)
target_compile_definitions(odyn_unit_tests PRIVATE ODYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           ODYN_FMU_BINARY="$<TARGET_FILE:odyn_fmu2>")
add_dependencies(odyn_unit_tests odyn_fmu2)
if(ODYN_SANITIZE)
  target_compile_definitions(odyn_unit_tests PRIVATE ODYN_SANITIZED)
endif()
gtest_discover_tests(odyn_unit_tests DISCOVERY_TIMEOUT 60)

# The installed package works for a downstream project, and the installed odyn, models and
# plot tool work as the README uses them (the plot tool with Debian's python3-matplotlib).
set(ODYN_PLOT_PYTHON /usr/bin/python3)
set(_consumer_flags "")
if(ODYN_SANITIZE)
  set(_consumer_flags "-fsanitize=address,undefined")
endif()
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${PROJECT_BINARY_DIR}/consumer-test
                 -DMODEL_FILE=${PROJECT_SOURCE_DIR}/models/four_bar.yaml
                 -DCXX_FLAGS=${_consumer_flags} -DLINK_FLAGS=${_consumer_flags} -DPLOT_PYTHON=${ODYN_PLOT_PYTHON}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(install_consumer PROPERTIES TIMEOUT 600)

# The command line: exit codes and output.
add_test(NAME cli_version COMMAND odyn_cli --version)
add_test(NAME cli_schema_lists_kinds COMMAND odyn_cli info --schema)
set_tests_properties(cli_schema_lists_kinds PROPERTIES PASS_REGULAR_EXPRESSION "powertrain: shaft, torque_source")
add_test(NAME cli_schema_of_a_kind COMMAND odyn_cli info --schema tire)
set_tests_properties(cli_schema_of_a_kind PROPERTIES PASS_REGULAR_EXPRESSION "free_radius \\(number, m\\): default 0.3414")
add_test(NAME cli_schema_unknown_kind COMMAND odyn_cli info --schema fluid_coupling)
set_tests_properties(cli_schema_unknown_kind PROPERTIES WILL_FAIL TRUE)
set_tests_properties(cli_version PROPERTIES PASS_REGULAR_EXPRESSION "odyn [0-9]+\\.[0-9]+\\.[0-9]+")
add_test(NAME cli_check_andrews COMMAND odyn_cli check andrews)
set_tests_properties(cli_check_andrews PROPERTIES PASS_REGULAR_EXPRESSION "degrees of freedom:   1")
add_test(NAME cli_unknown_model COMMAND odyn_cli check nosuchmodel)
set_tests_properties(cli_unknown_model PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli_run_slider_crank_pece
         COMMAND odyn_cli run haug-slider-crank -o ${CMAKE_CURRENT_BINARY_DIR}/cli_run --t-end 1 --quiet)
set_tests_properties(cli_run_slider_crank_pece PROPERTIES PASS_REGULAR_EXPRESSION "completed: completed")
add_test(NAME cli_run_bad_integrator COMMAND odyn_cli run andrews -o ${CMAKE_CURRENT_BINARY_DIR}/cli_bad --integrator rk4)
set_tests_properties(cli_run_bad_integrator PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli_run_cvt_powertrain_ida
         COMMAND odyn_cli run cvt-powertrain -o ${CMAKE_CURRENT_BINARY_DIR}/cli_cvt --integrator ida --t-end 5 --quiet)
set_tests_properties(cli_run_cvt_powertrain_ida PROPERTIES PASS_REGULAR_EXPRESSION "completed: completed.*events 1")

# Model files through the odyn binary, compared with independent reference data
# (tests/data/*_reference.csv, written by tools/make_reference_data.py from published values).
# The step steer's ISO 7401 metrics (its model file's metrics: list) against the ranges of
# docs/vehicle.md, and the summary and metrics CSV agreeing.
add_test(NAME vehicle14_irs_step_steer
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/vehicle/check_handling_car.py $<TARGET_FILE:odyn_cli> step_steer
                 ${PROJECT_SOURCE_DIR}/models/vehicle14_irs_step_steer.yaml ${CMAKE_CURRENT_BINARY_DIR}/model_runs/irs_step_steer)
add_test(NAME vehicle14_irs_iso4138
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/vehicle/check_handling_car.py $<TARGET_FILE:odyn_cli> iso4138
                 ${PROJECT_SOURCE_DIR}/models ${CMAKE_CURRENT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/model_runs/irs_iso4138)
set_tests_properties(vehicle14_irs_iso4138 PROPERTIES LABELS slow)
add_test(NAME vehicle14_irs_lane_change
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/vehicle/check_handling_car.py $<TARGET_FILE:odyn_cli> lane_change
                 ${PROJECT_SOURCE_DIR}/models/vehicle14_irs_lane_change.yaml ${CMAKE_CURRENT_BINARY_DIR}/model_runs/irs_lane_change)
add_test(NAME vehicle14_irs_sine_with_dwell
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/vehicle/check_handling_car.py $<TARGET_FILE:odyn_cli> sine_with_dwell
                 ${PROJECT_SOURCE_DIR}/models/vehicle14_irs_sine_with_dwell.yaml ${CMAKE_CURRENT_BINARY_DIR}/model_runs/irs_sine_with_dwell)
add_test(NAME mf_reference_selfcheck COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tire/selfcheck_mf_reference.py)
add_test(NAME vehicle14_irs_split_mu
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/vehicle/check_handling_car.py $<TARGET_FILE:odyn_cli> split_mu
                 ${PROJECT_SOURCE_DIR}/models/vehicle14_irs_split_mu.yaml ${CMAKE_CURRENT_BINARY_DIR}/model_runs/irs_split_mu)
add_test(NAME vehicle14_irs_check
         COMMAND $<TARGET_FILE:odyn_cli> check ${PROJECT_SOURCE_DIR}/models/vehicle14_irs.yaml)
set_tests_properties(vehicle14_irs_check PROPERTIES PASS_REGULAR_EXPRESSION "degrees of freedom: +14")
add_test(NAME vehicle14_step_steer_metrics
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/vehicle/check_step_steer_metrics.py $<TARGET_FILE:odyn_cli>
                 ${PROJECT_SOURCE_DIR}/models/vehicle14_step_steer.yaml ${CMAKE_CURRENT_BINARY_DIR}/model_runs/step_steer_metrics)
# odyn's Magic Formula against the independent Python implementation (tools/mf_reference.py)
# on a grid of load, slip and slip angle, for the shipped data and supplier-style files.
add_executable(odyn_tire_grid tire/tire_grid.cpp)
target_link_libraries(odyn_tire_grid PRIVATE odyn odyn_warnings)
add_test(NAME magic_formula_matches_independent_python
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tire/check_magic_formula.py $<TARGET_FILE:odyn_tire_grid> 1e-9
                 ${PROJECT_SOURCE_DIR}/models/tires/pacejka2006_205_60R15.tir
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/tires/all_scalings.tir
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/tires/supplier_mf61.tir
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/tires/pac2002_camber.tir)
# The same with camber (1280 points: gamma -0.1 to 0.05 rad), MF 5.2 and MF 6.1 families,
# with the overturning and rolling resistance moments (My at Vx = 20 m/s).
add_test(NAME magic_formula_camber_matches_independent_python
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tire/check_magic_formula.py $<TARGET_FILE:odyn_tire_grid> 1e-9 --camber
                 ${PROJECT_SOURCE_DIR}/models/tires/pacejka2006_205_60R15.tir
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/tires/all_scalings.tir
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/tires/supplier_mf61.tir
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/tires/pac2002_camber.tir)
add_executable(odyn_compare ${PROJECT_SOURCE_DIR}/tools/compare_csv.cpp)
target_link_libraries(odyn_compare PRIVATE odyn_warnings)
function(odyn_model_regression name model reference channels)
  get_filename_component(stem ${model} NAME_WE)  # the model's name, and its CSV's
  string(REPLACE ";" " " opts "${ARGN}")
  add_test(NAME model_${name}
           COMMAND ${CMAKE_COMMAND} -DODYN=$<TARGET_FILE:odyn_cli> -DCOMPARE=$<TARGET_FILE:odyn_compare>
                   -DMODEL=${PROJECT_SOURCE_DIR}/models/${model} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/model_runs/${name}
                   -DNAME=${stem} -DREFERENCE=${CMAKE_CURRENT_SOURCE_DIR}/data/${reference}
                   "-DCHANNELS=${channels}" "-DOPTIONS=${opts}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_model_regression.cmake)
endfunction()
odyn_model_regression(simple_pendulum simple_pendulum.yaml simple_pendulum_reference.csv "bob.x=1e-7;bob.y=1e-7")
odyn_model_regression(simple_pendulum_ida simple_pendulum.yaml simple_pendulum_reference.csv "bob.x=1e-7;bob.y=1e-7"
                      --integrator ida)
# Printed to 5 significant digits: tolerances of half a unit in the last digit.
odyn_model_regression(haug_slider_crank haug_slider_crank.yaml haug_slider_crank_reference.csv
                      "crank.e0=3e-5;crank.e3=3e-5;rod.x=6e-5;rod.e0=3e-5;rod.e3=3e-5")
odyn_model_regression(haug_slider_crank_ida haug_slider_crank.yaml haug_slider_crank_reference.csv
                      "crank.e0=3e-5;crank.e3=3e-5;rod.x=6e-5;rod.e0=3e-5;rod.e3=3e-5" --integrator ida)
odyn_model_regression(revolute_pendulum revolute_pendulum.yaml revolute_pendulum_reference.csv
                      "pendulum.x=1e-7;pendulum.z=1e-7")

# Bad model files: each names file, line and element, exits with code 3 and does not crash.
file(GLOB bad_models ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_models/*.yaml)
foreach(bad ${bad_models})
  get_filename_component(stem ${bad} NAME_WE)
  add_test(NAME bad_model_${stem}
           COMMAND ${CMAKE_COMMAND} -DODYN=$<TARGET_FILE:odyn_cli> -DMODEL=${bad}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_bad_model.cmake)
endforeach()

# URDF import: the arm of models/arm6.urdf must fall exactly as the same arm written in YAML.
set(_arm_channels "")
foreach(k 1 2 3 4 5 6)
  foreach(c x y z e0 e1 e2 e3)
    list(APPEND _arm_channels "link${k}.${c}=1e-9")
  endforeach()
endforeach()
add_test(NAME urdf_matches_yaml
         COMMAND ${CMAKE_COMMAND} -DODYN=$<TARGET_FILE:odyn_cli> -DCOMPARE=$<TARGET_FILE:odyn_compare>
                 -DMODEL_A=${PROJECT_SOURCE_DIR}/models/arm6_urdf.yaml -DNAME_A=arm6_urdf
                 -DMODEL_B=${PROJECT_SOURCE_DIR}/models/arm6_yaml.yaml -DNAME_B=arm6_yaml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/model_runs/arm6 "-DCHANNELS=${_arm_channels}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_model_pair.cmake)

# The library API's worked example (docs/api.md) builds and runs.
add_executable(docs_api_example ${PROJECT_SOURCE_DIR}/docs/examples/pendulum_api.cpp)
target_link_libraries(docs_api_example PRIVATE odyn odyn_warnings)
add_test(NAME docs_api_example COMMAND docs_api_example)

# The Table 1 car's multibody model: the DOF analysis of vehicle.md section 1.
add_test(NAME vehicle14_dof COMMAND odyn_cli check ${PROJECT_SOURCE_DIR}/models/vehicle14_multibody.yaml)
set_tests_properties(vehicle14_dof PROPERTIES PASS_REGULAR_EXPRESSION
  "Gruebler count: +12\nrank of Phi_q: +52\ndegrees of freedom: +14\nredundant equations: +2\n  - revolute 'lca_l_chassis': spherical x[^\n]*\n  - revolute 'lca_r_chassis': spherical x")

# Andrews' mechanism from its model file against the published q(0.03) (Euler parameters of
# the published absolute body angles, tests/data/andrews_reference.csv).
set(_andrews_channels "")
foreach(k 1 2 3 4 5 6 7)
  list(APPEND _andrews_channels "b${k}.e0=1e-7" "b${k}.e3=1e-7")
endforeach()
odyn_model_regression(andrews andrews.yaml andrews_reference.csv "${_andrews_channels}")
odyn_model_regression(andrews_ida andrews.yaml andrews_reference.csv "${_andrews_channels}" --integrator ida)

# The parallel four-bar: its DOF report, and PECE against IDA on the same file.
add_test(NAME four_bar_dof COMMAND odyn_cli check ${PROJECT_SOURCE_DIR}/models/four_bar.yaml)
set_tests_properties(four_bar_dof PROPERTIES PASS_REGULAR_EXPRESSION
  "Gruebler count: +-2\nrank of Phi_q: +17\ndegrees of freedom: +1\nredundant equations: +3")
function(odyn_integrator_pair name model channels)
  get_filename_component(stem ${model} NAME_WE)
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DODYN=$<TARGET_FILE:odyn_cli> -DCOMPARE=$<TARGET_FILE:odyn_compare>
                   -DMODEL=${PROJECT_SOURCE_DIR}/models/${model} -DSTEM=${stem}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/model_runs/${name} "-DCHANNELS=${channels}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_integrator_pair.cmake)
endfunction()
odyn_integrator_pair(four_bar_pece_vs_ida four_bar.yaml
  "crank.x=1e-6;crank.y=1e-6;coupler.x=1e-6;coupler.y=1e-6;rocker.x=1e-6;rocker.y=1e-6")
odyn_integrator_pair(cvt_powertrain_pece_vs_ida cvt_powertrain.yaml
  "engine.torque=2e-2;vehicle.speed=1e-3;cvt.ratio=1e-4")

# The coupled vehicle (issue 5). References: tests/data/vehicle14_*_reference.csv, written by
# tools/make_vehicle_references.py only where PECE and IDA at rtol 1e-9 agree to a tenth of
# the tolerances below; the physics is checked against independent predictions in
# test_vehicle_maneuvers (bicycle model, wheel hop) and docs/vehicle.md (launch).
set(_steer_channels "vehicle.speed=1e-4;vehicle.yaw_rate=2e-5;vehicle.ay=2e-4;vehicle.roll=3.49e-6;vehicle.slip_angle=3.49e-6;tire_fl.Fz=0.2;tire_fr.Fz=0.2;tire_fl.Fy=0.2;tire_rl.Fy=0.2")
odyn_model_regression(vehicle14_step_steer vehicle14_step_steer.yaml vehicle14_step_steer_reference.csv "${_steer_channels}" --dt 0.05)
odyn_model_regression(vehicle14_step_steer_ida vehicle14_step_steer.yaml vehicle14_step_steer_reference.csv "${_steer_channels}"
                      --dt 0.05 --integrator ida)
set(_launch_channels "engine.speed_rpm=0.5;engine.torque=0.05;clutch.locked=0;cvt.ratio=1e-4;vehicle.speed=1e-4;vehicle.ax=2e-3;vehicle.pitch=3.49e-6;tire_fl.Fz=0.5;tire_rl.Fz=0.5;tire_fl.slip_ratio=2e-5")
odyn_model_regression(vehicle14_cvt_launch vehicle14_cvt.yaml vehicle14_cvt_launch_reference.csv "${_launch_channels}"
                      --t-end 10 --dt 0.05)
if(NOT ODYN_SANITIZE)  # IDA on the coupled car takes minutes under ASan; the unit tests cover IDA coupling there
  odyn_model_regression(vehicle14_cvt_launch_ida vehicle14_cvt.yaml vehicle14_cvt_launch_reference.csv "${_launch_channels}"
                        --t-end 10 --dt 0.05 --integrator ida)
endif()
# Coupling (a), compliant half-shafts, against coupling (b), the kinematic tie: the same
# launch up to the driveline's compliance (shuffle after the clutch locks).
add_test(NAME vehicle14_coupling_a_vs_b
         COMMAND ${CMAKE_COMMAND} -DODYN=$<TARGET_FILE:odyn_cli> -DCOMPARE=$<TARGET_FILE:odyn_compare>
                 -DMODEL_A=${PROJECT_SOURCE_DIR}/models/vehicle14_cvt_halfshafts.yaml -DNAME_A=vehicle14_cvt_halfshafts
                 -DMODEL_B=${PROJECT_SOURCE_DIR}/models/vehicle14_cvt.yaml -DNAME_B=vehicle14_cvt
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/model_runs/coupling_a_vs_b
                 "-DCHANNELS=vehicle.speed=1e-2;engine.speed_rpm=15;vehicle.pitch=3.49e-4;tire_fl.Fz=20;cvt.ratio=1e-3"
                 "-DOPTIONS=--t-end 10 --dt 0.05"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_model_pair.cmake)
add_test(NAME vehicle14_cvt_check COMMAND odyn_cli check ${PROJECT_SOURCE_DIR}/models/vehicle14_cvt.yaml)
set_tests_properties(vehicle14_cvt_check PROPERTIES PASS_REGULAR_EXPRESSION
  "Gruebler count: +10\nrank of Phi_q: +54\ndegrees of freedom: +12\nredundant equations: +2")
# Steering from the handwheel through vehicle.md's steering table (lookup functions, YAML anchors).
add_test(NAME cli_run_vehicle14_ramp_steer
         COMMAND odyn_cli run ${PROJECT_SOURCE_DIR}/models/vehicle14_ramp_steer.yaml -o ${CMAKE_CURRENT_BINARY_DIR}/model_runs/ramp_steer
                 --t-end 3 --quiet)
set_tests_properties(cli_run_vehicle14_ramp_steer PROPERTIES PASS_REGULAR_EXPRESSION "settled.*rolling start.*completed: completed")

# Runs that must be right or loudly wrong (issues 10 and 18): exit codes by cause, the
# element named, results only inside -o.
function(odyn_expect name rc regex)
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${ARGN}" -DEXPECT_RC=${rc} "-DEXPECT_RE=${regex}"
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/expect/${name}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_expect.cmake)
endfunction()
set(_cvt ${PROJECT_SOURCE_DIR}/models/cvt_powertrain.yaml)
odyn_expect(cli_tire_spin_axis_wrong_is_refused 3
            "tire 'tire_rr': rolls backwards at the rolling start.*spin_axis: right"
            $<TARGET_FILE:odyn_cli> run ${CMAKE_CURRENT_SOURCE_DIR}/data/tire_spin_axis_wrong.yaml -o out --quiet)
odyn_expect(cli_metrics_channel_not_written 3
            "vehicle14_step_steer.yaml:[0-9]+:[0-9]+: metrics 'yaw_rate': input channel 'steer_l.target' is not written"
            $<TARGET_FILE:odyn_cli> run ${PROJECT_SOURCE_DIR}/models/vehicle14_step_steer.yaml -o out --channels "vehicle.*" --quiet)
odyn_expect(cli_nonfinite_rate_named 4 "wet_clutch 'clutch' produced a non-finite"
            $<TARGET_FILE:odyn_cli> run ${_cvt} -o out --t-end 0.5 --set clutch.outer_radius=1e300 --quiet)
odyn_expect(cli_nan_override_is_bad_input 3 "'pedal' must be a finite number"
            $<TARGET_FILE:odyn_cli> run ${_cvt} -o out --t-end 0.5 --set driver.pedal=.nan --quiet)
odyn_expect(cli_option_not_a_number 2 "--t-end needs a number, got 'abc'"
            $<TARGET_FILE:odyn_cli> run ${_cvt} -o out --t-end abc)
odyn_expect(cli_too_many_rows 2 "more than 1e8 output rows"
            $<TARGET_FILE:odyn_cli> run ${_cvt} -o out --t-end 1e20 --dt 1)
odyn_expect(cli_output_unwritable 5 "output failed"
            $<TARGET_FILE:odyn_cli> run haug-slider-crank -o /dev/full/out --t-end 0.1 --quiet)
odyn_expect(cli_empty_model_ida 0 "completed: completed"
            $<TARGET_FILE:odyn_cli> run ${CMAKE_CURRENT_SOURCE_DIR}/data/cli/empty_model.yaml -o out --integrator ida --settle --quiet)
odyn_expect(cli_bump_quarter_car 0 "completed: completed"
            $<TARGET_FILE:odyn_cli> run ${PROJECT_SOURCE_DIR}/models/quarter_car_bump.yaml -o out --quiet)
if(NOT ODYN_SANITIZE)  # 45 s in release, many minutes under ASan
  # The 30 s speed follow with both integrators to the end, agreeing to 10 times the worst
  # difference measured (PECE had stopped at the speed step's restart at t = 2 s: the rows
  # chosen there kept a dependent one).
  odyn_integrator_pair(vehicle14_speed_follow_pece_vs_ida vehicle14_cvt_speed_follow.yaml
    "vehicle.speed=4e-4;driver.pedal=5e-5;engine.speed_rpm=0.4;cvt.ratio=1e-4;vehicle.pitch=3e-6;tire_fl.Fz=0.2")
  set_tests_properties(vehicle14_speed_follow_pece_vs_ida PROPERTIES TIMEOUT 900)
endif()
# Input signals and FMU export (issue 13).
odyn_expect(cli_run_with_input_signal 0 "completed: completed"
            $<TARGET_FILE:odyn_cli> run ${_cvt} -o out --t-end 0.4 --set "driver.pedal={input: pedal}"
            --inputs ${CMAKE_CURRENT_SOURCE_DIR}/data/cli/pedal_signal.csv --quiet)
odyn_expect(cli_input_signal_names_unknown_input 3 "brake_signal.csv: input 'brake' is not an input of the model \\(its inputs: pedal\\)"
            $<TARGET_FILE:odyn_cli> run ${_cvt} -o out --set "driver.pedal={input: pedal}"
            --inputs ${CMAKE_CURRENT_SOURCE_DIR}/data/cli/brake_signal.csv --quiet)
odyn_expect(cli_export_fmu_needs_output 2 "-o is required" $<TARGET_FILE:odyn_cli> export-fmu ${_cvt})
odyn_expect(cli_export_fmu_bad_model 3 "no_such_model.yaml: cannot open the model file"
            $<TARGET_FILE:odyn_cli> export-fmu no_such_model.yaml -o x.fmu)
odyn_expect(cli_export_fmu_writes 0 "wrote cvt.fmu \\(FMI 2.0 co-simulation, model identifier cvt_powertrain\\).*1 inputs"
            $<TARGET_FILE:odyn_cli> export-fmu ${_cvt} --set "driver.pedal={input: pedal}" -o cvt.fmu)
odyn_expect(cli_stalling_model_stopped 4 "no progress"
            $<TARGET_FILE:odyn_cli> run ${CMAKE_CURRENT_SOURCE_DIR}/data/stalling_stiff_oscillator.yaml -o out --quiet)
# The model's name holds "../../", a tab, a comma and a newline: the CSV and summary land in
# -o under a sanitised name, and nothing is written above it.
add_test(NAME cli_output_name_cannot_escape
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:odyn_cli>;run;${CMAKE_CURRENT_SOURCE_DIR}/data/cli/escaping_name.yaml;-o;a/b/out;--quiet"
                 -DEXPECT_RC=0 "-DEXPECT_RE=completed: completed"
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/expect/escape
                 -DCHECK_FILE=${CMAKE_CURRENT_BINARY_DIR}/expect/escape/a/b/out/_._.._escaped_name_with_control.csv
                 "-DCHECK_ABSENT=${CMAKE_CURRENT_BINARY_DIR}/expect/escape/a/*escaped*.csv"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_expect.cmake)

# Writing outputs never changes the integration (issue 10): the coupled car with outputs
# every 1/8 and 1/64 s takes the same steps and writes identical rows at common times.
if(NOT ODYN_SANITIZE)
  foreach(integ pece ida)
    add_test(NAME output_independence_vehicle14_cvt_${integ}
             COMMAND ${CMAKE_COMMAND} -DODYN=$<TARGET_FILE:odyn_cli> -DMODEL=${PROJECT_SOURCE_DIR}/models/vehicle14_cvt.yaml
                     -DNAME=vehicle14_cvt -DOUT=${CMAKE_CURRENT_BINARY_DIR}/output_independence/${integ}
                     -DDT=0.125 -DDT_FINE=0.015625 "-DOPTIONS=--t-end 2 --integrator ${integ}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/run_output_independence.cmake)
  endforeach()
endif()

# The run summary (issue 17): valid against docs/summary.schema.json for names with tabs,
# quotes, backslashes, slashes and non-ASCII; the overrides and the model file recorded.
add_test(NAME cli_summary_valid_for_awkward_names
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_summary_check.sh $<TARGET_FILE:odyn_cli>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/cli/awkward_names.yaml ${CMAKE_CURRENT_BINARY_DIR}/summary_names
                 ${PROJECT_SOURCE_DIR}/docs/summary.schema.json
                 "model=\"tab\\there \\\"quoted\\\" back\\\\slash a/b caf\\u00e9 \\u00ff\""
                 "overrides=[\"simulation.t_end=0.05\", \"simulation.rtol=1e-7\"]"
                 "completed=true" "interrupted=false")
add_test(NAME cli_summary_valid_for_the_car
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_summary_check.sh $<TARGET_FILE:odyn_cli>
                 ${PROJECT_SOURCE_DIR}/models/vehicle14_cvt.yaml ${CMAKE_CURRENT_BINARY_DIR}/summary_car
                 ${PROJECT_SOURCE_DIR}/docs/summary.schema.json "completed=true")
# A --set value that does not fit is blamed on the --set argument, as a usage error.
odyn_expect(cli_set_value_not_a_number 2 "'mu' of 'clutch' is a number in the model file"
            $<TARGET_FILE:odyn_cli> run ${_cvt} -o out --set clutch.mu=abc)
odyn_expect(cli_set_unknown_element 2 "no element named 'nosuch' in the model"
            $<TARGET_FILE:odyn_cli> run ${_cvt} -o out --set nosuch.mu=1)
odyn_expect(cli_set_not_an_override 2 "is not of the form element.key=value"
            $<TARGET_FILE:odyn_cli> run ${_cvt} -o out --set clutch)

# A run killed with SIGTERM or SIGKILL leaves only complete rows (issue 18).
foreach(sig TERM INT KILL)
  add_test(NAME cli_killed_run_keeps_complete_rows_${sig}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_kill_test.sh $<TARGET_FILE:odyn_cli>
                   ${PROJECT_SOURCE_DIR}/models/vehicle14_cvt.yaml ${CMAKE_CURRENT_BINARY_DIR}/killed_${sig} ${sig})
endforeach()
# CSV and HDF5 hold the same values; --channels selects; a stopped run's HDF5 file reads (issue 17).
add_test(NAME results_formats_and_channels
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/results/run_formats.sh $<TARGET_FILE:odyn_cli>
                 ${PROJECT_SOURCE_DIR}/models/vehicle14_step_steer.yaml ${CMAKE_CURRENT_BINARY_DIR}/results_formats
                 ${CMAKE_CURRENT_SOURCE_DIR}/results/check_hdf5.py)
odyn_expect(cli_channels_no_match 2 "--channels: 'chasis.x' matches no channel \\(near: chassis.x"
            $<TARGET_FILE:odyn_cli> run ${PROJECT_SOURCE_DIR}/models/vehicle14_step_steer.yaml -o out --channels chasis.x)
odyn_expect(cli_unknown_command_suggests 2 "unknown command 'rn'; did you mean 'run'\\?"
            $<TARGET_FILE:odyn_cli> rn ${_cvt})
odyn_expect(cli_unknown_option_suggests 2 "unknown option '--tend'; did you mean '--t-end'\\?"
            $<TARGET_FILE:odyn_cli> run ${_cvt} -o out --tend 2)
odyn_expect(cli_option_without_value 2 "--dt: 1 required NUMBER missing"
            $<TARGET_FILE:odyn_cli> kinematics ${PROJECT_SOURCE_DIR}/models/four_bar.yaml --dt)
odyn_expect(cli_newer_format_version_warns 0 "warning: .*newer_format_version.yaml:2: format version 2 is newer than this reader's \\(1\\)"
            $<TARGET_FILE:odyn_cli> check ${CMAKE_CURRENT_SOURCE_DIR}/data/newer_format_version.yaml)
odyn_expect(cli_format_unknown 2 "--format: the result format must be csv or hdf5, got 'xls'"
            $<TARGET_FILE:odyn_cli> run ${_cvt} -o out --format xls)
# The same with HDF5 results: the file stays readable up to its last append (SWMR mode).
foreach(sig TERM KILL)
  add_test(NAME cli_killed_run_keeps_readable_hdf5_${sig}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_kill_test.sh $<TARGET_FILE:odyn_cli>
                   ${PROJECT_SOURCE_DIR}/models/vehicle14_cvt.yaml ${CMAKE_CURRENT_BINARY_DIR}/killed_h5_${sig} ${sig}
                   hdf5 ${CMAKE_CURRENT_SOURCE_DIR}/results/check_hdf5.py)
endforeach()
# The model's name is an absolute path with non-ASCII characters.
add_test(NAME cli_output_absolute_name_stays_inside
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:odyn_cli>;run;${CMAKE_CURRENT_SOURCE_DIR}/data/cli/absolute_name.yaml;-o;out;--quiet"
                 -DEXPECT_RC=0 "-DEXPECT_RE=completed: completed"
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/expect/absolute
                 -DCHECK_FILE=${CMAKE_CURRENT_BINARY_DIR}/expect/absolute/out/_tmp_odyn_absolute_escape____.csv
                 "-DCHECK_ABSENT=/tmp/odyn_absolute_escape*"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_expect.cmake)

# Linear analysis from the command line (issue 15): the quarter car's files checked by
# readers and formulas that are not odyn's (SciPy's MAT-file reader, the closed-form
# transmissibility), and tools/plot_bode.py; bad requests named.
add_test(NAME cli_linearize_quarter_car
         COMMAND odyn_cli linearize ${PROJECT_SOURCE_DIR}/models/quarter_car_linear.yaml
                 --outputs body.z,wheel.z,body.az --bode 0.1,50,300 -o ${CMAKE_CURRENT_BINARY_DIR}/linear/quarter_car)
set_tests_properties(cli_linearize_quarter_car PROPERTIES FIXTURES_SETUP linear_quarter_car
                     PASS_REGULAR_EXPRESSION "4 states: 2 mechanism DOF.*1 inputs, 3 outputs.*bode.csv")
add_test(NAME linear_quarter_car_files
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/linear/check_linear_files.py
                 ${CMAKE_CURRENT_BINARY_DIR}/linear/quarter_car ${PROJECT_SOURCE_DIR})
set_tests_properties(linear_quarter_car_files PROPERTIES FIXTURES_REQUIRED linear_quarter_car)
odyn_expect(cli_linearize_unknown_output 3 "output 'body.nothing': there is no result channel"
            $<TARGET_FILE:odyn_cli> linearize ${PROJECT_SOURCE_DIR}/models/quarter_car_linear.yaml --outputs body.nothing -o out)
odyn_expect(cli_linearize_unknown_input 3 "input 'throttle': the model declares no such input \\(its inputs: road\\)"
            $<TARGET_FILE:odyn_cli> linearize ${PROJECT_SOURCE_DIR}/models/quarter_car_linear.yaml --inputs throttle -o out)
odyn_expect(cli_linearize_bad_grid 2 "--bode needs 0 < FMIN < FMAX"
            $<TARGET_FILE:odyn_cli> linearize ${PROJECT_SOURCE_DIR}/models/quarter_car_linear.yaml --bode 10,1,50 -o out)
odyn_expect(cli_linearize_at_time 0 "at t = 0.5 s of a run.*2 mechanism DOF"
            $<TARGET_FILE:odyn_cli> linearize ${PROJECT_SOURCE_DIR}/models/quarter_car_linear.yaml --at 0.5 -o out)

# The Python package (issue 14): a virtual environment of the build tree (PyPI: pytest,
# pandas, Dask, pyarrow), then pytest: runs against the CLI's CSV, overrides, channels,
# errors, snapshots, studies on a Dask LocalCluster. It imports the module this build makes
# (ODYN_PYTHON_IN_TREE, the top CMakeLists.txt), or else installs the tree with pip (the C++
# then built a second time, in build/python). Not under the sanitizers (the module is loaded
# into Python).
if(NOT ODYN_SANITIZE AND NOT ODYN_FUZZ)
  if(ODYN_PYTHON_IN_TREE)
    set(_python_package ${CMAKE_BINARY_DIR}/python-package ${Python_EXECUTABLE})
  else()
    set(_python_package)
  endif()
  add_test(NAME python_package
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/run_python_tests.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   $<TARGET_FILE:odyn_cli> ${_python_package})
  set_tests_properties(python_package PROPERTIES LABELS python TIMEOUT 2400)
  # What a user does, `pip install .` (the C++ built again by scikit-build-core, about four
  # minutes on two cores), then the same tests: label packaging, which tools/run-tests.sh
  # leaves out to keep CI within its time; run it with `ctest --preset release -L packaging`.
  if(ODYN_PYTHON_IN_TREE)
    add_test(NAME python_package_pip_install
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/run_python_tests.sh ${PROJECT_SOURCE_DIR}
                     ${CMAKE_BINARY_DIR}/pip-install $<TARGET_FILE:odyn_cli>)
    set_tests_properties(python_package_pip_install PROPERTIES LABELS "python;packaging" TIMEOUT 2400)
  endif()
endif()

# Whole-car regressions that take minutes under the sanitizers; their code paths are covered
# there by the unit tests (the coupled launch energy, the maneuvers, the override sweep), so
# the sanitizer run in tools/run-tests.sh leaves them out (ctest -LE slow); release runs all.
foreach(t vehicle14_coupling_a_vs_b model_vehicle14_cvt_launch)
  if(TEST ${t})
    set_tests_properties(${t} PROPERTIES LABELS slow)
  endif()
endforeach()

# Layering (issue 11): a lower layer that includes a higher layer's header does not compile.
# The probes use the multibody layer's include roots; the first must fail for the missing
# header, the second (the control) must build.
foreach(probe multibody_includes_system multibody_includes_below)
  add_library(odyn_probe_${probe} OBJECT EXCLUDE_FROM_ALL layering/${probe}.cpp)
  odyn_layer_includes(odyn_probe_${probe} multibody core math elements)
  target_link_libraries(odyn_probe_${probe} PRIVATE Eigen3::Eigen)
  add_test(NAME layering_${probe}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target odyn_probe_${probe})
  set_tests_properties(layering_${probe} PROPERTIES RUN_SERIAL TRUE LABELS layering)
endforeach()
set_tests_properties(layering_multibody_includes_system PROPERTIES
                     PASS_REGULAR_EXPRESSION "odyn/system/Model.h: No such file")

# Code for the next engineer (issue 11): no function of src/ over 80 lines.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME source_functions_at_most_80_lines
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/long_functions.py 80)
set_tests_properties(source_functions_at_most_80_lines PROPERTIES LABELS layering)

# Animations and report pages checked by real clients (issue 17): the Khronos glTF validator,
# three.js in Debian's headless Chromium, the report page's console. The npm packages come
# pinned (tests/visual/package-lock.json) into the build tree, never into the source tree;
# selftest proves each check fails on broken samples. Release only: Chromium under the
# sanitizers' build would test nothing more.
if(NOT ODYN_SANITIZE AND NOT ODYN_FUZZ)
  set(_visual_deps ${CMAKE_BINARY_DIR}/visual-deps)
  add_test(NAME visual_environment COMMAND bash ${PROJECT_SOURCE_DIR}/tests/visual/setup.sh ${_visual_deps})
  set_tests_properties(visual_environment PROPERTIES FIXTURES_SETUP visual LABELS visual TIMEOUT 600)
  add_test(NAME visual_checks_fail_on_broken_samples
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/visual/selftest.sh ${_visual_deps} ${CMAKE_CURRENT_BINARY_DIR}/visual/selftest)
  add_test(NAME visual_coupled_car_animation_and_report
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/visual/check_car.sh $<TARGET_FILE:odyn_cli> ${_visual_deps}
                   ${CMAKE_CURRENT_BINARY_DIR}/visual/car)
  set_tests_properties(visual_checks_fail_on_broken_samples visual_coupled_car_animation_and_report
                       PROPERTIES FIXTURES_REQUIRED visual LABELS visual TIMEOUT 600 RESOURCE_LOCK chromium)
endif()

# Exported FMUs checked by a real importer, FMPy from PyPI in a virtual environment of the
# build tree (issue 13): validation, a pedal signal and a parameter against `odyn run`,
# FMU states. Not under the sanitizers: the FMU binary is loaded into Python.
if(NOT ODYN_SANITIZE AND NOT ODYN_FUZZ)
  set(_fmpy_venv ${CMAKE_BINARY_DIR}/fmpy-venv)
  add_test(NAME fmu_fmpy_environment COMMAND bash ${PROJECT_SOURCE_DIR}/tests/fmu/make_venv.sh ${_fmpy_venv})
  set_tests_properties(fmu_fmpy_environment PROPERTIES FIXTURES_SETUP fmpy LABELS fmu TIMEOUT 600)
  foreach(_case cvt_powertrain:10:vehicle.mass=2000:0.001 vehicle14_cvt:2:chassis.mass=1500:0)
    string(REPLACE ":" ";" _parts ${_case})
    list(GET _parts 0 _model)
    list(GET _parts 1 _t_end)
    list(GET _parts 2 _parameter)
    list(GET _parts 3 _fixed_step)
    add_test(NAME fmu_fmpy_${_model}
             COMMAND ${_fmpy_venv}/bin/python ${PROJECT_SOURCE_DIR}/tests/fmu/fmpy_check.py --odyn $<TARGET_FILE:odyn_cli>
                     --model ${PROJECT_SOURCE_DIR}/models/${_model}.yaml --work ${CMAKE_CURRENT_BINARY_DIR}/fmu_${_model}
                     --t-end ${_t_end} --parameter ${_parameter} --fixed-step ${_fixed_step})
    set_tests_properties(fmu_fmpy_${_model} PROPERTIES FIXTURES_REQUIRED fmpy LABELS fmu)
  endforeach()
endif()

# The evaluation path allocates nothing (issues 11, 12): a separate executable that counts
# every allocation of the process; not under the sanitizers (their allocator is theirs).
if(NOT ODYN_SANITIZE AND NOT ODYN_FUZZ)
  add_executable(odyn_alloc_tests alloc/test_no_allocation.cpp)
  target_link_libraries(odyn_alloc_tests PRIVATE odyn odyn_modelfile odyn_warnings GTest::gtest GTest::gtest_main KLU::KLU)
  target_compile_definitions(odyn_alloc_tests PRIVATE ODYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(odyn_alloc_tests PROPERTIES ENABLE_EXPORTS ON)  # -rdynamic: named stacks in ODYN_ALLOC_TRACE
  gtest_discover_tests(odyn_alloc_tests DISCOVERY_TIMEOUT 60)
endif()
