#include "sim/import/isolated_read.hpp"

#include <assimp/scene.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <assimp/Importer.hpp>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

namespace ppsbed::sim::import {
namespace {

// The child's address space may grow by `extra` beyond what the parent has mapped now
// (RLIMIT_AS counts the mappings fork() copied). AddressSanitizer reserves terabytes of
// shadow memory, so there the limit is left alone (the fuzzer's -rss_limit_mb bounds it).
void limitMemory(std::uintmax_t extra) {
  if (!kChildMemoryLimited) return;
  std::uintmax_t pages = 0;
  std::ifstream("/proc/self/statm") >> pages;
  const std::uintmax_t now = pages * static_cast<std::uintmax_t>(sysconf(_SC_PAGESIZE));
  const rlimit r{static_cast<rlim_t>(now + extra), static_cast<rlim_t>(now + extra)};
  setrlimit(RLIMIT_AS, &r);
}

[[noreturn]] void childRead(int out, pid_t parent, const std::string& path, unsigned flags,
                            std::uintmax_t memory) {
  // The child ends with its parent (a run stopped by SIGKILL, a fuzzer's timeout).
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(5);  // it ended before prctl took effect
  // Nothing of the child reaches the terminal: a sanitizer report or assimp's own output
  // there would be a second message beside the parent's one line.
  const int null = open("/dev/null", O_WRONLY);
  if (null >= 0) dup2(null, STDERR_FILENO), dup2(null, STDOUT_FILENO);
  limitMemory(memory);
  int status = 0;
  std::string error;
  try {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path, flags);
    if (!scene || !scene->mRootNode) status = 3, error = importer.GetErrorString();
  } catch (const std::bad_alloc&) {
    status = 4, error = "out of memory";
  } catch (const std::exception& e) {
    status = 3, error = e.what();
  }
  for (std::size_t done = 0; done < error.size();) {
    const ssize_t n = write(out, error.data() + done, error.size() - done);
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  _exit(status);  // no atexit handlers, no leak check: the parent's state is not the child's
}

std::string describe(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    return "signal " + std::to_string(sig) + " (" + strsignal(sig) + ")";
  }
  return "exit status " + std::to_string(WEXITSTATUS(status));
}
}  // namespace

ProbeResult probeRead(const std::string& path, unsigned flags, const ProbeLimits& limits) {
  const pid_t parent = getpid();
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) return {};
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]), close(fds[1]);
    return {};
  }
  if (pid == 0) {
    close(fds[0]);
    childRead(fds[1], parent, path, flags, limits.memory_bytes);
  }
  close(fds[1]);
  ProbeResult r;
  const auto deadline = std::chrono::steady_clock::now() + limits.time;
  bool timed_out = false;
  for (char buf[4096];;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 1000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    const ssize_t n = read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // the child closed its end: it has ended
    if (r.detail.size() < 4096) r.detail.append(buf, static_cast<std::size_t>(n));
  }
  close(fds[0]);
  if (timed_out) kill(pid, SIGKILL);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out) return {ProbeResult::Kind::kTimedOut, ""};
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return {ProbeResult::Kind::kRead, ""};
  if (WIFEXITED(status) && WEXITSTATUS(status) == 3) return {ProbeResult::Kind::kRefused, r.detail};
  if (WIFEXITED(status) && WEXITSTATUS(status) == 4)
    return {ProbeResult::Kind::kCrashed, "out of memory"};
  return {ProbeResult::Kind::kCrashed, describe(status)};
}

}  // namespace ppsbed::sim::import
