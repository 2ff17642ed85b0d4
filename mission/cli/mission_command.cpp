#include "mission_command.h"

#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <utility>
#include <sstream>
#include <cctype>
#include <fstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "airground/core/child_process.h"
#include "airground/core/input_file.h"
#include "airground/core/signal_watch.h"

#include "airground/mission/dds_bus.h"
#include "airground/mission/dds_latency.h"
#include "airground/mission/error_budget.h"
#include "airground/mission/mission_report.h"
#include "airground/mission/mission_runner.h"
#include "airground/mission/mission_study.h"
#include "airground/mission/node_process.h"
#include "airground/mission/process_mission.h"
#include "airground/mission/twin_camera.h"
#include "airground/mission/world_file.h"
#include "airground/mission/world_generator.h"
#include "default_world.h"

namespace airground::mission {
namespace {

namespace fs = std::filesystem;

/// The world file at `path`, or the built-in one when `path` is empty, with the name its
/// errors and the summary use; on an error, prints it as `command`'s one line.
std::optional<std::pair<std::string, World>> worldOrBuiltIn(const std::string& path, const char* builtin_yaml,
                                                            const char* builtin_name, const char* command) {
  const std::string name = path.empty() ? std::string(builtin_name) + " (built in)" : path;
  auto world = path.empty() ? parseWorld(builtin_yaml, name) : loadWorldFile(path);
  if (!world) {
    std::fprintf(stderr, "%s: %s\n", command, world.error().message.c_str());
    return std::nullopt;
  }
  return std::make_pair(name, std::move(*world));
}

std::string oneDecimal(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", v);
  return buffer;
}

void printProgress(const MissionProgress& p) {
  std::fprintf(stderr, "\r%7.1f s simulated  %6.1f s wall  %5.1fx  %-11s targets %d  reached %d ", p.simulated_s,
               p.wall_s, p.wall_s > 0 ? p.simulated_s / p.wall_s : 0.0, phaseName(p.phase), p.targets, p.reached);
}

}  // namespace

int runMissionCommand(const MissionCommandOptions& o) {
  // Ctrl-C ends the run where it is; the report of what it did is still written. First,
  // before OpenCV or ViSP start a thread that would not have the signals blocked.
  std::atomic<bool> interrupt{false};
  const SignalWatch signals(interrupt);
  auto named = worldOrBuiltIn(o.world, kDefaultWorldYaml, "default.yaml", "airground mission");
  if (!named) return 2;
  World* world = &named->second;
  if (o.seed >= 0) world->seed = static_cast<std::uint64_t>(o.seed);
  if (!o.detector.empty()) {
    if (const std::string problem = detectorProblem(o.detector, world->marker_dictionary); !problem.empty()) {
      std::fprintf(stderr, "airground mission: --detector: %s\n", problem.c_str());
      return 2;
    }
    world->mission.detector = o.detector;
  }
  std::optional<std::uint32_t> domain;
  if (o.processes) {
    auto d = resolveDomainId(o.domain, "--domain");
    const Status f = d ? checkFaults(*world, o.faults) : Status(d.error());
    if (!f) {
      std::fprintf(stderr, "airground mission: %s\n", f.error().message.c_str());
      return 2;
    }
    domain = *d;
  }
  // Before the run: a folder that cannot be written would otherwise lose the whole run.
  if (const Status folder = prepareReportFolder(o.out); !folder) {
    std::fprintf(stderr, "airground mission: %s\n", folder.error().message.c_str());
    return 2;
  }
  if (o.processes) {
    // Every child reads the same world with the same overrides.
    ProcessMissionOptions p;
    if (!o.world.empty()) p.common_args.insert(p.common_args.end(), {"--world", o.world});
    if (o.seed >= 0) p.common_args.insert(p.common_args.end(), {"--seed", std::to_string(o.seed)});
    if (!o.detector.empty()) p.common_args.insert(p.common_args.end(), {"--detector", o.detector});
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.17g", o.rate);
    p.common_args.insert(p.common_args.end(), {"--planner", o.planner, "--allocator", o.allocator, "--domain",
                                               std::to_string(*domain), "--rate", rate, "--loopback"});
    if (!o.dds_config.empty()) p.common_args.insert(p.common_args.end(), {"--dds-config", o.dds_config});
    p.out = o.out;
    p.faults = o.faults;
    // The ground station ends the mission at the limit (outcome wall_clock_limit, the report
    // written, every node stopping); the supervisor stops the children only if that fails.
    if (o.max_wall_s > 0) {
      char limit[32];
      std::snprintf(limit, sizeof limit, "%.17g", o.max_wall_s);
      p.gcs_args = {"--max-wall", limit};
      p.wall_limit_s = o.max_wall_s + 30.0;
    }
    p.interrupt = &interrupt;
    p.quiet = o.quiet;
    const int rc = runProcessMission(*world, p);
    if (signals.signal() != 0) return 128 + signals.signal();
    return rc;
  }
  auto camera = makeTwinCamera(*world);
  if (!camera) {
    std::fprintf(stderr, "airground mission: %s\n", camera.error().message.c_str());
    return 2;
  }
  MissionOptions options;
  options.world_name = o.world.empty() ? "default" : o.world;
  options.planner = o.planner;
  options.allocator = o.allocator;
  options.realtime = o.realtime;
  // The progress line rewrites itself with \r: only on a terminal, not into a log file.
  const bool progress = !o.quiet && isatty(fileno(stderr));
  if (progress) options.progress = printProgress;
  options.interrupt = &interrupt;
  options.wall_limit_s = o.max_wall_s;
  auto result = runMission(*world, options, std::move(*camera));
  if (progress) std::fprintf(stderr, "\n");
  if (!result) {
    std::fprintf(stderr, "airground mission: %s\n", result.error().message.c_str());
    return 2;
  }
  const Status written = writeMissionReport(o.out, result->record, *world, result->summary);
  printMissionSummary(result->summary, written ? o.out : "");
  if (!written) {
    std::fprintf(stderr, "airground mission: %s\n", written.error().message.c_str());
    return 2;
  }
  if (signals.signal() != 0) return 128 + signals.signal();  // the shell's convention
  return result->summary.success ? 0 : 1;
}

int runNodeCommand(const NodeCommandOptions& o) {
  std::atomic<bool> interrupt{false};
  const SignalWatch signals(interrupt);
  if (o.random_world >= 0 && !o.world.empty()) {
    std::fprintf(stderr, "airground node: --random-world and --world exclude each other\n");
    return 2;
  }
  auto named = o.random_world >= 0
                   ? std::optional<std::pair<std::string, World>>(std::make_pair(
                         "random:" + std::to_string(o.random_world), randomWorld(static_cast<std::uint64_t>(o.random_world))))
                   : worldOrBuiltIn(o.world, kDefaultWorldYaml, "default.yaml", "airground node");
  if (!named) return 2;
  World& world = named->second;
  if (o.seed >= 0) world.seed = static_cast<std::uint64_t>(o.seed);
  if (!o.detector.empty()) {
    if (const std::string problem = detectorProblem(o.detector, world.marker_dictionary); !problem.empty()) {
      std::fprintf(stderr, "airground node: --detector: %s\n", problem.c_str());
      return 2;
    }
    world.mission.detector = o.detector;
  }
  NodeProcessOptions p;
  p.role = o.role;
  p.name = o.name.empty() && o.role == "uav" ? world.uav.name : o.name;
  p.world_name = o.random_world >= 0 ? named->first : o.world.empty() ? "default" : o.world;
  auto domain = resolveDomainId(o.domain, "--domain");
  if (!domain) {
    std::fprintf(stderr, "airground node: %s\n", domain.error().message.c_str());
    return 2;
  }
  p.dds.domain_id = *domain;
  p.dds.loopback_only = o.loopback;
  p.dds.config = o.dds_config;
  p.dds.liveliness_lease_s = o.lease;
  // A node is lost some time after its lease ran out, so that a short stall is no loss.
  p.dds.lost_after_s = std::max(2.5, o.lease + 1.5);
  for (const std::string& r : o.remap) {
    // ROS names: "/scan" and "scan" are the same topic here (airground's nodes live in
    // the root namespace); a name is letters, digits, '_' and '/' between them.
    auto topicName = [](std::string n) -> std::optional<std::string> {
      while (!n.empty() && n.front() == '/') n.erase(n.begin());
      if (n.empty() || n.back() == '/' || n.find("//") != std::string::npos) return std::nullopt;
      for (char c : n)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '/') return std::nullopt;
      return n;
    };
    const auto at = r.find(":=");
    const auto from = at == std::string::npos ? std::nullopt : topicName(r.substr(0, at));
    const auto to = at == std::string::npos ? std::nullopt : topicName(r.substr(at + 2));
    if (!from || !to) {
      std::fprintf(stderr, "airground node: --remap: '%s' is not FROM:=TO with two topic names\n", r.c_str());
      return 2;
    }
    p.dds.remap[*from] = *to;
  }
  p.rate = o.rate;
  p.clock_rate_hz = o.clock_rate;
  p.peer_timeout_s = o.peer_timeout;
  p.wall_clock = o.wall_clock;
  p.planner = o.planner;
  p.allocator = o.allocator;
  p.out = o.out;
  p.quiet = o.quiet;
  p.interrupt = &interrupt;
  p.kill_at_s = o.kill_at;
  p.max_wall_s = o.max_wall;
  p.cut_at_s = o.cut_at;
  p.cut_for_s = o.cut_for;
  const int rc = runNodeProcess(world, p);
  if (rc == 0 && signals.signal() != 0) return 128 + signals.signal();
  return rc;
}

