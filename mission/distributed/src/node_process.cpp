#include "airground/mission/node_process.h"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <thread>

#include "airground/mission/coordinator_node.h"
#include "airground/mission/gcs_node.h"
#include "airground/mission/mission_report.h"
#include "airground/mission/mission_runner.h"
#include "airground/mission/mission_summary.h"
#include "airground/mission/scheduler.h"
#include "airground/mission/sim_node.h"
#include "airground/mission/task_allocator.h"
#include "airground/mission/topics.h"
#include "airground/mission/twin_camera.h"
#include "airground/mission/uav_node.h"
#include "airground/mission/ugv_node.h"

namespace airground::mission {
namespace {

using SteadyClock = std::chrono::steady_clock;

double secondsSince(SteadyClock::time_point t0) {
  return std::chrono::duration<double>(SteadyClock::now() - t0).count();
}

/// What every node process shares: its bus, its name, and the end of the mission.
class Process {
public:
  Process(DdsBus& bus, const World& world, const NodeProcessOptions& o)
      : bus_(bus), world_(world), o_(o), name_(o.name.empty() ? o.role : o.name) {
    bus_.subscribe<SimClock>(topics::clock(), [this](const SimClock& c) {
      // A clock that leaps (another simulator's on this domain, a corrupt stamp) would have
      // the scheduler step every tick up to it: ignored, and said once.
      if (clock_ && c.stamp_ns > *clock_ + kLargestClockStep) {
        if (!warned_clock_) fail("ignoring a clock that leaps from " + std::to_string(toSeconds(*clock_)) + " s to " +
                                 std::to_string(toSeconds(c.stamp_ns)) + " s (another clock on this DDS domain?)");
        warned_clock_ = true;
        return;
      }
      if (c.stamp_ns < 0) return;  // the first one may be anything ≥ 0: a node can join late
      if (!clock_ || c.stamp_ns > *clock_) clock_ = c.stamp_ns;
    });
    bus_.subscribe<MissionPhase>(topics::missionPhase(), [this](const MissionPhase& p) {
      if (p.phase == Phase::kDone) ended_ = true;
    });
    bus_.subscribe<NodeStatus>(topics::nodes(), [this](const NodeStatus& s) { nodes_[s.node] = s; });
  }

  const std::string& name() const { return name_; }
  bool interrupted() const { return o_.interrupt && o_.interrupt->load(); }
  bool ended() const { return ended_; }
  const std::map<std::string, NodeStatus>& nodes() const { return nodes_; }

  void announce(NodeStatus::State state) {
    NodeStatus s;
    s.stamp_ns = clock_.value_or(0);
    s.node = name_;
    s.role = o_.role;
    s.pid = static_cast<std::uint32_t>(getpid());
    s.state = state;
    bus_.publish(topics::nodes(), s);
  }

  /// The node's heartbeat: its status again once a wall second, so that a peer that lost
  /// sight of it (a cut link) sees it back as soon as the link returns.
  void heartbeat() {
    if (secondsSince(last_beat_) < 1.0) return;
    last_beat_ = SteadyClock::now();
    announce(NodeStatus::State::kRunning);
  }

  /// Whether node `name` was seen and is now lost (its lease ran out).
  bool lost(const std::string& name) const {
    const auto it = nodes_.find(name);
    return it != nodes_.end() && it->second.state == NodeStatus::State::kLost;
  }

  void fail(const std::string& message) const {
    std::fprintf(stderr, "airground node %s: %s\n", name_.c_str(), message.c_str());
  }

