ppsbed_add_module(clearance
  SOURCES clearance.cpp human_colliders.cpp
  DEPS ppsbed::human ppsbed::kinematics ppsbed::bullet ppsbed::eigen ppsbed::world
  TESTS clearance_test.cpp robot_clearance_test.cpp human_colliders_test.cpp no_allocation_test.cpp
  BENCHMARKS clearance_bench.cpp)
