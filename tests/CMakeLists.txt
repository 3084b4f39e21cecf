add_executable(hydroleg_tests
  test_main.cpp
)
target_link_libraries(hydroleg_tests PRIVATE hydroleg_core)
target_compile_definitions(hydroleg_tests PRIVATE HYDROLEG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME hydroleg_tests COMMAND hydroleg_tests)
