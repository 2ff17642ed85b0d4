#pragma once
// Child processes that die with their parent: the mission's nodes (`mission --processes`)
// and the worlds of a study run side by side (`bench mission --jobs`). Each is this very
// program again, run through /proc/self/exe so that a rebuild under a running study cannot
// change what the next child runs.

#include <sys/types.h>

#include <string>
#include <vector>

namespace airground {

struct ChildProcess {
  std::string name;  ///< what messages call it
  pid_t pid = -1;
  bool running = false;
  int status = 0;  ///< wait status once ended
};

/// Starts `argv` as a child that gets SIGTERM when this process dies, whatever kills it,
/// with the signal mask emptied (a parent's SignalWatch blocks SIGINT and SIGTERM). The
/// program run is `program` (argv[0] is only the name `ps` shows). `stdout_file`, when not
/// empty, receives the child's standard output (created or truncated). Returns -1 with
/// errno set when it cannot start.
pid_t spawnChild(const std::string& program, const std::vector<std::string>& argv, const std::string& stdout_file = "");

/// Reaps every child that ended (any of this process's children; those in `children` get
/// their status).
void reapChildren(std::vector<ChildProcess>& children);

bool anyRunning(const std::vector<ChildProcess>& children);

/// SIGTERM to every child still running, then SIGKILL to those left after `grace_s`; returns
/// when none runs.
void stopChildren(std::vector<ChildProcess>& children, double grace_s);

/// "exited with status 3", "was killed by signal Killed".
std::string describeExit(int status);

/// The path of the running program (for argv[0]), or "/proc/self/exe" when it cannot be read.
std::string selfPath();

}  // namespace airground
