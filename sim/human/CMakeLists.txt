ppsbed_add_module(human
  SOURCES skeleton.cpp
  DEPS ppsbed::msg ppsbed::config ppsbed::eigen ppsbed::assimp ppsbed::yaml)
