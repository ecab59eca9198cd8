ppsbed_add_module(control
  SOURCES qp.cpp active_set_qp.cpp ipopt_qp.cpp
  DEPS ppsbed::eigen ppsbed::ipopt
  TESTS active_set_qp_test.cpp
  )