int runDdsBench(int messages, double rate_hz, std::int64_t domain_option, bool json, bool echo, double echo_seconds) {
  auto domain = resolveDomainId(domain_option, "--domain");
  if (!domain) {
    std::fprintf(stderr, "airground bench dds: %s\n", domain.error().message.c_str());
    return 2;
  }
  if (echo) return runDdsLatencyEcho(*domain, echo_seconds);
  DdsLatencyOptions o;
  o.domain = *domain;
  o.messages = messages;
  o.rate_hz = rate_hz;
  auto figures = measureDdsLatency(o);
  if (!figures) {
    std::fprintf(stderr, "airground bench dds: %s\n", figures.error().message.c_str());
    return 1;
  }
  const auto& f = *figures;
  const double sm = quantile(f.scan_us, 0.5), s99 = quantile(f.scan_us, 0.99);
  const double cm = quantile(f.cmd_vel_us, 0.5), c99 = quantile(f.cmd_vel_us, 0.99);
  if (json) {
    const nlohmann::ordered_json j{{"bench", "dds"},
                                   {"domain", *domain},
                                   {"sent", f.sent},
                                   {"rate_hz", rate_hz},
                                   {"scan", {{"received", f.scan_us.size()}, {"median_us", sm}, {"p99_us", s99}}},
                                   {"cmd_vel", {{"received", f.cmd_vel_us.size()}, {"median_us", cm}, {"p99_us", c99}}}};
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::printf("DDS latency on loopback, %d scans at %.0f Hz, domain %u\n", f.sent, rate_hz, *domain);
    std::printf("  LaserScan sim -> ugv   received %zu  median %7.1f us  p99 %7.1f us\n", f.scan_us.size(), sm, s99);
    std::printf("  cmd_vel   ugv -> sim   received %zu  median %7.1f us  p99 %7.1f us\n", f.cmd_vel_us.size(), cm, c99);
  }
  return 0;
}

