# pps_kinematics_test: the taxels on the robot model (URDF, forward kinematics).
ppsbed_add_module(pps
  SOURCES profile.cpp layout.cpp pps.cpp config.cpp surface_taxels.cpp
  DEPS ppsbed::msg ppsbed::config ppsbed::eigen ppsbed::yaml
  TESTS profile_test.cpp receptive_field_test.cpp layout_test.cpp pps_test.cpp
        pps_badinput_test.cpp config_test.cpp pps_kinematics_test.cpp surface_taxels_test.cpp
  TEST_DEPS ppsbed::kinematics
  BENCHMARKS pps_bench.cpp)
# The committed model files are exactly what their generators produce.
add_test(NAME pps_taxels_up_to_date
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/gen_taxels.py
                 --check ${PROJECT_SOURCE_DIR}/models/pps/taxels.csv)
add_test(NAME pps_hri2018_profile_up_to_date
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/fit_pps_profile.py
                 --check ${PROJECT_SOURCE_DIR}/models/pps/profiles/hri2018.yaml)
set_tests_properties(pps_taxels_up_to_date pps_hri2018_profile_up_to_date PROPERTIES LABELS unit)
