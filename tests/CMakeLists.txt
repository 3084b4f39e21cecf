# One doctest binary; tests/<folder>/test_<name>.cpp covers src/<folder>/<name>.cpp.
add_executable(hydroleg_tests
  test_main.cpp test_layout.cpp test_docs.cpp test_trials.cpp test_studies.cpp test_outputs_doc.cpp
  util/test_parallel.cpp util/test_registry.cpp util/test_small_lu_inverse.cpp
  io/test_background_rows.cpp io/test_file_write.cpp io/test_hdf5_file.cpp io/test_number_format.cpp io/test_run_files.cpp io/test_yaml_override.cpp
  actuation/test_hydraulic_actuator.cpp
  sensors/test_sensor_models.cpp sensors/test_sensor_suite.cpp
  control/test_eq5_controller.cpp control/test_pid_controller.cpp control/test_qp_solver.cpp control/test_mimo_lqr_controller.cpp control/test_gain_scheduler.cpp control/test_joint_controller.cpp control/test_local_joint_loop.cpp control/test_delay_predictor.cpp control/test_lqr.cpp control/test_output_feedback.cpp control/test_preview_control.cpp control/test_walking_stabilizer.cpp control/test_zmp_pendulum.cpp
  contact/test_ground_contact.cpp contact/test_hunt_crossley.cpp contact/test_sole_pad.cpp contact/test_terrain.cpp contact/test_touchdown.cpp
  disturbance/test_disturbance_settings.cpp disturbance/test_push.cpp disturbance/test_sensor_fault.cpp disturbance/test_valve_fault.cpp
  model/test_control_config.cpp model/test_plant_scaling.cpp model/test_tree_dynamics.cpp contact/test_zmp.cpp
  motion/test_adaptive_walking.cpp motion/test_motion_registry.cpp motion/test_leg_ik.cpp motion/test_step_adjustment.cpp motion/test_lateral_push_bound.cpp motion/test_swing_path.cpp motion/test_motion.cpp motion/test_walking_pattern.cpp motion/test_walk_plan.cpp
  estimation/test_base_estimator.cpp
  stack/test_control_stack.cpp
  sim/test_actuator_force.cpp sim/test_believed_state.cpp sim/test_contact_force.cpp sim/test_linearize.cpp sim/test_humanoid.cpp sim/test_push_force.cpp sim/test_scenario.cpp
  design/test_mimo_design.cpp
  render/test_render.cpp render/test_replay_recorder.cpp
  run/test_heun_stepper.cpp run/test_robustness_runs.cpp run/test_run_observers.cpp run/test_simulation.cpp run/test_smoothness.cpp run/test_trajectory_columns.cpp run/test_walking_metrics.cpp
  analysis/test_bode.cpp analysis/test_monte_carlo.cpp analysis/test_push_recovery.cpp analysis/test_ringdown.cpp analysis/test_servo_analysis.cpp analysis/test_sweep.cpp analysis/test_zmp_control.cpp
  plot/test_plot.cpp plot/test_sweep_plot.cpp
  view/test_replay_page.cpp
  cli/test_model_commands.cpp
  test_fuzz_regressions.cpp ${PROJECT_SOURCE_DIR}/fuzz/loader_probe.cpp
)
target_link_libraries(hydroleg_tests PRIVATE hydroleg_core)
# the machine code of the fat objects (CMakeLists.txt's HYDROLEG_LTO): a change relinks in seconds
target_link_options(hydroleg_tests PRIVATE ${HYDROLEG_NO_LTO_LINK})
target_precompile_headers(hydroleg_tests PRIVATE ${HYDROLEG_PCH} <Simbody.h> <doctest/doctest.h>)
set_source_files_properties(test_main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON SKIP_UNITY_BUILD_INCLUSION ON)  # doctest's main: its config first
set_source_files_properties(control/test_zmp_pendulum.cpp control/test_lqr.cpp control/test_delay_predictor.cpp motion/test_lateral_push_bound.cpp model/test_tree_dynamics.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)  # Eigen's code: alone
target_include_directories(hydroleg_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/fuzz)
target_compile_definitions(hydroleg_tests PRIVATE
  HYDROLEG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HYDROLEG_BINARY="$<TARGET_FILE:hydroleg>")
# The tests run the CLI: it is linked before them, but their files compile beside it (a target
# dependency would hold every test file back until the CLI is linked).
set_target_properties(hydroleg_tests PROPERTIES LINK_DEPENDS $<TARGET_FILE:hydroleg>)
# Each doctest case becomes its own CTest test, so `ctest -j` spreads them over the cores.
find_package(doctest REQUIRED)
include(doctest)
doctest_discover_tests(hydroleg_tests)