int runTableOne(const TableOneOptions& o) {
  auto named = worldOrBuiltIn(o.world, kDefaultWorldYaml, "default.yaml", "airground bench table1");
  if (!named) return 2;
  const auto& [name, world] = *named;
  if (!o.out.empty()) {
    if (const Status folder = prepareReportFolder(o.out); !folder) {
      std::fprintf(stderr, "airground bench table1: %s\n", folder.error().message.c_str());
      return 2;
    }
  }
  // The paper's Table I (one scan of the area with its detector): 5/5 markers either way,
  // 85 mm without objects in the margin, 78 mm with; the classic detector found none.
  struct PaperRow {
    bool objects;
    const char* detected;
    double error_mm;
  };
  const PaperRow paper[] = {{false, "5/5", 85.0}, {true, "5/5", 78.0}};
  std::vector<MissionSummary> runs;
  // The paper's detector, OpenCV 4.6's ArUco with its defaults, and the same with the single
  // threshold window of the ArUco library the paper's [9] ran (aruco2014Parameters()).
  const char* const detectors[] = {"robust", "opencv", "aruco2014"};
  for (const char* detector : detectors) {
    World w = world;
    if (const std::string problem = detectorProblem(detector, w.marker_dictionary); !problem.empty()) {
      std::fprintf(stderr, "airground bench table1: %s: %s\n", name.c_str(), problem.c_str());
      return 2;
    }
    w.mission.detector = detector;
    auto camera = makeTwinCamera(w);
    if (!camera) {
      std::fprintf(stderr, "airground bench table1: %s\n", camera.error().message.c_str());
      return 2;
    }
    MissionOptions options;
    options.world_name = name;
    auto result = runMission(w, options, std::move(*camera));
    if (!result) {
      std::fprintf(stderr, "airground bench table1: %s\n", result.error().message.c_str());
      return 2;
    }
    runs.push_back(result->summary);
  }
  auto group = [](const MissionSummary& s, bool objects) -> const MarginGroup* {
    for (const MarginGroup& g : s.table_i)
      if (g.objects_in_margin == objects) return &g;
    return nullptr;
  };
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  std::ostringstream md;
  md << "| Presence of an object in the markers' margin | Markers detected: paper | twin, robust | twin, opencv "
        "| twin, aruco2014 | Mean pose estimation error (mm): paper | twin, robust | twin, opencv | twin, aruco2014 |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (const PaperRow& p : paper) {
    const MarginGroup* g[3];
    bool all = true;
    for (int k = 0; k < 3; ++k) all = (g[k] = group(runs[k], p.objects)) != nullptr && all;
    if (!all) continue;  // the world has no marker of this kind
    std::string line = std::string("| ") + (p.objects ? "Yes" : "No") + " | " + p.detected;
    for (const MarginGroup* x : g) line += " | " + std::to_string(x->detected) + "/" + std::to_string(x->total);
    char paper_error[32];
    std::snprintf(paper_error, sizeof paper_error, "%.0f", p.error_mm);
    line += std::string(" | ") + paper_error;
    for (const MarginGroup* x : g) line += " | " + (x->detected ? oneDecimal(x->mean_error_mm) : std::string("-"));
    md << line << " |\n";
    nlohmann::ordered_json row{{"objects_in_margin", p.objects},
                               {"paper", {{"detected", p.detected}, {"mean_error_mm", p.error_mm}}}};
    for (int k = 0; k < 3; ++k)
      row[detectors[k]] = {{"detected", g[k]->detected}, {"total", g[k]->total}, {"mean_error_mm", g[k]->mean_error_mm}};
    rows.push_back(row);
  }
  md << "\nThe paper's classic detector (its [9], the ArUco library of 2014) found none of the markers with an "
        "object in their margin. aruco2014 is OpenCV's ArUco with that library's single adaptive threshold (a 7-pixel "
        "window, C = 7); opencv is OpenCV 4.6's defaults, whose extra 3-pixel window reads thin strokes.\n";
  const nlohmann::ordered_json j{{"bench", "table1"}, {"world", name}, {"rows", rows}};
  std::fputs(o.json ? (j.dump() + "\n").c_str() : md.str().c_str(), stdout);
  if (!o.out.empty()) {
    const fs::path dir(o.out);
    for (const auto& [file, text] : {std::pair<const char*, std::string>{"table1.json", j.dump(2) + "\n"},
                                     std::pair<const char*, std::string>{"table1.md", md.str()}}) {
      if (const Status s = writeFileAtomically((dir / file).string(), text); !s) {
        std::fprintf(stderr, "airground bench table1: %s\n", s.error().message.c_str());
        return 2;
      }
    }
  }
  return 0;
}

