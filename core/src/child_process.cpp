#include "airground/core/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <thread>

namespace airground {

pid_t spawnChild(const std::string& program, const std::vector<std::string>& argv, const std::string& stdout_file) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  int out = -1;
  if (!stdout_file.empty()) {
    out = open(stdout_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (out < 0) return -1;
  }
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid != 0) {
    const int saved = errno;
    if (out >= 0) close(out);
    errno = saved;
    return pid;
  }
  // In the child, only async-signal-safe calls until exec (or _exit).
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent) _exit(127);
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  if (out >= 0 && dup2(out, STDOUT_FILENO) < 0) _exit(127);
  execv(program.c_str(), args.data());
  const char* what = std::strerror(errno);
  const std::string line = "airground: cannot run " + program + ": " + what + "\n";
  (void)!write(STDERR_FILENO, line.data(), line.size());
  _exit(127);
}

void reapChildren(std::vector<ChildProcess>& children) {
  while (true) {
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid <= 0) return;
    for (auto& c : children)
      if (c.pid == pid) c.running = false, c.status = status;
  }
}

bool anyRunning(const std::vector<ChildProcess>& children) {
  for (const auto& c : children)
    if (c.running) return true;
  return false;
}

void stopChildren(std::vector<ChildProcess>& children, double grace_s) {
  using Clock = std::chrono::steady_clock;
  for (auto& c : children)
    if (c.running) kill(c.pid, SIGTERM);
  const auto start = Clock::now();
  while (anyRunning(children) && std::chrono::duration<double>(Clock::now() - start).count() < grace_s) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    reapChildren(children);
  }
  for (auto& c : children)
    if (c.running) kill(c.pid, SIGKILL);
  while (anyRunning(children)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    reapChildren(children);
  }
}

std::string describeExit(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("was killed by signal ") + strsignal(WTERMSIG(status));
  return "ended";
}

std::string selfPath() {
  std::error_code ignored;
  const std::string self = std::filesystem::read_symlink("/proc/self/exe", ignored).string();
  return self.empty() ? "/proc/self/exe" : self;
}

}  // namespace airground