  /// Runs `node`'s tasks on the sim clock (or the steady clock) until `done()`; `each(now)`
  /// after every advance. 0, or 3 when no clock came or it stopped for peer_timeout_s.
  int follow(Node& node, const std::function<bool()>& done, const std::function<void(TimeNs)>& each = {}) {
    const auto start = SteadyClock::now();
    auto now = [&]() -> std::optional<TimeNs> {
      if (o_.wall_clock) return static_cast<TimeNs>(std::llround(secondsSince(start) * 1e9));
      return clock_;
    };
    while (!now()) {
      if (interrupted()) return 0;
      if (secondsSince(start) > o_.peer_timeout_s) {
        char text[160];
        std::snprintf(text, sizeof text, "no clock from the sim after %.0f s (is `airground node sim` running on DDS domain %u?)",
                      o_.peer_timeout_s, o_.dds.domain_id);
        fail(text);
        return 3;
      }
      bus_.waitForData(0.1);
      bus_.deliverPending();
    }
    Scheduler scheduler(bus_, *now());
    if (!scheduler.add(node)) {
      fail("a task rate is not positive");
      return 2;
    }
    TimeNs last = *now();
    auto last_advance = SteadyClock::now();
    while (!done() && !interrupted()) {
      bus_.waitForData(o_.wall_clock ? 0.002 : 0.02);
      bus_.deliverPending();
      heartbeat();
      const TimeNs t = *now();
      if (t > last) {
        bus_.setNow(t);
        scheduler.runUntil(t, done);
        last = t;
        last_advance = SteadyClock::now();
        faults(t);
        if (each) each(t);
      } else if (secondsSince(last_advance) > o_.peer_timeout_s) {
        char text[128];
        std::snprintf(text, sizeof text, "the clock stopped %.0f s ago at %.1f s (the sim is gone)", o_.peer_timeout_s,
                      toSeconds(last));
        fail(text);
        return 3;
      }
    }
    return 0;
  }

  /// Keeps delivering for a moment, so what this process wrote last reaches its readers
  /// (reliable writers resend until acknowledged) before the process goes.
  void linger(double seconds) {
    const auto start = SteadyClock::now();
    while (secondsSince(start) < seconds) {
      bus_.waitForData(0.02);
      bus_.deliverPending();
    }
  }

  std::optional<TimeNs> clock() const { return clock_; }