int runErrorBudget(const ErrorBudgetOptions& o) {
  auto named = worldOrBuiltIn(o.world, kPaperHardwareWorldYaml, "paper_hardware.yaml", "airground bench error-budget");
  if (!named) return 2;
  const auto& [name, world] = *named;
  if (const Status folder = prepareReportFolder(o.out); !folder) {
    std::fprintf(stderr, "airground bench error-budget: %s\n", folder.error().message.c_str());
    return 2;
  }
  ErrorBudgetParams params;
  params.seeds = o.seeds;
  const bool progress = !o.quiet && isatty(fileno(stderr));
  auto budget = computeErrorBudget(world, name, params, [progress](const std::string& run) {
    if (progress) std::fprintf(stderr, "\r%-60s", run.c_str());
  });
  if (progress) std::fprintf(stderr, "\n");
  if (!budget) {
    std::fprintf(stderr, "airground bench error-budget: %s\n", budget.error().message.c_str());
    return 2;
  }
  std::fputs((o.json ? errorBudgetJson(*budget) : errorBudgetTable(*budget)).c_str(), stdout);
  if (const Status written = writeErrorBudgetReport(o.out, *budget, params); !written) {
    std::fprintf(stderr, "airground bench error-budget: %s\n", written.error().message.c_str());
    return 1;
  }
  if (!o.json) std::printf("written to %s/ (error_budget.json, error_budget.csv, error_budget.png, report.html)\n", o.out.c_str());
  return 0;
}

