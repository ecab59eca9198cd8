set(clearance_deps ppsbed::human ppsbed::bullet ppsbed::eigen ppsbed::assimp)
if(TARGET ppsbed_kinematics)
  list(APPEND clearance_deps ppsbed::kinematics)
endif()
ppsbed_add_module(clearance
  SOURCES clearance.cpp human_colliders.cpp
  DEPS ${clearance_deps}
  TESTS clearance_test.cpp robot_clearance_test.cpp human_colliders_test.cpp no_allocation_test.cpp
  BENCHMARKS clearance_bench.cpp)
