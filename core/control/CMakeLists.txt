ppsbed_add_module(control
  SOURCES qp.cpp active_set_qp.cpp ipopt_qp.cpp min_jerk.cpp reference.cpp avoidance.cpp
          controller.cpp control_config.cpp problem_samples.cpp
  DEPS ppsbed::eigen ppsbed::ipopt ppsbed::kinematics ppsbed::msg ppsbed::config
  TESTS active_set_qp_test.cpp solver_comparison_test.cpp min_jerk_test.cpp avoidance_test.cpp
        controller_test.cpp controller_alloc_test.cpp
        controller_badinput_test.cpp control_config_test.cpp reference_test.cpp
  BENCHMARKS control_bench.cpp)
