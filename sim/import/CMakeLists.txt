# sim/import: mesh and model files read through assimp within limits (README.md).
ppsbed_add_module(import
  SOURCES checked_import.cpp isolated_read.cpp
  DEPS ppsbed::input ppsbed::assimp fmt::fmt
  TESTS checked_import_test.cpp isolated_read_test.cpp)
