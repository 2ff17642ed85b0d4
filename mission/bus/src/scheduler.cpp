#include "airground/mission/scheduler.h"

#include <chrono>
#include <cmath>

namespace airground::mission {
namespace {

/// The steady clock, read around each step: the schedule runs on one thread, so a step's
/// elapsed time is its CPU time but for preemption by other programs. (The thread's CPU
/// clock, CLOCK_THREAD_CPUTIME_ID, is a system call of ~3.6 µs on a KVM guest: read three
/// times a step, it would cost more than the dynamics it measures; steady_clock is ~0.1 µs.)
std::int64_t stepClockNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

TimeNs Scheduler::tickTime(std::uint64_t k, double rate_hz) {
  return static_cast<TimeNs>(std::llround(static_cast<double>(k) * 1e9 / rate_hz));
}

bool Scheduler::add(PeriodicTask task) {
  if (!(task.rate_hz > 0.0) || !std::isfinite(task.rate_hz) || !task.step) return false;
  Entry entry{std::move(task), 0, 0};
  // A task added mid-run starts at its first tick not before now.
  while ((entry.due = tickTime(entry.tick, entry.task.rate_hz)) < now_) ++entry.tick;
  entries_.push_back(std::move(entry));
  return true;
}

bool Scheduler::add(Node& node) {
  bool ok = true;
  for (auto& task : node.tasks()) ok = add(std::move(task)) && ok;
  return ok;
}

TimeNs Scheduler::runUntil(TimeNs end, const std::function<bool()>& stop) {
  while (true) {
    Entry* next = nullptr;
    for (auto& entry : entries_)  // first added wins ties
      if (entry.due <= end && (next == nullptr || entry.due < next->due)) next = &entry;
    if (next == nullptr) {
      if (end > now_) now_ = end;
      return now_;
    }
    if (next->due > now_ && stop && stop()) return now_;
    now_ = next->due;
    const std::int64_t t0 = stepClockNs();
    next->task.step(now_);
    const std::int64_t t1 = stepClockNs();
    bus_.deliverPending();
    delivery_cpu_ns_ += stepClockNs() - t1;
    next->cpu_ns += t1 - t0;
    ++next->tick;
    next->due = tickTime(next->tick, next->task.rate_hz);
  }
}

std::vector<std::uint64_t> Scheduler::stepCounts() const {
  std::vector<std::uint64_t> counts;
  for (const auto& entry : entries_) counts.push_back(entry.tick);
  return counts;
}

std::vector<std::pair<std::string, double>> Scheduler::profile() const {
  std::vector<std::pair<std::string, double>> profile;
  for (const auto& entry : entries_) profile.emplace_back(entry.task.name, static_cast<double>(entry.cpu_ns) * 1e-9);
  profile.emplace_back("bus/delivery", static_cast<double>(delivery_cpu_ns_) * 1e-9);
  return profile;
}

std::vector<std::string> Scheduler::taskNames() const {
  std::vector<std::string> names;
  for (const auto& entry : entries_) names.push_back(entry.task.name);
  return names;
}

}  // namespace airground::mission
