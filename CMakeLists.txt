cmake_minimum_required(VERSION 3.25)
project(ppsbed VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PPSBED_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PPSBED_BENCHMARKS "Build the Google Benchmark binaries" ON)
option(PPSBED_UNIT_ONLY "Build only libraries and unit tests (sanitizer CI)" OFF)
option(PPSBED_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; tools/fuzz)" OFF)

add_compile_options(-Wall -Wextra)
if(PPSBED_FUZZ)
  # Coverage for libFuzzer in every library, ASan + UBSan; the harnesses link -fsanitize=fuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PPSBED_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/dependencies.cmake)
include(cmake/ppsbed_module.cmake)

enable_testing()
include(GoogleTest)

# Where the library finds its data files when nothing else is said (tests, tools).
set(PPSBED_SOURCE_DIR "${PROJECT_SOURCE_DIR}")
add_compile_definitions(PPSBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                        PPSBED_VERSION="${PROJECT_VERSION}")

# Modules are found by their CMakeLists.txt, so each lands without touching this file.
ppsbed_add_subdirectories(core)
ppsbed_add_subdirectories(sim)
add_subdirectory(scenarios)
# The command-line program and its tests are not part of the sanitizer unit build.
if(NOT PPSBED_UNIT_ONLY)
  add_subdirectory(tools)
  add_subdirectory(tests)
elseif(PPSBED_FUZZ)
  # The sweep and baseline harnesses read with tools/batch's loaders.
  add_subdirectory(tools/batch)
endif()
# The fuzz harnesses' corpus replays (every build) and the harnesses (PPSBED_FUZZ).
add_subdirectory(tests/fuzz)