  /// The injected faults due at `now` (NodeProcessOptions).
  void faults(TimeNs now) {
    const double t = toSeconds(now);
    if (o_.kill_at_s >= 0 && t >= o_.kill_at_s) {
      std::fflush(nullptr);
      raise(SIGKILL);
    }
    if (o_.cut_at_s >= 0 && t >= o_.cut_at_s && !cut_) {
      cut_ = true;
      if (const Status s = bus_.cutLink(o_.cut_for_s); !s) fail(s.error().message);
    }
  }

private:
  DdsBus& bus_;
  const World& world_;
  const NodeProcessOptions& o_;
  std::string name_;
  std::optional<TimeNs> clock_;
  bool ended_ = false;
  std::map<std::string, NodeStatus> nodes_;
  SteadyClock::time_point last_beat_ = SteadyClock::now();
  bool cut_ = false;
  bool warned_clock_ = false;
  /// Simulated seconds one clock message may advance at most (the sim sends one per
  /// 10 ms; lost ones and a slow node make steps of a few).
  static constexpr TimeNs kLargestClockStep = 60 * kNanosecondsPerSecond;
};

/// Every node the world's mission needs, by name.
std::vector<std::string> missionNodes(const World& world) {
  std::vector<std::string> names{world.uav.name, "coordinator", "gcs"};
  for (const auto& g : world.ugvs) names.push_back(g.name);
  return names;
}

int runSim(DdsBus& bus, const World& world, const NodeProcessOptions& o, Process& process) {
  auto camera = makeTwinCamera(world);
  if (!camera) {
    process.fail(camera.error().message);
    return 2;
  }
  auto sim = SimNode::create(bus, world, {}, std::move(camera->renderer));
  if (!sim) {
    process.fail(sim.error().message);
    return 2;
  }
  process.announce(NodeStatus::State::kRunning);

  // Time starts when every node is there (each announces itself once it has subscribed).
  const auto start = SteadyClock::now();
  const std::vector<std::string> expected = missionNodes(world);
  while (true) {
    std::string missing;
    for (const auto& n : expected) {
      const auto it = process.nodes().find(n);
      if (it == process.nodes().end() || it->second.state != NodeStatus::State::kRunning)
        missing += (missing.empty() ? "" : ", ") + n;
    }
    if (missing.empty()) break;
    if (process.interrupted()) return 0;
    process.heartbeat();
    if (secondsSince(start) > o.peer_timeout_s) {
      char text[96];
      std::snprintf(text, sizeof text, "after %.0f s on DDS domain %u, still no node ", o.peer_timeout_s, o.dds.domain_id);
      process.fail(text + missing);
      return 3;
    }
    bus.waitForData(0.1);
    bus.deliverPending();
  }

  Scheduler scheduler(bus);
  scheduler.add(**sim);
  scheduler.add(PeriodicTask{"sim/clock", o.clock_rate_hz, [&](TimeNs t) {
                               bus.setNow(t);
                               bus.publish(topics::clock(), SimClock{t});
                             }});
  const TimeNs period = static_cast<TimeNs>(std::llround(1e9 / o.clock_rate_hz));
  // The UAV ends the mission at its time limit; past it and a grace, the sim stops itself.
  const TimeNs limit = static_cast<TimeNs>(std::llround((world.mission.time_limit + 10.0) * 1e9));
  auto run_start = SteadyClock::now();
  TimeNs paced_from = 0;
  auto stop = [&] { return process.ended() || (*sim)->failure().has_value() || process.interrupted(); };
  TimeNs now = 0;
  while (!stop()) {
    now = scheduler.runUntil(now + period, stop);
    process.heartbeat();
    process.faults(now);
    if (now >= limit) {
      process.fail("the UAV did not end the mission by its time limit");
      process.announce(NodeStatus::State::kStopped);
      return 1;
    }
    // Pace: simulated time runs `rate` times as fast as the wall clock. A sim that fell
    // behind (starved of CPU) never catches up in a burst: physics run ahead of the
    // commands of the nodes that close the loops through it. It goes on from where it
    // is, slower than `rate`.
    const double ahead = toSeconds(now - paced_from) / o.rate - secondsSince(run_start);
    if (ahead > 0) {
      std::this_thread::sleep_for(std::chrono::duration<double>(ahead));
    } else if (ahead < -toSeconds(period) / o.rate) {
      run_start = SteadyClock::now();
      paced_from = now;
    }
  }
  if ((*sim)->failure()) {
    process.fail("simulation failed: " + *(*sim)->failure());
    process.announce(NodeStatus::State::kStopped);
    return 1;
  }
  process.announce(NodeStatus::State::kStopped);
  process.linger(0.3);
  return 0;
}

int runUav(DdsBus& bus, const World& world, const NodeProcessOptions&, Process& process) {
  auto camera = makeTwinCamera(world);
  if (!camera) {
    process.fail(camera.error().message);
    return 2;
  }
  // Detection inline, on the node's one thread: `mission --processes` puts every node on one
  // host, where a second busy thread in the UAV takes a core from the ground robots' planners
  // (with 30 % packet loss on 2 cores their loops then lag). The in-process twin, where
  // nothing else waits, searches on its own thread.
  UavParams uav_params;
  uav_params.search_threads = 0;
  // Searched inline, a frame's markers are in before the node does anything else: nothing
  // waits for them, and the list carries them at once.
  uav_params.sighting_latency_frames = 0;
  auto uav = UavNode::create(bus, world, std::move(camera->locator), uav_params);
  if (!uav) {
    process.fail(uav.error().message);
    return 2;
  }
  process.announce(NodeStatus::State::kRunning);
  const TimeNs limit = static_cast<TimeNs>(std::llround(world.mission.time_limit * 1e9));
  // Its own end, or the ground station's (the wall-clock limit).
  const int rc = process.follow(**uav, [&] { return (*uav)->phase() == Phase::kDone || process.ended(); }, [&](TimeNs now) {
    if (now >= limit && (*uav)->phase() != Phase::kDone) {
      char reason[128];
      std::snprintf(reason, sizeof reason, "time limit %.0f s (in phase %s)", world.mission.time_limit,
                    phaseName((*uav)->phase()));
      (*uav)->abort(now, MissionOutcome::kTimeLimit, reason);
    }
  });
  if (process.interrupted() && (*uav)->phase() != Phase::kDone && !process.ended())
    (*uav)->abort(process.clock().value_or(0), MissionOutcome::kInterrupted,
                  "interrupted (in phase " + std::string(phaseName((*uav)->phase())) + ")");
  (*uav)->finishPerception();  // the last frame's sightings reach the ground station
  process.announce(NodeStatus::State::kStopped);
  process.linger(0.5);
  return rc;
}

int runCoordinator(DdsBus& bus, const World& world, const NodeProcessOptions& o, Process& process) {
  auto allocator = makeTaskAllocator(o.allocator);
  if (!allocator) {
    process.fail(allocator.error().message);
    return 2;
  }
  std::vector<std::string> ugvs;
  for (const auto& g : world.ugvs) ugvs.push_back(g.name);
  CoordinatorNode coordinator(bus, ugvs, std::move(*allocator), world.area.boundary);
  process.announce(NodeStatus::State::kRunning);
  const int rc = process.follow(coordinator, [&] { return process.ended(); });
  process.announce(NodeStatus::State::kStopped);
  process.linger(0.3);
  return rc;
}

/// A ground robot's node that stands still, streaming zero Twists at its planner's rate,
/// while the coordinator is lost: a robot must not drive on at its last command.
class GuardedUgv final : public Node {
public:
  GuardedUgv(Bus& bus, UgvNode& ugv, std::function<bool()> hold) : bus_(bus), ugv_(ugv), hold_(std::move(hold)) {}
  std::string name() const override { return ugv_.name(); }
  std::vector<PeriodicTask> tasks() override {
    std::vector<PeriodicTask> tasks = ugv_.tasks();
    for (auto& t : tasks) {
      t.step = [this, step = std::move(t.step)](TimeNs now) {
        if (!hold_()) return step(now);
        VelocityCommand stop;
        stop.stamp_ns = now;
        stop.robot = ugv_.name();
        bus_.publish(topics::velocityCommand(ugv_.name()), stop);
      };
    }
    return tasks;
  }

private:
  Bus& bus_;
  UgvNode& ugv_;
  std::function<bool()> hold_;
};

int runUgv(DdsBus& bus, const World& world, const NodeProcessOptions& o, Process& process) {
  const UgvSpec* spec = nullptr;
  for (const auto& g : world.ugvs)
    if (g.name == process.name()) spec = &g;
  // Its commands cross DDS, best effort: one may be the last to arrive for a while.
  auto planner = makeLocalPlanner(o.planner, *spec, world.mission, CommandLink::kLossy);
  if (!planner) {
    process.fail(planner.error().message);
    return 2;
  }
  UgvParams p;
  p.planner_rate = world.mission.planner_rate;
  p.reach_radius = world.mission.reach_radius;
  p.command_resend_rate = 3.0 * world.mission.planner_rate;
  UgvNode ugv(bus, process.name(), **planner, world.area.boundary, p);
  GuardedUgv guarded(bus, ugv, [&] { return process.lost("coordinator"); });
  process.announce(NodeStatus::State::kRunning);
  const int rc = process.follow(guarded, [&] { return process.ended(); });
  // The robot must not drive on at its last command (a TurtleBot3 would): stop it.
  for (int k = 0; k < 3; ++k) {
    VelocityCommand stop;
    stop.stamp_ns = process.clock().value_or(0);
    stop.robot = process.name();
    bus.publish(topics::velocityCommand(process.name()), stop);
    process.linger(0.05);
  }
  process.announce(NodeStatus::State::kStopped);
  process.linger(0.2);
  return rc;
}

int runGcs(DdsBus& bus, const World& world, const NodeProcessOptions& o, Process& process) {
  if (!o.out.empty()) {
    // Before the run: a folder that cannot be written would otherwise lose the whole run.
    if (const Status folder = prepareReportFolder(o.out); !folder) {
      process.fail(folder.error().message);
      return 2;
    }
  }
  GcsNode gcs(bus, world);
  process.announce(NodeStatus::State::kRunning);
  const auto start = SteadyClock::now();
  const std::clock_t cpu_start = std::clock();
  // The UAV lost, the mission cannot go on: the ground station ends it, and every node
  // (the ground robots: with a zero Twist) stops.
  const std::string uav = world.uav.name;
  bool uav_lost = false;
  bool out_of_wall_time = false;
  int rc = process.follow(gcs, [&] { return process.ended(); }, [&](TimeNs now) {
    if (o.max_wall_s > 0.0 && !out_of_wall_time && !uav_lost && secondsSince(start) > o.max_wall_s) {
      out_of_wall_time = true;  // the same end as the in-process run's --max-wall
      const MissionRecord& r = gcs.record();
      int reached = 0;
      for (const auto& e : r.task_ends) reached += e.outcome == TaskOutcome::kReached;
      char reason[192];
      std::snprintf(reason, sizeof reason, "wall-clock limit %.0f s (in phase %s, %zu targets found, %d reached)",
                    o.max_wall_s, r.phases.empty() ? "idle" : phaseName(r.phases.back().phase),
                    r.targets.targets.size(), reached);
      bus.publish(topics::missionPhase(), MissionPhase{now, Phase::kDone, reason, MissionOutcome::kWallClockLimit});
      return;
    }
    if (uav_lost || out_of_wall_time || !process.lost(uav)) return;
    uav_lost = true;
    char reason[96];
    std::snprintf(reason, sizeof reason, "UAV lost (no liveliness from node %s for %.1f s)", uav.c_str(),
                  o.dds.lost_after_s);
    bus.publish(topics::missionPhase(), MissionPhase{now, Phase::kDone, reason, MissionOutcome::kUavLost});
  });
  process.linger(0.5);  // the last task ends and the UAV's landing
  const MissionRecord& record = gcs.record();
  RunInfo run = runInfo(world, o.world_name, o.planner, o.allocator);
  run.bus = "dds";
  run.rate = o.rate;
  if (!record.phases.empty() && record.phases.back().phase == Phase::kDone) {
    endRun(run, record.phases.back().outcome, record.phases.back().end_reason);
  } else {
    int reached = 0;
    for (const auto& e : record.task_ends) reached += e.outcome == TaskOutcome::kReached;
    char reason[160];
    std::snprintf(reason, sizeof reason, "%s (in phase %s, %zu targets found, %d reached)",
                  process.interrupted() ? "interrupted" : "the mission's processes stopped",
                  record.phases.empty() ? "idle" : phaseName(record.phases.back().phase), record.targets.targets.size(),
                  reached);
    endRun(run, process.interrupted() ? MissionOutcome::kInterrupted : MissionOutcome::kStopped, reason);
  }
  run.simulated_s = toSeconds(process.clock().value_or(0));
  run.wall_s = secondsSince(start);
  run.cpu_s = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;  // this process only
  const MissionSummary summary = summarizeMission(record, world, run);
  const Status written = o.out.empty() ? okStatus() : writeMissionReport(o.out, record, world, summary);
  if (!o.quiet) printMissionSummary(summary, written ? o.out : "");
  std::fflush(stdout);
  if (!written) {
    process.fail(written.error().message);
    return 2;
  }
  process.announce(NodeStatus::State::kStopped);
  process.linger(0.1);
  if (rc != 0) return rc;
  return summary.success ? 0 : 1;
}

}  // namespace

const char* nodeRoles() { return "sim, uav, coordinator, ugv, gcs"; }

Status checkNodeProcessOptions(const World& world, const NodeProcessOptions& o) {
  static const std::set<std::string> roles{"sim", "uav", "coordinator", "ugv", "gcs"};
  if (!roles.count(o.role))
    return makeError("ROLE: unknown node role '" + o.role + "' (expected one of " + nodeRoles() + ")");
  if (o.role == "ugv") {
    if (o.name.empty()) return makeError("--name: a ugv node needs the name of its robot (e.g. --name ugv0)");
    bool known = false;
    std::string names;
    for (const auto& g : world.ugvs) {
      known = known || g.name == o.name;
      names += (names.empty() ? "" : ", ") + g.name;
    }
    if (!known) return makeError("--name: the world has no ground robot '" + o.name + "' (it has " + names + ")");
  }
  if (!(o.rate > 0.0) || !std::isfinite(o.rate) || o.rate > 1000.0)
    return makeError("--rate: must be a number in (0, 1000] (simulated seconds per wall second)");
  if (!(o.peer_timeout_s > 0.0) || !std::isfinite(o.peer_timeout_s))
    return makeError("--peer-timeout: must be a positive number of seconds");
  if (!(o.clock_rate_hz >= 1.0) || !(o.clock_rate_hz <= 10000.0))
    return makeError("--clock-rate: must be in [1, 10000] Hz");
  return okStatus();
}

int runNodeProcess(const World& world, const NodeProcessOptions& o) {
  if (const Status s = checkNodeProcessOptions(world, o); !s) {
    std::fprintf(stderr, "airground node: %s\n", s.error().message.c_str());
    return 2;
  }
  auto bus = DdsBus::create(o.dds);
  if (!bus) {
    std::fprintf(stderr, "airground node %s: %s\n", o.role.c_str(), bus.error().message.c_str());
    return 2;
  }
  NodeProcessOptions named = o;
  if (named.role == "uav" && named.name.empty()) named.name = world.uav.name;
  Process process(**bus, world, named);
  if (o.role == "sim") return runSim(**bus, world, named, process);
  if (o.role == "uav") return runUav(**bus, world, named, process);
  if (o.role == "coordinator") return runCoordinator(**bus, world, named, process);
  if (o.role == "ugv") return runUgv(**bus, world, named, process);
  return runGcs(**bus, world, named, process);
}

}  // namespace airground::mission
