#include "airground/core/run_program.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>

extern char** environ;

namespace airground {

Result<int> runProgram(const ProgramRun& run) {
  std::vector<std::string> argv_text{run.program};
  argv_text.insert(argv_text.end(), run.args.begin(), run.args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  // In order, in the child only: stderr first (a relative path is relative to our folder),
  // then the folder (posix_spawn_file_actions_addchdir_np: glibc ≥ 2.29).
  if (!run.stderr_file.empty())
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, run.stderr_file.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (!run.directory.empty()) posix_spawn_file_actions_addchdir_np(&actions, run.directory.c_str());
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, run.program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0)
    return makeError(run.program + ": cannot run (" + std::strerror(spawned) + ")" +
                     (run.directory.empty() ? "" : " in " + run.directory));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return makeError(run.program + ": lost track of it (" + std::strerror(errno) + ")");
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace airground
