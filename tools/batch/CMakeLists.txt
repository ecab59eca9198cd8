# Library code of `ppsbed batch`, `regress`, `campaign` and `report`: sweep and campaign
# files, the SQLite catalogues, child processes, digests of run outputs, baselines. Its tests are in tests/tools/batch.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
ppsbed_add_module(batch
  SOURCES process.cpp sweep.cpp run_table.cpp catalog.cpp digest.cpp progress.cpp baseline.cpp distribution.cpp
    campaign.cpp mocap.cpp outcome.cpp campaign_catalog.cpp campaign_runner.cpp
  DEPS ppsbed::scenarios ppsbed::config SQLite::SQLite3 OpenSSL::Crypto nlohmann_json::nlohmann_json fmt::fmt
  BENCHMARKS campaign_bench.cpp)
if(TARGET bench_batch)
  target_compile_definitions(bench_batch PRIVATE PPSBED_EXE="$<TARGET_FILE:ppsbed>")
endif()