namespace {

/// One random world as one process per node (bench mission --processes): the summary the
/// gcs wrote, read back.
struct ProcessRun {
  bool success = false;
  std::string why;  ///< on failure
  double simulated_s = 0.0, wall_s = 0.0;
};

ProcessRun runRandomWorldAsProcesses(const MissionBenchOptions& o, std::uint64_t seed, const World& world,
                                            std::uint32_t domain, const std::atomic<bool>& interrupt) {
  const fs::path out = o.out.empty() ? fs::temp_directory_path() / ("airground-bench-" + std::to_string(getpid()))
                                     : fs::path(o.out) / ("seed_" + std::to_string(seed));
  ProcessMissionOptions p;
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.17g", o.rate);
  p.common_args = {"--random-world", std::to_string(seed), "--planner", o.planner, "--allocator", o.allocator,
                   "--domain", std::to_string(domain), "--rate", rate, "--loopback"};
  if (!o.detector.empty()) p.common_args.insert(p.common_args.end(), {"--detector", o.detector});
  p.out = out.string();
  p.quiet = true;
  p.interrupt = &interrupt;
  p.wall_limit_s = 4.0 * world.mission.time_limit / o.rate + 60.0;
  const int rc = runProcessMission(world, p);
  ProcessRun run;
  std::ifstream in(out / "summary.json");
  const auto j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    run.why = "no summary (the processes exited with " + std::to_string(rc) + ")";
  } else {
    run.success = j.value("success", false) && rc == 0;
    run.simulated_s = j.value("simulated_s", 0.0);
    run.wall_s = j["timing"].value("wall_s", 0.0);
    char why[256];
    std::snprintf(why, sizeof why, "%s; detected %d/%d, reached %d, collisions %d", j.value("end_reason", std::string()).c_str(),
                  j["markers"].value("detected", 0), j["markers"].value("total", 0), j["markers"].value("reached", 0),
                  j["collisions"].value("count", 0));
    run.why = why;
  }
  if (o.out.empty()) {
    std::error_code ignored;
    fs::remove_all(out, ignored);
  }
  return run;
}

}  // namespace

