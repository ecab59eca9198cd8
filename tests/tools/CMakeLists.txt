# Tests of the ppsbed command line (plot, batch, regress, run's bad input) and of the
# batch library (tools/batch).
#   tools_unit_tests   library: sweeps, catalogue, processes, digests, progress   (unit)
#   tools_cli_tests    the built ppsbed binary on short oracle runs            (integration)
add_executable(tools_unit_tests
  batch/sweep_test.cpp batch/sweep_badinput_test.cpp batch/catalog_test.cpp batch/process_test.cpp
  batch/digest_test.cpp batch/progress_test.cpp batch/distribution_test.cpp batch/campaign_test.cpp
  batch/campaign_badinput_test.cpp batch/outcome_test.cpp batch/campaign_catalog_test.cpp)
target_link_libraries(tools_unit_tests PRIVATE ppsbed_batch ppsbed_test_main)
gtest_discover_tests(tools_unit_tests
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS unit)

add_executable(tools_cli_tests
  cli_test_util.cpp cli_badinput_test.cpp batch_test.cpp regress_test.cpp plot_test.cpp disk_full_test.cpp
  render_run_test.cpp human_test.cpp run_config_test.cpp cli_hostile_test.cpp run_signal_test.cpp
  campaign_test.cpp report_test.cpp episode_table_test.cpp
  ${PROJECT_SOURCE_DIR}/tools/ppsbed/episode_table.cpp
  cli_model_test.cpp cli_human_test.cpp bench_perception_test.cpp bench_perception_badinput_test.cpp
  cli_profile_badinput_test.cpp git_revision_test.cpp)
target_link_libraries(tools_cli_tests PRIVATE ppsbed_batch ppsbed::opencv ppsbed::eigen
  nlohmann_json::nlohmann_json ppsbed_test_main)
find_package(Git REQUIRED)  # git_revision_test.cpp: the build step's own tool
target_compile_definitions(tools_cli_tests PRIVATE PPSBED_EXE="$<TARGET_FILE:ppsbed>"
                                                   PPSBED_CMAKE="${CMAKE_COMMAND}"
                                                   PPSBED_GIT="${GIT_EXECUTABLE}")
add_dependencies(tools_cli_tests ppsbed)
gtest_discover_tests(tools_cli_tests
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS integration TIMEOUT 300)

# The campaign through Slurm (tools/slurm/local-slurm starts a single-node Slurm; root only,
# else it skips saying so). Serial: it starts and stops machine-wide daemons.
add_executable(tools_slurm_tests cli_test_util.cpp slurm/local_slurm_test.cpp)
target_link_libraries(tools_slurm_tests PRIVATE ppsbed_batch ppsbed_test_main)
target_compile_definitions(tools_slurm_tests PRIVATE PPSBED_EXE="$<TARGET_FILE:ppsbed>")
add_dependencies(tools_slurm_tests ppsbed)
gtest_discover_tests(tools_slurm_tests
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS integration TIMEOUT 300 RUN_SERIAL TRUE)

# tools/ppsbed.py (import ppsbed with tools/ on sys.path) under Debian's Python.
add_test(NAME python_ppsbed_module
         COMMAND /usr/bin/python3 -m unittest -v ppsbed_test
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_ppsbed_module PROPERTIES LABELS integration TIMEOUT 120
  ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/tools:${CMAKE_CURRENT_SOURCE_DIR};PPSBED_EXE=$<TARGET_FILE:ppsbed>;PPSBED_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

# tools/plot/plot_run.py's distance–activation panel (Debian's python3-matplotlib); the
# threshold distances against the C++ crossing of `ppsbed pps curve`.
add_test(NAME python_plot_run
         COMMAND /usr/bin/python3 -m unittest -v plot_run_test
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/plot)
set_tests_properties(python_plot_run PROPERTIES LABELS integration TIMEOUT 120
  ENVIRONMENT "PPSBED_EXE=$<TARGET_FILE:ppsbed>;PPSBED_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
