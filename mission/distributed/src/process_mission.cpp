#include "airground/mission/process_mission.h"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>

namespace airground::mission {
namespace {

using SteadyClock = std::chrono::steady_clock;

struct Child {
  std::string name;
  pid_t pid = -1;
  bool running = false;
  int status = 0;  ///< wait status once ended
};

std::string describe(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("was killed by signal ") + strsignal(WTERMSIG(status));
  return "ended";
}

/// Starts `argv` as a child that dies with this process; -1 with errno on failure.
pid_t spawn(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid != 0) return pid;
  // In the child: die with the parent, whatever kills it; take SIGINT/SIGTERM as usual
  // (the parent's SignalWatch had them blocked, and the mask is inherited through exec).
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != parent) _exit(127);
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  execv(args[0], args.data());
  std::fprintf(stderr, "airground mission: cannot run %s: %s\n", args[0], std::strerror(errno));
  _exit(127);
}

/// Reaps every child that ended.
void reap(std::vector<Child>& children) {
  while (true) {
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid <= 0) return;
    for (auto& c : children)
      if (c.pid == pid) c.running = false, c.status = status;
  }
}

bool anyRunning(const std::vector<Child>& children) {
  for (const auto& c : children)
    if (c.running) return true;
  return false;
}

/// SIGTERM to every child still running, then SIGKILL to those left after `grace_s`.
void stopAll(std::vector<Child>& children, double grace_s) {
  for (auto& c : children)
    if (c.running) kill(c.pid, SIGTERM);
  const auto start = SteadyClock::now();
  while (anyRunning(children) &&
         std::chrono::duration<double>(SteadyClock::now() - start).count() < grace_s) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    reap(children);
  }
  for (auto& c : children)
    if (c.running) kill(c.pid, SIGKILL);
  while (anyRunning(children)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    reap(children);
  }
}

}  // namespace

int runProcessMission(const World& world, const ProcessMissionOptions& o) {
  const std::string exe = o.executable.empty() ? "/proc/self/exe" : o.executable;
  // gcs first (it records from the first instant), the sim last (it waits for all).
  std::vector<std::pair<std::string, std::vector<std::string>>> plan;
  auto node = [&](const std::string& role, const std::string& name) {
    std::vector<std::string> argv{exe, "node", role};
    if (!name.empty()) argv.insert(argv.end(), {"--name", name});
    argv.insert(argv.end(), o.common_args.begin(), o.common_args.end());
    if (role == "gcs" && !o.out.empty()) argv.insert(argv.end(), {"--out", o.out});
    if (role == "gcs" && o.quiet) argv.push_back("--quiet");
    plan.emplace_back(name.empty() ? role : name, argv);
  };
  node("gcs", "");
  node("coordinator", "");
  for (const auto& g : world.ugvs) node("ugv", g.name);
  node("uav", "");
  node("sim", "");

  std::vector<Child> children;
  for (const auto& [name, argv] : plan) {
    const pid_t pid = spawn(argv);
    if (pid < 0) {
      std::fprintf(stderr, "airground mission: cannot start node %s: %s\n", name.c_str(), std::strerror(errno));
      stopAll(children, o.grace_s);
      return 2;
    }
    children.push_back({name, pid, true, 0});
  }
  Child* gcs = &children.front();
  const auto start = SteadyClock::now();
  int result = -1;
  bool stopping = false;
  while (anyRunning(children)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    reap(children);
    if (stopping) continue;
    const bool interrupted = o.interrupt && o.interrupt->load();
    const double wall = std::chrono::duration<double>(SteadyClock::now() - start).count();
    std::string why;
    if (interrupted) why = "interrupted";
    if (o.wall_limit_s > 0 && wall > o.wall_limit_s) why = "wall-clock limit reached";
    for (const auto& c : children) {
      if (c.running || &c == gcs || (WIFEXITED(c.status) && WEXITSTATUS(c.status) == 0)) continue;
      why = "node " + c.name + " " + describe(c.status);
      result = 3;
      break;
    }
    if (!gcs->running) {
      // The report is written: the others end on their own (they saw the mission end).
      const auto end = SteadyClock::now();
      while (anyRunning(children) && std::chrono::duration<double>(SteadyClock::now() - end).count() < o.grace_s) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        reap(children);
      }
      if (anyRunning(children)) {
        std::string left;
        for (const auto& c : children)
          if (c.running) left += " " + c.name;
        std::fprintf(stderr, "airground mission: stopping the nodes still running after the report:%s\n", left.c_str());
      }
      stopping = true;
      stopAll(children, o.grace_s);
      break;
    }
    if (!why.empty()) {
      if (why != "interrupted") std::fprintf(stderr, "airground mission: %s; stopping every node\n", why.c_str());
      stopping = true;
      // The gcs first, so it writes the report of what it saw; then the rest.
      kill(gcs->pid, SIGTERM);
      stopAll(children, o.grace_s);
    }
  }
  // A node that failed before the mission ended outranks what the gcs made of it.
  if (result >= 0) return result;
  return WIFEXITED(gcs->status) ? WEXITSTATUS(gcs->status) : 3;
}

}  // namespace airground::mission
