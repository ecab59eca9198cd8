set(PPS_TESTS profile_test.cpp receptive_field_test.cpp layout_test.cpp pps_test.cpp
    pps_badinput_test.cpp)
set(PPS_TEST_DEPS)
ppsbed_add_module(pps
  SOURCES profile.cpp layout.cpp pps.cpp
  DEPS ppsbed::msg ppsbed::config ppsbed::eigen
  TESTS ${PPS_TESTS}
  TEST_DEPS ${PPS_TEST_DEPS})