namespace {

/// One world in this process: the in-process twin. An error is bad input (exit 2).
Result<WorldRun> runWorldInProcess(const MissionBenchOptions& o, std::uint64_t seed, const std::atomic<bool>& interrupt) {
  World world = randomWorld(seed);
  if (!o.detector.empty()) {
    if (const std::string problem = detectorProblem(o.detector, world.marker_dictionary); !problem.empty())
      return makeError("--detector: " + problem);
    world.mission.detector = o.detector;
  }
  WorldRun run;
  run.seed = seed;
  auto camera = makeTwinCamera(world);
  if (!camera) {
    run.reason = camera.error().message;
    return run;
  }
  MissionOptions options;
  options.world_name = "random:" + std::to_string(seed);
  options.planner = o.planner;
  options.allocator = o.allocator;
  options.interrupt = &interrupt;
  auto result = runMission(world, options, std::move(*camera));
  if (!result) return result.error();
  const MissionSummary& s = result->summary;
  run.success = s.success;
  run.simulated_s = s.run.simulated_s;
  run.wall_s = s.run.wall_s;
  run.cpu_s = s.run.cpu_s;
  run.reason = s.run.end_reason;
  if (!s.success) {
    char why[256];
    std::snprintf(why, sizeof why, "%s; detected %d/%zu, reached %d, collisions %zu, false %zu", s.run.end_reason.c_str(),
                  s.markers_detected, s.targets.size(), s.targets_reached, s.collisions.size(), s.false_targets.size());
    run.reason = why;
    if (!o.out.empty()) (void)writeMissionReport(o.out + "/seed_" + std::to_string(seed), result->record, world, s);
  }
  return run;
}

/// The arguments that make a child run world `seed` alone, as this study would.
std::vector<std::string> worldChildArgs(const MissionBenchOptions& o, std::uint64_t seed) {
  std::vector<std::string> argv{selfPath(), "bench", "mission", "--worlds", "1", "--first-seed", std::to_string(seed),
                                "--planner", o.planner, "--allocator", o.allocator, "--json"};
  if (!o.detector.empty()) argv.insert(argv.end(), {"--detector", o.detector});
  if (!o.out.empty()) argv.insert(argv.end(), {"--out", o.out});
  return argv;
}

void printWorldLine(const WorldRun& r, int done, int total) {
  std::printf("world %d/%d seed %llu: %s (%s), %.0f s simulated in %.0f s wall\n", done, total,
              static_cast<unsigned long long>(r.seed), r.success ? "success" : "FAILED", r.reason.c_str(), r.simulated_s,
              r.wall_s);
  std::fflush(stdout);
}

}  // namespace

