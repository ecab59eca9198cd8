#include "tools/batch/process.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <thread>

namespace ppsbed::tools::batch {

std::string selfExecutable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec)
    throw std::runtime_error("/proc/self/exe: cannot find the ppsbed executable: " + ec.message());
  return p.string();
}

pid_t spawnProcess(const ProcessSpec& spec) {
  if (spec.argv.empty()) throw std::invalid_argument("spawnProcess: empty argv");
  std::vector<char*> args;
  for (const auto& a : spec.argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0)
    throw std::runtime_error(std::string("cannot start a process (fork): ") + std::strerror(errno));
  if (pid > 0) return pid;
  // Child: only async-signal-safe calls from here on.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(127);  // the parent died before prctl
  signal(SIGINT, SIG_DFL);
  signal(SIGTERM, SIG_DFL);
  if (!spec.log_path.empty()) {
    const int fd = open(spec.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) _exit(126);
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
  }
  if (!spec.cwd.empty() && chdir(spec.cwd.c_str()) != 0) {
    const char msg[] = "cannot change to the working directory\n";
    [[maybe_unused]] auto n = write(STDERR_FILENO, msg, sizeof msg - 1);
    _exit(127);
  }
  execv(args[0], args.data());
  const char* why = std::strerror(errno);
  [[maybe_unused]] auto n1 = write(STDERR_FILENO, "cannot execute ", 15);
  [[maybe_unused]] auto n2 = write(STDERR_FILENO, args[0], std::strlen(args[0]));
  [[maybe_unused]] auto n3 = write(STDERR_FILENO, ": ", 2);
  [[maybe_unused]] auto n4 = write(STDERR_FILENO, why, std::strlen(why));
  [[maybe_unused]] auto n5 = write(STDERR_FILENO, "\n", 1);
  _exit(127);
}

namespace {
ExitStatus fromWait(int st) {
  ExitStatus s;
  if (WIFEXITED(st)) s.code = WEXITSTATUS(st);
  if (WIFSIGNALED(st)) s.signal = WTERMSIG(st);
  return s;
}
}  // namespace

std::string ExitStatus::describe() const {
  if (signal) return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  return "exit status " + std::to_string(code);
}

ExitStatus runProcess(const ProcessSpec& spec) {
  const pid_t pid = spawnProcess(spec);
  int st = 0;
  while (waitpid(pid, &st, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
  }
  return fromWait(st);
}

std::string fileTail(const std::string& path, std::size_t max_chars) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff from = size > static_cast<std::streamoff>(max_chars) ? size - max_chars : 0;
  in.seekg(from);
  std::string s(static_cast<std::size_t>(size - from), '\0');
  in.read(s.data(), static_cast<std::streamsize>(s.size()));
  return s;
}

std::vector<std::size_t> runJobs(const std::vector<ProcessSpec>& jobs, int parallel,
                                 const std::function<void(std::size_t)>& on_start,
                                 const std::function<void(std::size_t, ExitStatus)>& on_finish,
                                 const std::function<void()>& on_tick,
                                 const std::function<bool()>& stop_requested, double tick_s) {
  using Clock = std::chrono::steady_clock;
  if (parallel < 1) parallel = 1;
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  auto last_tick = Clock::now();
  auto stopped = [&] { return stop_requested && stop_requested(); };
  while ((next < jobs.size() && !stopped()) || !running.empty()) {
    bool changed = false;
    while (!stopped() && next < jobs.size() && static_cast<int>(running.size()) < parallel) {
      if (on_start) on_start(next);
      running[spawnProcess(jobs[next])] = next;
      ++next;
      changed = true;
    }
    if (stopped()) {
      // Interrupted: end the running children and hand their jobs back.
      std::vector<std::size_t> interrupted;
      for (const auto& [pid, i] : running) kill(pid, SIGTERM);
      for (const auto& [pid, i] : running) {
        int st = 0;
        while (waitpid(pid, &st, 0) < 0 && errno == EINTR) {
        }
        interrupted.push_back(i);
      }
      return interrupted;
    }
    int st = 0;
    const pid_t pid = waitpid(-1, &st, WNOHANG);
    if (pid > 0) {
      auto it = running.find(pid);
      if (it != running.end()) {
        const std::size_t i = it->second;
        running.erase(it);
        if (on_finish) on_finish(i, fromWait(st));
        if (on_tick) on_tick();
        last_tick = Clock::now();
      }
      continue;
    }
    if (changed || std::chrono::duration<double>(Clock::now() - last_tick).count() >= tick_s) {
      if (on_tick) on_tick();
      last_tick = Clock::now();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (on_tick) on_tick();
  return {};
}

}  // namespace ppsbed::tools::batch
