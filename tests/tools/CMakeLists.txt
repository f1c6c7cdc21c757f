# Unit tests of the hashire_cli library (tools/): frame selection, frame claims, sequence limits,
# frame patterns and the resolved settings hash. The whole-program behaviour is tests/cli's.
add_executable(tools_tests
  frame_claim_test.cpp
  frame_pattern_test.cpp
  frame_selection_test.cpp
  resolved_settings_test.cpp
  sequence_limits_test.cpp)
target_link_libraries(tools_tests PRIVATE hashire_cli GTest::gtest_main hashire_warnings)
hashire_gtests(tools_tests)