int runMissionBench(const MissionBenchOptions& o) {
  Shard shard;
  if (!o.shard.empty()) {
    auto parsed = parseShard(o.shard);
    if (!parsed) {
      std::fprintf(stderr, "airground bench mission: %s\n", parsed.error().message.c_str());
      return 2;
    }
    shard = *parsed;
  }
  if (o.jobs > 1 && o.processes) {
    std::fprintf(stderr, "airground bench mission: --jobs %d: with --processes each world already runs as one process "
                         "per node; give --jobs 1\n", o.jobs);
    return 2;
  }
  std::atomic<bool> interrupt{false};
  SignalWatch signals(interrupt);  // Ctrl-C ends the study with the table of what it ran
  std::uint32_t domain = 0;
  if (o.processes) {
    auto d = resolveDomainId(o.domain, "--domain");
    if (!d) {
      std::fprintf(stderr, "airground bench mission: %s\n", d.error().message.c_str());
      return 2;
    }
    domain = *d;
  }
  Study study;
  study.worlds = o.worlds;
  study.first_seed = o.first_seed;
  study.planner = o.planner;
  study.allocator = o.allocator;
  study.detector = o.detector.empty() ? "robust" : o.detector;
  study.bus = o.processes ? "dds" : "in-process";
  study.shard = shard;
  study.jobs = o.jobs;
  const auto [begin, end] = shardRange(o.worlds, shard);
  const int total = end - begin;
  const auto wall_start = std::chrono::steady_clock::now();
  auto record = [&](const WorldRun& r) {
    study.runs.push_back(r);
    if (!o.json) printWorldLine(r, static_cast<int>(study.runs.size()), total);
    else if (isatty(fileno(stderr)))
      std::fprintf(stderr, "\rworld %zu/%d: %d succeeded", study.runs.size(), total, study.succeeded());
  };
  int exit_code = -1;
  if (o.jobs <= 1) {
    for (int k = begin; k < end && !interrupt; ++k) {
      const std::uint64_t seed = o.first_seed + static_cast<std::uint64_t>(k);
      if (o.processes) {
        const ProcessRun p = runRandomWorldAsProcesses(o, seed, randomWorld(seed), domain, interrupt);
        if (interrupt) break;
        record({seed, p.success, p.why, p.simulated_s, p.wall_s, 0.0});
        continue;
      }
      auto r = runWorldInProcess(o, seed, interrupt);
      if (!r) {
        std::fprintf(stderr, "airground bench mission: %s\n", r.error().message.c_str());
        return 2;
      }
      if (interrupt) break;  // a world cut short is not counted
      record(*r);
    }
  } else {
    // Each world in a child process (this program, `--worlds 1 --json`): its CPU time is its
    // own, a crash loses one world, not the study. Results are listed by seed at the end.
    std::error_code ignored;
    const fs::path scratch = fs::temp_directory_path() / ("airground-study-" + std::to_string(getpid()));
    fs::create_directories(scratch, ignored);
    std::vector<ChildProcess> children;
    std::vector<std::uint64_t> child_seed;
    std::vector<bool> handled;
    int next = begin;
    while (!interrupt && (next < end || anyRunning(children))) {
      int running = 0;
      for (const auto& c : children) running += c.running;
      if (running < o.jobs && next < end && exit_code < 0) {
        const std::uint64_t seed = o.first_seed + static_cast<std::uint64_t>(next++);
        const std::string file = (scratch / ("seed_" + std::to_string(seed) + ".json")).string();
        const pid_t pid = spawnChild("/proc/self/exe", worldChildArgs(o, seed), file);
        if (pid < 0) {
          std::fprintf(stderr, "airground bench mission: cannot start the world of seed %llu: %s\n",
                       static_cast<unsigned long long>(seed), std::strerror(errno));
          exit_code = 2;
          break;
        }
        children.push_back({"seed " + std::to_string(seed), pid, true, 0});
        child_seed.push_back(seed);
        handled.push_back(false);
        continue;
      }
      if (exit_code >= 0 && next < end) next = end;  // a bad input: no more worlds, wait for those running
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      reapChildren(children);
      for (std::size_t k = 0; k < children.size(); ++k) {
        if (children[k].running || handled[k]) continue;
        handled[k] = true;
        const int status = children[k].status;
        const std::uint64_t seed = child_seed[k];
        const fs::path file = scratch / ("seed_" + std::to_string(seed) + ".json");
        if (WIFEXITED(status) && WEXITSTATUS(status) == 2) {
          exit_code = 2;  // the child said why on stderr (bad input: every world would say it)
          continue;
        }
        auto text = readInputFile(file.string());
        auto part = text ? parseStudyJson(*text, file.string()) : Result<Study>(text.error());
        if (part && part->runs.size() == 1) {
          record(part->runs.front());
        } else if (!interrupt) {
          WorldRun r;
          r.seed = seed;
          r.reason = "its process " + describeExit(status);
          record(r);
        }
        fs::remove(file, ignored);
      }
    }
    stopChildren(children, 2.0);
    fs::remove_all(scratch, ignored);
    std::sort(study.runs.begin(), study.runs.end(), [](const WorldRun& a, const WorldRun& b) { return a.seed < b.seed; });
  }
  if (exit_code >= 0) return exit_code;
  study.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (o.json && isatty(fileno(stderr))) std::fprintf(stderr, "\n");
  if (interrupt)
    std::fprintf(stderr, "airground bench mission: interrupted after %zu of %d worlds\n", study.runs.size(), total);
  if (o.json)
    std::printf("%s\n", studyJson(study).c_str());
  else
    printStudy(study);
  if (interrupt) return 130;
  return study.successRate() >= 0.99 || study.runs.empty() ? 0 : 1;
}

int runStudyMerge(const std::vector<std::string>& files, bool json) {
  std::vector<Study> parts;
  for (const auto& file : files) {
    auto text = readInputFile(file);
    auto part = text ? parseStudyJson(*text, file) : Result<Study>(text.error());
    if (!part) {
      std::fprintf(stderr, "airground bench merge: %s\n", part.error().message.c_str());
      return 2;
    }
    parts.push_back(std::move(*part));
  }
  auto merged = mergeStudies(parts, files);
  if (!merged) {
    std::fprintf(stderr, "airground bench merge: %s\n", merged.error().message.c_str());
    return 2;
  }
  if (json)
    std::printf("%s\n", studyJson(*merged).c_str());
  else
    printStudy(*merged);
  return merged->successRate() >= 0.99 || merged->runs.empty() ? 0 : 1;
}

}  // namespace airground::mission
