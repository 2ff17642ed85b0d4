#include "airground/mission/mission_study.h"

#include <algorithm>
#include <cstdio>
#include <map>

#include <nlohmann/json.hpp>

namespace airground::mission {

Result<Shard> parseShard(const std::string& text, const std::string& argument) {
  const auto bad = [&](const std::string& why) {
    return makeError(argument + " " + text + ": " + why + " (K/N with 1 <= K <= N, e.g. 2/8)");
  };
  const auto slash = text.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == text.size()) return bad("not K/N");
  auto integer = [](const std::string& digits, int& value) {
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) return false;
    value = std::stoi(digits);
    return true;
  };
  Shard s;
  if (!integer(text.substr(0, slash), s.index) || !integer(text.substr(slash + 1), s.count)) return bad("not K/N");
  if (s.count < 1 || s.index < 1 || s.index > s.count) return bad("out of range");
  return s;
}

std::pair<int, int> shardRange(int worlds, const Shard& shard) {
  const auto edge = [&](int k) {
    return static_cast<int>(static_cast<long long>(worlds) * k / shard.count);
  };
  return {edge(shard.index - 1), edge(shard.index)};
}

int Study::succeeded() const {
  return static_cast<int>(std::count_if(runs.begin(), runs.end(), [](const WorldRun& r) { return r.success; }));
}

double Study::successRate() const {
  return runs.empty() ? 0.0 : static_cast<double>(succeeded()) / static_cast<double>(runs.size());
}

double Study::simulatedSeconds() const {
  double s = 0.0;
  for (const auto& r : runs) s += r.simulated_s;
  return s;
}

double Study::cpuSeconds() const {
  double s = 0.0;
  for (const auto& r : runs) s += r.cpu_s;
  return s;
}

std::string studyJson(const Study& s) {
  nlohmann::ordered_json j{{"bench", "mission"},
                           {"worlds", s.worlds},
                           {"first_seed", s.first_seed},
                           {"shard", {{"index", s.shard.index}, {"count", s.shard.count}}},
                           {"planner", s.planner},
                           {"allocator", s.allocator},
                           {"detector", s.detector},
                           {"bus", s.bus},
                           {"run", s.runs.size()},
                           {"succeeded", s.succeeded()},
                           {"success_rate", s.successRate()},
                           {"simulated_s", s.simulatedSeconds()},
                           {"jobs", s.jobs},
                           {"wall_s", s.wall_s},
                           {"cpu_s", s.cpuSeconds()}};
  nlohmann::ordered_json runs = nlohmann::ordered_json::array(), failures = nlohmann::ordered_json::array();
  for (const auto& r : s.runs) {
    runs.push_back({{"seed", r.seed},
                    {"success", r.success},
                    {"reason", r.reason},
                    {"simulated_s", r.simulated_s},
                    {"wall_s", r.wall_s},
                    {"cpu_s", r.cpu_s}});
    if (!r.success) failures.push_back({{"seed", r.seed}, {"reason", r.reason}});
  }
  j["failures"] = failures;
  j["runs"] = runs;
  return j.dump();
}

Result<Study> parseStudyJson(const std::string& text, const std::string& source) {
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return makeError(source + ": not a JSON object (bench mission --json writes one)");
  if (j.value("bench", std::string()) != "mission") return makeError(source + ": field bench: not \"mission\"");
  Study s;
  // Each field read with its kind checked, the error naming it.
  std::string problem;
  auto field = [&](const nlohmann::json& o, const char* name, nlohmann::json::value_t kind, const std::string& where) {
    const auto it = o.find(name);
    const bool ok = it != o.end() && (it->type() == kind || (kind == nlohmann::json::value_t::number_float && it->is_number()) ||
                                      (kind == nlohmann::json::value_t::number_unsigned && it->is_number_unsigned()));
    if (!ok && problem.empty()) problem = source + ": field " + where + name + ": missing or of the wrong kind";
    return ok ? *it : nlohmann::json();
  };
  using V = nlohmann::json::value_t;
  const auto worlds = field(j, "worlds", V::number_unsigned, "");
  const auto first = field(j, "first_seed", V::number_unsigned, "");
  const auto shard = field(j, "shard", V::object, "");
  const auto planner = field(j, "planner", V::string, ""), allocator = field(j, "allocator", V::string, "");
  const auto detector = field(j, "detector", V::string, ""), bus = field(j, "bus", V::string, "");
  const auto jobs = field(j, "jobs", V::number_unsigned, ""), wall = field(j, "wall_s", V::number_float, "");
  const auto runs = field(j, "runs", V::array, "");
  if (!problem.empty()) return makeError(problem);
  const auto index = field(shard, "index", V::number_unsigned, "shard."), count = field(shard, "count", V::number_unsigned, "shard.");
  if (!problem.empty()) return makeError(problem);
  if (worlds.get<std::uint64_t>() > 1000000000 || count.get<std::uint64_t>() < 1 || count.get<std::uint64_t>() > 1000000000 ||
      index.get<std::uint64_t>() < 1 || index.get<std::uint64_t>() > count.get<std::uint64_t>())
    return makeError(source + ": fields worlds, shard: out of range");
  s.worlds = worlds.get<int>();
  s.first_seed = first.get<std::uint64_t>();
  s.shard = {index.get<int>(), count.get<int>()};
  s.planner = planner, s.allocator = allocator, s.detector = detector, s.bus = bus;
  s.jobs = static_cast<int>(std::min<std::uint64_t>(jobs.get<std::uint64_t>(), 1u << 20));
  s.wall_s = wall.get<double>();
  const auto [begin, end] = shardRange(s.worlds, s.shard);
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const std::string where = "runs[" + std::to_string(k) + "].";
    if (!runs[k].is_object()) return makeError(source + ": field " + where.substr(0, where.size() - 1) + ": not an object");
    WorldRun r;
    const auto seed = field(runs[k], "seed", V::number_unsigned, where);
    const auto success = field(runs[k], "success", V::boolean, where);
    const auto reason = field(runs[k], "reason", V::string, where);
    const auto sim = field(runs[k], "simulated_s", V::number_float, where);
    const auto w = field(runs[k], "wall_s", V::number_float, where), cpu = field(runs[k], "cpu_s", V::number_float, where);
    if (!problem.empty()) return makeError(problem);
    r.seed = seed.get<std::uint64_t>();
    if (r.seed < s.first_seed + static_cast<std::uint64_t>(begin) || r.seed >= s.first_seed + static_cast<std::uint64_t>(end))
      return makeError(source + ": field " + where + "seed: " + std::to_string(r.seed) + " is not in shard " +
                       std::to_string(s.shard.index) + "/" + std::to_string(s.shard.count) + "'s seeds");
    r.success = success.get<bool>(), r.reason = reason.get<std::string>();
    r.simulated_s = sim.get<double>(), r.wall_s = w.get<double>(), r.cpu_s = cpu.get<double>();
    s.runs.push_back(r);
  }
  return s;
}

