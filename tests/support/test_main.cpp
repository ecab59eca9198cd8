// The main of every ppsbed test binary. CTest runs each test case as its own process, two
// at a time in CI, and many tests write files under testing::TempDir(): each process gets a
// fresh folder of its own (TEST_TMPDIR, which TempDir() reads) so that two tests never
// write the same file. The folder is removed when every test passed and kept, with its path
// printed, when one failed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  namespace fs = std::filesystem;
  const char* base = std::getenv("TEST_TMPDIR");
  std::string pattern =
      (base && *base ? std::string(base) : fs::temp_directory_path().string()) + "/ppsbed_XXXXXX";
  if (!mkdtemp(pattern.data())) {
    std::cerr << "test main: cannot create a temporary folder from " << pattern << "\n";
    return 2;
  }
  setenv("TEST_TMPDIR", pattern.c_str(), 1);
  const int rc = RUN_ALL_TESTS();
  std::error_code ec;
  if (rc == 0)
    fs::remove_all(pattern, ec);
  else
    std::cerr << "test main: the failed tests' files are in " << pattern << "\n";
  return rc;
}
