#pragma once
// Child processes of the batch and regress commands: `ppsbed run ...` started with
// fork/exec, its stdout and stderr written to a log file, at most N at a time.
//
// Children die with their parent (PR_SET_PDEATHSIG), so a batch killed with SIGKILL leaves
// no orphan run writing into a folder that the resumed batch is about to redo.
#include <sys/types.h>

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace ppsbed::tools::batch {

// The path of the running executable (/proc/self/exe), to start `ppsbed run` children.
std::string selfExecutable();

struct ProcessSpec {
  std::vector<std::string> argv;  // argv[0] is the program path
  std::string log_path;           // stdout and stderr go here (truncated); empty: inherit
  std::string cwd;                // working directory of the child; empty: ours
};

// Starts the process; throws std::runtime_error if it cannot be started (fork fails). A
// program that cannot be executed exits with status 127 and says why in its log.
pid_t spawnProcess(const ProcessSpec& spec);

// How a child ended.
struct ExitStatus {
  int code = -1;   // exit code, or -1 when killed by a signal
  int signal = 0;  // the signal that killed it, or 0
  bool ok() const { return code == 0; }
  std::string describe() const;  // "exit status 2", "killed by signal 9 (Killed)"
};

// Runs one process to the end.
ExitStatus runProcess(const ProcessSpec& spec);

// The last `max_chars` characters of a text file ("" if it cannot be read).
std::string fileTail(const std::string& path, std::size_t max_chars);

// Runs `jobs` with at most `parallel` at a time, in order. on_start(i) is called just
// before job i starts, on_finish(i, status) when it has ended. Every `tick_s` (and after
// each start/finish) on_tick() is called (progress display). When stop_requested() turns
// true (the commands pass scenarios::stopRequested(), which SIGINT and SIGTERM set while a
// scenarios::StopOnSignals lives) no new job starts, the running ones get SIGTERM, and their
// on_finish is not called: runJobs returns the indices that were interrupted.
std::vector<std::size_t> runJobs(const std::vector<ProcessSpec>& jobs, int parallel,
                                 const std::function<void(std::size_t)>& on_start,
                                 const std::function<void(std::size_t, ExitStatus)>& on_finish,
                                 const std::function<void()>& on_tick,
                                 const std::function<bool()>& stop_requested, double tick_s = 1.0);

}  // namespace ppsbed::tools::batch