Result<Study> mergeStudies(const std::vector<Study>& parts, const std::vector<std::string>& sources) {
  if (parts.empty()) return makeError("no part given");
  const Study& first = parts.front();
  Study merged = first;
  merged.shard = {1, 1};
  merged.runs.clear();
  merged.wall_s = 0.0;
  merged.jobs = 0;
  std::map<int, std::size_t> seen;  // shard index -> part
  std::map<std::uint64_t, std::size_t> seeds;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const Study& p = parts[k];
    const std::string& name = k < sources.size() ? sources[k] : "part " + std::to_string(k + 1);
    auto differs = [&](const char* what, const std::string& a, const std::string& b) {
      return makeError(name + ": another study than " + sources.front() + " (" + what + " " + a + ", not " + b + ")");
    };
    if (p.worlds != first.worlds) return differs("worlds", std::to_string(p.worlds), std::to_string(first.worlds));
    if (p.first_seed != first.first_seed)
      return differs("first_seed", std::to_string(p.first_seed), std::to_string(first.first_seed));
    if (p.shard.count != first.shard.count)
      return differs("shard count", std::to_string(p.shard.count), std::to_string(first.shard.count));
    if (p.planner != first.planner) return differs("planner", p.planner, first.planner);
    if (p.allocator != first.allocator) return differs("allocator", p.allocator, first.allocator);
    if (p.detector != first.detector) return differs("detector", p.detector, first.detector);
    if (p.bus != first.bus) return differs("bus", p.bus, first.bus);
    if (const auto it = seen.find(p.shard.index); it != seen.end())
      return makeError(name + ": shard " + std::to_string(p.shard.index) + "/" + std::to_string(p.shard.count) +
                       " again (also in " + sources[it->second] + ")");
    seen[p.shard.index] = k;
    for (const auto& r : p.runs) {
      if (const auto it = seeds.find(r.seed); it != seeds.end())
        return makeError(name + ": seed " + std::to_string(r.seed) + " again (also in " + sources[it->second] + ")");
      seeds[r.seed] = k;
      merged.runs.push_back(r);
    }
    merged.wall_s += p.wall_s;
    merged.jobs = std::max(merged.jobs, p.jobs);
  }
  for (int index = 1; index <= first.shard.count; ++index) {
    if (seen.count(index)) continue;
    const auto [begin, end] = shardRange(first.worlds, {index, first.shard.count});
    return makeError("shard " + std::to_string(index) + "/" + std::to_string(first.shard.count) +
                     " is missing (seeds " + std::to_string(first.first_seed + begin) + ".." +
                     std::to_string(first.first_seed + end - 1) + ")");
  }
  std::sort(merged.runs.begin(), merged.runs.end(), [](const WorldRun& a, const WorldRun& b) { return a.seed < b.seed; });
  return merged;
}

void printStudy(const Study& s) {
  const auto [begin, end] = shardRange(s.worlds, s.shard);
  std::printf("%d/%zu random worlds succeeded (%.1f%%), seeds %llu..%llu", s.succeeded(), s.runs.size(),
              100.0 * s.successRate(), static_cast<unsigned long long>(s.first_seed + begin),
              static_cast<unsigned long long>(s.first_seed + end - 1));
  if (s.shard.count > 1) std::printf(" (shard %d/%d of %d worlds)", s.shard.index, s.shard.count, s.worlds);
  std::printf(", planner %s, allocator %s, detector %s\n", s.planner.c_str(), s.allocator.c_str(), s.detector.c_str());
  std::printf("%.0f s simulated in %.0f s wall (%.1fx real time)", s.simulatedSeconds(), s.wall_s,
              s.wall_s > 0 ? s.simulatedSeconds() / s.wall_s : 0.0);
  if (s.bus != "dds") std::printf(", %.0f s CPU", s.cpuSeconds());  // over DDS each node has its own
  std::printf(", %d job%s\n", s.jobs, s.jobs == 1 ? "" : "s");
  for (const auto& r : s.runs)
    if (!r.success) std::printf("  failed: seed %llu: %s\n", static_cast<unsigned long long>(r.seed), r.reason.c_str());
}

}  // namespace airground::mission
