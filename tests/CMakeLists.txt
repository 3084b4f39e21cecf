# One doctest binary; each test_<name>.cpp covers src/<name>.cpp.
add_executable(hydroleg_tests
  test_main.cpp
  test_hydraulic_actuator.cpp
  test_joint_controller.cpp
  test_lqr.cpp
  test_leg_ik.cpp
  test_motion.cpp
  test_scenario.cpp
  test_pendulum.cpp
  test_humanoid.cpp
  test_simulation.cpp
  test_zmp.cpp
  test_gain_scheduler.cpp
  test_ground_contact.cpp
  test_contact_force.cpp
  test_render.cpp
  test_plot.cpp
  test_bode.cpp
  test_zmp_pendulum.cpp
  test_zmp_control.cpp
  test_servo_analysis.cpp
  test_sweep.cpp
)
target_link_libraries(hydroleg_tests PRIVATE hydroleg_core)
target_compile_definitions(hydroleg_tests PRIVATE
  HYDROLEG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HYDROLEG_BINARY="$<TARGET_FILE:hydroleg>")
add_dependencies(hydroleg_tests hydroleg)
# Each doctest case becomes its own CTest test, so `ctest -j` spreads them over the cores.
find_package(doctest REQUIRED)
include(doctest)
doctest_discover_tests(hydroleg_tests)
