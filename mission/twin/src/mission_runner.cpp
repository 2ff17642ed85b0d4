#include "airground/mission/mission_runner.h"

#include <chrono>
#include <ctime>
#include <thread>

#include <opencv2/core/utility.hpp>

#include "airground/control/planners/dwa_planner.h"
#include "airground/control/planners/gd_dwa_planner.h"
#include "airground/mission/coordinator_node.h"
#include "airground/mission/in_process_bus.h"
#include "airground/mission/scheduler.h"
#include "airground/mission/uav_node.h"
#include "airground/mission/ugv_node.h"

namespace airground::mission {


Result<std::unique_ptr<control::LocalPlanner>> makeLocalPlanner(const std::string& name, const UgvSpec& g,
                                                                const MissionSpec& mission, CommandLink link) {
  control::DynamicWindowParams w;
  w.max_linear_speed = g.max_linear_speed;
  w.max_angular_speed = g.max_angular_speed;
  w.max_linear_acceleration = g.max_linear_accel;
  w.max_angular_acceleration = g.max_angular_accel;
  w.robot_radius = g.radius;
  w.control_period = 1.0 / mission.planner_rate;
  // The base times a command from its last copy, and the ugv node resends a command for up
  // to one period after computing it: the command may stay applied that much longer.
  if (link == CommandLink::kLossy) w.command_hold = mission.command_timeout + w.control_period;
  w.goal_tolerance = 0.5 * mission.reach_radius;  // the node decides "reached", not the planner
  if (name == "gd-dwa") {
    auto p = control::GdDwaPlanner::create(w);
    if (!p) return makeError("--planner gd-dwa: " + p.error().message);
    return std::unique_ptr<control::LocalPlanner>(std::make_unique<control::GdDwaPlanner>(std::move(*p)));
  }
  if (name == "dwa") {
    auto p = control::DwaPlanner::create(w);
    if (!p) return makeError("--planner dwa: " + p.error().message);
    return std::unique_ptr<control::LocalPlanner>(std::make_unique<control::DwaPlanner>(std::move(*p)));
  }
  return makeError("--planner: unknown planner '" + name + "' (expected gd-dwa or dwa)");
}

Result<MissionResult> runMission(const World& world, const MissionOptions& options, TwinCamera camera) {
  auto allocator = makeTaskAllocator(options.allocator);
  if (!allocator) return allocator.error();
  std::vector<std::unique_ptr<control::LocalPlanner>> planners;
  for (const auto& g : world.ugvs) {
    auto planner = makeLocalPlanner(options.planner, g, world.mission);
    if (!planner) return planner.error();
    planners.push_back(std::move(*planner));
  }

  // OpenCV's thread count for the run, restored on every way out.
  struct OpenCvThreads {
    int saved = -1;
    explicit OpenCvThreads(int n) {
      if (n > 0) saved = cv::getNumThreads(), cv::setNumThreads(n);
    }
    ~OpenCvThreads() {
      if (saved >= 0) cv::setNumThreads(saved);
    }
  } opencv_threads(options.opencv_threads);

  InProcessBus bus;
  auto sim = SimNode::create(bus, world, {}, std::move(camera.renderer));
  if (!sim) return sim.error();
  UavParams uav_params;
  uav_params.search_threads = options.search_threads;
  uav_params.sighting_latency_frames = options.sighting_latency_frames;
  // The simulation's thread first (it renders every frame and steps the world); the
  // searches take the cores it leaves.
  uav_params.search_nice = 10;
  std::vector<std::unique_ptr<MarkerLocator>> locators;
  if (camera.locator) {
    locators.push_back(std::move(camera.locator));
    for (auto& l : camera.more_locators) locators.push_back(std::move(l));
  }
  auto uav = UavNode::create(bus, world, std::move(locators), uav_params);
  if (!uav) return uav.error();
  std::vector<std::string> ugv_names;
  for (const auto& g : world.ugvs) ugv_names.push_back(g.name);
  CoordinatorNode coordinator(bus, ugv_names, std::move(*allocator), world.area.boundary);
  std::vector<std::unique_ptr<UgvNode>> ugvs;
  for (std::size_t i = 0; i < world.ugvs.size(); ++i) {
    UgvParams p;
    p.planner_rate = world.mission.planner_rate;
    p.reach_radius = world.mission.reach_radius;
    ugvs.push_back(std::make_unique<UgvNode>(bus, world.ugvs[i].name, *planners[i], world.area.boundary, p));
  }
  GcsNode gcs(bus, world);

  // Order of the nodes = order of their tasks at equal instants: the hardware first, then
  // the robots' software, the ground station last (it logs what the instant produced).
  Scheduler scheduler(bus);
  bool ok = scheduler.add(**sim) && scheduler.add(**uav) && scheduler.add(coordinator);
  for (auto& ugv : ugvs) ok = ok && scheduler.add(*ugv);
  ok = ok && scheduler.add(gcs);
  if (!ok) return makeError("world: a node rate is not positive");

  const auto wall_start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();  // the speed on one core, whatever else runs
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count(); };
  const TimeNs limit = static_cast<TimeNs>(std::llround(world.mission.time_limit * 1e9));
  const TimeNs chunk = std::max<TimeNs>(1, static_cast<TimeNs>(std::llround(options.progress_period * 1e9)));
  auto interrupted = [&] { return options.interrupt && options.interrupt->load(); };
  bool out_of_wall_time = false;
  auto stop = [&] {
    if (options.wall_limit_s > 0.0 && !out_of_wall_time) out_of_wall_time = wall() > options.wall_limit_s;
    return (*uav)->phase() == Phase::kDone || (*sim)->failure().has_value() || interrupted() || out_of_wall_time;
  };
  TimeNs now = 0;
  while (!stop() && now < limit) {
    now = scheduler.runUntil(std::min(limit, now + chunk), stop);
    if (options.realtime) {
      const double ahead = toSeconds(now) - wall();
      if (ahead > 0) std::this_thread::sleep_for(std::chrono::duration<double>(ahead));
    }
    if (options.progress) {
      const auto& record = gcs.record();
      int reached = 0;
      for (const auto& e : record.task_ends) reached += e.outcome == TaskOutcome::kReached;
      options.progress({toSeconds(now), wall(), (*uav)->phase(), static_cast<int>(record.targets.targets.size()), reached});
    }
  }
  if ((*sim)->failure()) (*uav)->abort(now, MissionOutcome::kFailed, "simulation failed: " + *(*sim)->failure());
  if ((*uav)->phase() != Phase::kDone) {
    // Whatever a robot is still trying, the time limit (or an interrupt) ends the mission,
    // saying where it was.
    bus.deliverPending();
    const auto& record = gcs.record();
    int reached = 0;
    for (const auto& e : record.task_ends) reached += e.outcome == TaskOutcome::kReached;
    char limit_text[64];
    if (out_of_wall_time)
      std::snprintf(limit_text, sizeof limit_text, "wall-clock limit %.0f s", options.wall_limit_s);
    else
      std::snprintf(limit_text, sizeof limit_text, "time limit %.0f s", world.mission.time_limit);
    char reason[192];
    std::snprintf(reason, sizeof reason, "%s (in phase %s, %zu targets found, %d reached)",
                  interrupted() ? "interrupted" : limit_text, phaseName((*uav)->phase()),
                  record.targets.targets.size(), reached);
    (*uav)->abort(now,
                  interrupted()      ? MissionOutcome::kInterrupted
                  : out_of_wall_time ? MissionOutcome::kWallClockLimit
                                     : MissionOutcome::kTimeLimit,
                  reason);
  }
  (*uav)->finishPerception();
  bus.deliverPending();

  RunInfo run = runInfo(world, options.world_name, options.planner, options.allocator);
  endRun(run, (*uav)->outcome(), (*uav)->endReason());
  run.simulated_s = toSeconds(now);
  run.wall_s = wall();
  run.cpu_s = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  run.task_seconds = scheduler.profile();
  MissionResult result{gcs.record(), {}};
  result.summary = summarizeMission(result.record, world, run);
  return result;
}

}  // namespace airground::mission
