// scenarios/git_revision.cmake, the build step behind summary.json's `git_revision`: run with
// cmake -P on a throw-away git repository, it must write that repository's short HEAD, mark
// a change of a tracked file "-dirty", say "unknown" outside git, and leave an unchanged
// header untouched (so an unchanged revision rebuilds nothing).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/tools/cli_test_util.hpp"

namespace ppsbed::tools_test {
namespace {

namespace fs = std::filesystem;

std::string git(const fs::path& repo, std::vector<std::string> args) {
  std::vector<std::string> argv = {PPSBED_GIT, "-C", repo.string()};
  for (const char* c : {"user.name=ppsbed", "user.email=ppsbed@example.org"})
    argv.insert(argv.end(), {"-c", c});
  argv.insert(argv.end(), args.begin(), args.end());
  const CliResult r = runProgram(argv);
  EXPECT_EQ(r.code, 0) << "git " << args[0] << ": " << r.output;
  std::string out = r.output;
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

// Runs the script for `source` into `header`; returns the header's text. git looks no
// further up than `source`'s parent (the test's temp folder may lie inside a checkout).
std::string generate(const fs::path& source, const fs::path& header) {
  const CliResult r =
      runProgram({"/usr/bin/env", "GIT_CEILING_DIRECTORIES=" + source.parent_path().string(),
                  PPSBED_CMAKE, "-DSOURCE_DIR=" + source.string(), "-DOUT=" + header.string(), "-P",
                  std::string(PPSBED_SOURCE_DIR) + "/scenarios/git_revision.cmake"});
  EXPECT_EQ(r.code, 0) << r.output;
  return readFile(header);
}

std::string defineOf(const std::string& revision) {
  return "#define PPSBED_GIT_REVISION \"" + revision + "\"\n";
}

TEST(GitRevision, TheShortHeadThenDirtyForAChangedTrackedFileNotForAnUntrackedOne) {
  const fs::path repo = freshDir("git_revision_repo");
  const fs::path header = freshDir("git_revision_out") / "git_revision.hpp";
  git(repo, {"init", "-q"});
  std::ofstream(repo / "a.txt") << "one\n";
  git(repo, {"add", "a.txt"});
  git(repo, {"commit", "-q", "-m", "first"});
  const std::string head = git(repo, {"rev-parse", "--short", "HEAD"});
  ASSERT_FALSE(head.empty());

  EXPECT_TRUE(contains(generate(repo, header), defineOf(head)))
      << "expected " << defineOf(head) << "got " << readFile(header);

  std::ofstream(repo / "b.txt") << "untracked\n";
  EXPECT_TRUE(contains(generate(repo, header), defineOf(head)))
      << "an untracked file is not a change of the build's sources: " << readFile(header);

  std::ofstream(repo / "a.txt") << "two\n";
  EXPECT_TRUE(contains(generate(repo, header), defineOf(head + "-dirty")))
      << "expected " << defineOf(head + "-dirty") << "got " << readFile(header);

  git(repo, {"commit", "-q", "-am", "second"});
  const std::string second = git(repo, {"rev-parse", "--short", "HEAD"});
  ASSERT_NE(second, head);
  EXPECT_TRUE(contains(generate(repo, header), defineOf(second)))
      << "expected the new commit " << second << ", got " << readFile(header);
}

TEST(GitRevision, UnknownOutsideAGitRepository) {
  const fs::path plain = freshDir("git_revision_plain");
  const fs::path header = freshDir("git_revision_plain_out") / "git_revision.hpp";
  EXPECT_TRUE(contains(generate(plain, header), defineOf("unknown"))) << readFile(header);
}

TEST(GitRevision, AnUnchangedRevisionLeavesTheHeaderUntouched) {
  const fs::path plain = freshDir("git_revision_same");
  const fs::path header = freshDir("git_revision_same_out") / "git_revision.hpp";
  generate(plain, header);
  const auto old_time =
      fs::file_time_type(fs::last_write_time(header).time_since_epoch() - std::chrono::hours(1));
  fs::last_write_time(header, old_time);
  generate(plain, header);
  EXPECT_EQ(fs::last_write_time(header), old_time)
      << "expected the header not rewritten when its text is the same";
}

}  // namespace
}  // namespace ppsbed::tools_test
