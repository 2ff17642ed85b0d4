#include "airground/control/evaluation/planner_episode.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <limits>

namespace airground::control {
namespace {

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

}  // namespace

EpisodeResult runPlannerEpisode(const LocalPlanner& planner, const PlannerScene& scene, const EpisodeParams& params) {
  EpisodeResult result;
  auto lidar = ScanSimulator::create(params.lidar);
  auto robot = UnicycleModel::create(params.robot);
  if (!lidar || !robot) return result;  // invalid simulation parameters: nothing run

  const double radius = planner.windowParams().robot_radius;
  const double period = planner.windowParams().control_period;
  const double dt = std::min(params.simulation_step, period);
  UnicycleState state;
  state.pose = scene.start;
  VelocityCommand command;
  result.min_clearance = scene.field.signedDistance(state.pose.position) - radius;
  double next_plan = 0.0;
  for (double t = 0.0; t < params.time_limit; t += dt) {
    if (t >= next_plan - 1e-9) {
      next_plan += period;
      const LidarScan scan = lidar->simulate(state.pose, scene.field);
      const PlannerInput input{state.pose, state.velocity, scene.goal, &scan};
      const double cpu_begin = params.time_cycles ? threadCpuSeconds() : 0.0;
      const auto begin = std::chrono::steady_clock::now();
      const PlanResult plan = planner.computeVelocity(input);
      const auto end = std::chrono::steady_clock::now();
      if (params.time_cycles) {
        result.cycle_cpu_seconds.push_back(threadCpuSeconds() - cpu_begin);
        result.cycle_seconds.push_back(std::chrono::duration<double>(end - begin).count());
      }
      result.cycle_evaluations.push_back(plan.cost_evaluations);
      if (plan.status == PlanStatus::kGoalReached) {
        result.success = true;
        result.time_to_goal = t;
        break;
      }
      command = plan.command;
    }
    auto next = robot->step(state, command, dt);
    if (!next) break;
    result.path_length += (next->pose.position - state.pose.position).norm();
    state = *next;
    const double clearance = scene.field.signedDistance(state.pose.position) - radius;
    result.min_clearance = std::min(result.min_clearance, clearance);
    if (clearance < 0.0) {
      result.collision = true;
      break;
    }
  }
  return result;
}

}  // namespace airground::control
