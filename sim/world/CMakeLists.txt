ppsbed_add_module(world
  SOURCES robot_world.cpp mesh_loader.cpp chain_dynamics.cpp link_surface.cpp
  DEPS ppsbed::kinematics ppsbed::pps ppsbed::bullet ppsbed::assimp ppsbed::import
  TESTS robot_world_test.cpp mesh_loader_test.cpp mesh_loader_badinput_test.cpp chain_dynamics_test.cpp link_surface_test.cpp
  BENCHMARKS world_bench.cpp)
