#include "airground/mission/process_mission.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "airground/core/child_process.h"

namespace airground::mission {
namespace {

using SteadyClock = std::chrono::steady_clock;

struct Fault {
  std::string node;
  std::string kind;  ///< kill | restart | cut
  double at_s = 0.0;
  double for_s = 0.0;
};

Result<Fault> parseFault(const std::string& spec, const std::vector<std::string>& nodes) {
  const std::string usage = "--fault: '" + spec + "' is not NODE:kill@T, NODE:restart@T or NODE:cut@T+D";
  const auto colon = spec.find(':');
  const auto at = spec.find('@');
  if (colon == std::string::npos || at == std::string::npos || at < colon) return makeError(usage);
  Fault f;
  f.node = spec.substr(0, colon);
  f.kind = spec.substr(colon + 1, at - colon - 1);
  std::string when = spec.substr(at + 1);
  if (f.kind == "cut") {
    const auto plus = when.find('+');
    if (plus == std::string::npos) return makeError(usage);
    char* end = nullptr;
    f.for_s = std::strtod(when.c_str() + plus + 1, &end);
    if (*end != '\0' || !(f.for_s > 0) || f.for_s > 3600) return makeError(usage);
    when = when.substr(0, plus);
  } else if (f.kind != "kill" && f.kind != "restart") {
    return makeError(usage);
  }
  char* end = nullptr;
  f.at_s = std::strtod(when.c_str(), &end);
  if (when.empty() || *end != '\0' || !(f.at_s >= 0) || f.at_s > 1e6) return makeError(usage);
  bool known = false;
  for (const auto& n : nodes) known = known || n == f.node;
  if (!known) return makeError("--fault: '" + spec + "': no node '" + f.node + "' in this mission");
  return f;
}

std::vector<std::string> nodeNames(const World& world) {
  std::vector<std::string> names{"gcs", "coordinator", "uav", "sim"};
  for (const auto& g : world.ugvs) names.push_back(g.name);
  return names;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

}  // namespace

Status checkFaults(const World& world, const std::vector<std::string>& faults) {
  for (const auto& spec : faults)
    if (auto f = parseFault(spec, nodeNames(world)); !f) return f.error();
  return okStatus();
}

int runProcessMission(const World& world, const ProcessMissionOptions& o) {
  std::vector<Fault> faults;
  for (const auto& spec : o.faults) {
    auto f = parseFault(spec, nodeNames(world));
    if (!f) {
      std::fprintf(stderr, "airground mission: %s\n", f.error().message.c_str());
      return 2;
    }
    faults.push_back(*f);
  }
  // This very program (/proc/self/exe runs it even when its file was replaced meanwhile, by
  // a rebuild or an upgrade), named by its path for `ps`.
  const std::string program = !o.executable.empty() ? o.executable : "/proc/self/exe";
  const std::string exe = !o.executable.empty() ? o.executable : selfPath();
  // gcs first (it records from the first instant), the sim last (it waits for all).
  std::vector<std::pair<std::string, std::vector<std::string>>> plan;
  auto node = [&](const std::string& role, const std::string& name) {
    std::vector<std::string> argv{exe, "node", role};
    if (!name.empty()) argv.insert(argv.end(), {"--name", name});
    argv.insert(argv.end(), o.common_args.begin(), o.common_args.end());
    if (role == "gcs" && !o.out.empty()) argv.insert(argv.end(), {"--out", o.out});
    if (role == "gcs" && o.quiet) argv.push_back("--quiet");
    if (role == "gcs") argv.insert(argv.end(), o.gcs_args.begin(), o.gcs_args.end());
    const std::string node_name = name.empty() ? role : name;
    for (const Fault& f : faults) {
      if (f.node != node_name) continue;
      if (f.kind == "cut")
        argv.insert(argv.end(), {"--cut-at", number(f.at_s), "--cut-for", number(f.for_s)});
      else
        argv.insert(argv.end(), {"--kill-at", number(f.at_s)});
    }
    plan.emplace_back(node_name, argv);
  };
  node("gcs", "");
  node("coordinator", "");
  for (const auto& g : world.ugvs) node("ugv", g.name);
  node("uav", "");
  node("sim", "");

  std::vector<ChildProcess> children;
  for (const auto& [name, argv] : plan) {
    const pid_t pid = spawnChild(program, argv);
    if (pid < 0) {
      std::fprintf(stderr, "airground mission: cannot start node %s: %s\n", name.c_str(), std::strerror(errno));
      stopChildren(children, o.grace_s);
      return 2;
    }
    children.push_back({name, pid, true, 0});
  }
  ChildProcess* gcs = &children.front();
  std::vector<bool> restarted(children.size(), false);
  const auto start = SteadyClock::now();
  int result = -1;
  bool stopping = false;
  while (anyRunning(children)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    reapChildren(children);
    if (stopping) continue;
    const bool interrupted = o.interrupt && o.interrupt->load();
    const double wall = std::chrono::duration<double>(SteadyClock::now() - start).count();
    std::string why;
    if (interrupted) why = "interrupted";
    if (o.wall_limit_s > 0 && wall > o.wall_limit_s) why = "wall-clock limit reached";
    for (std::size_t k = 0; k < children.size(); ++k) {
      ChildProcess& c = children[k];
      if (c.running || restarted[k] || !WIFSIGNALED(c.status) || WTERMSIG(c.status) != SIGKILL) continue;
      bool restart = false;
      for (const Fault& f : faults) restart = restart || (f.node == c.name && f.kind == "restart");
      if (!restart) continue;
      // Started again as it was, without the fault: it rejoins the running mission.
      std::vector<std::string> argv = plan[k].second;
      for (std::size_t a = 0; a + 1 < argv.size(); ++a)
        if (argv[a] == "--kill-at") argv.erase(argv.begin() + a, argv.begin() + a + 2);
      const pid_t pid = spawnChild(program, argv);
      restarted[k] = true;
      if (pid > 0)
        c.pid = pid, c.running = true, c.status = 0;
      else
        std::fprintf(stderr, "airground mission: cannot start node %s again: %s\n", c.name.c_str(), std::strerror(errno));
    }
    for (const auto& c : children) {
      if (c.running || &c == gcs || (WIFEXITED(c.status) && WEXITSTATUS(c.status) == 0)) continue;
      bool expected_death = false;  // an injected kill is the test, not a failure
      for (const Fault& f : faults) expected_death = expected_death || (f.node == c.name && f.kind == "kill");
      if (expected_death && WIFSIGNALED(c.status) && WTERMSIG(c.status) == SIGKILL) continue;
      why = "node " + c.name + " " + describeExit(c.status);
      result = 3;
      break;
    }
    if (!gcs->running) {
      // The report is written: the others end on their own (they saw the mission end).
      const auto end = SteadyClock::now();
      while (anyRunning(children) && std::chrono::duration<double>(SteadyClock::now() - end).count() < o.grace_s) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        reapChildren(children);
      }
      if (anyRunning(children)) {
        std::string left;
        for (const auto& c : children)
          if (c.running) left += " " + c.name;
        std::fprintf(stderr, "airground mission: stopping the nodes still running after the report:%s\n", left.c_str());
      }
      stopping = true;
      stopChildren(children, o.grace_s);
      break;
    }
    if (!why.empty()) {
      if (why != "interrupted") std::fprintf(stderr, "airground mission: %s; stopping every node\n", why.c_str());
      stopping = true;
      // The gcs first, so it writes the report of what it saw; then the rest.
      kill(gcs->pid, SIGTERM);
      stopChildren(children, o.grace_s);
    }
  }
  // A node that failed before the mission ended outranks what the gcs made of it.
  if (result >= 0) return result;
  return WIFEXITED(gcs->status) ? WEXITSTATUS(gcs->status) : 3;
}

}  // namespace airground::mission
