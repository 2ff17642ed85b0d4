#include "airground/mission/dds_latency.h"

#include <signal.h>
#include <sys/prctl.h>
#include <poll.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "airground/mission/dds_bus.h"
#include "airground/mission/topics.h"

namespace airground::mission {
namespace {

TimeNs monotonicNs() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<TimeNs>(t.tv_sec) * kNanosecondsPerSecond + t.tv_nsec;
}

DdsOptions loopback(std::uint32_t domain) {
  DdsOptions o;
  o.domain_id = domain;
  o.loopback_only = true;
  return o;
}

const std::string kRobot = "ugv0";

}  // namespace

double quantile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(values.size())));
  return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
}

int runDdsLatencyEcho(std::uint32_t domain, double seconds) {
  auto bus = DdsBus::create(loopback(domain));
  if (!bus) {
    std::fprintf(stderr, "airground bench dds --echo: %s\n", bus.error().message.c_str());
    return 2;
  }
  std::vector<double> scan_us;
  (*bus)->subscribe<LidarScan>(topics::scan(kRobot), [&](const LidarScan& s) {
    const TimeNs now = monotonicNs();
    // A warm-up scan (stamp 0, before the timed run) is answered but not timed.
    if (s.stamp_ns != 0) scan_us.push_back(static_cast<double>(now - s.stamp_ns) * 1e-3);
    // The answer carries its own send time (seconds of CLOCK_MONOTONIC, in angular).
    VelocityCommand c;
    c.robot = kRobot;
    c.linear = static_cast<double>(scan_us.size());
    c.angular = static_cast<double>(monotonicNs()) * 1e-9;
    (*bus)->publish(topics::velocityCommand(kRobot), c);
  });
  // Until the parent closes our standard input (or `seconds` pass, if it never does).
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < seconds) {
    (*bus)->waitForData(0.002);
    (*bus)->deliverPending();
    pollfd in{STDIN_FILENO, POLLIN, 0};
    if (poll(&in, 1, 0) > 0) {
      char c;
      if (read(STDIN_FILENO, &c, 1) <= 0) break;
    }
  }
  std::printf("%s\n", nlohmann::json{{"scan_us", scan_us}}.dump().c_str());
  return 0;
}

Result<LatencyFigures> measureDdsLatency(const DdsLatencyOptions& o) {
  const std::string exe = o.executable.empty() ? "/proc/self/exe" : o.executable;  // this program, even if replaced
  const double seconds = o.messages / o.rate_hz;
  int out[2], in[2];
  if (pipe(out) != 0 || pipe(in) != 0) return makeError("bench dds: no pipe for the echo");
  const pid_t echo = fork();
  if (echo < 0) return makeError("bench dds: cannot start the echo");
  if (echo == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    dup2(out[1], STDOUT_FILENO);
    dup2(in[0], STDIN_FILENO);
    close(out[0]);
    close(out[1]);
    close(in[0]);
    close(in[1]);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    char duration[32];
    std::snprintf(duration, sizeof duration, "%.3f", seconds + 60.0);
    const std::string domain = std::to_string(o.domain);
    execl(exe.c_str(), exe.c_str(), "bench", "dds", "--echo", "--domain", domain.c_str(), "--echo-seconds", duration,
          static_cast<char*>(nullptr));
    _exit(127);
  }
  close(out[1]);
  close(in[0]);
  auto finish = [&](bool kill_it) {
    close(in[1]);  // the echo's end of input: it prints and exits
    if (kill_it) kill(echo, SIGKILL);
    std::string text;
    char buffer[4096];
    ssize_t n;
    while ((n = read(out[0], buffer, sizeof buffer)) > 0) text.append(buffer, static_cast<std::size_t>(n));
    close(out[0]);
    waitpid(echo, nullptr, 0);
    return text;
  };

  auto bus = DdsBus::create(loopback(o.domain));
  if (!bus) {
    finish(true);
    return bus.error();
  }
  LatencyFigures figures;
  (*bus)->subscribe<VelocityCommand>(topics::velocityCommand(kRobot), [&](const VelocityCommand& c) {
    figures.cmd_vel_us.push_back((static_cast<double>(monotonicNs()) * 1e-9 - c.angular) * 1e6);
  });
  LidarScan scan;
  scan.robot = kRobot;
  scan.angle_min = -M_PI;
  scan.angle_increment = 2 * M_PI / 360;
  scan.range_min = 0.12;
  scan.range_max = 3.5;
  scan.ranges.assign(360, 1.0f);
  // Wait for the echo: its reader matched with our writer (the first scan, stamped 0 so
  // the echo does not time it, makes the writer).
  (*bus)->publish(topics::scan(kRobot), scan);
  const auto start = std::chrono::steady_clock::now();
  while ((*bus)->matchedCount(topics::scan(kRobot).name) == 0 || (*bus)->matchedCount(topics::velocityCommand(kRobot).name) == 0) {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > 10.0) {
      finish(true);
      return makeError("bench dds: the echo process did not appear within 10 s");
    }
    (*bus)->publish(topics::scan(kRobot), scan);  // warm-up scans until the echo answers
    (*bus)->waitForData(0.05);
    (*bus)->deliverPending();
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // discovery settles
  (*bus)->deliverPending();
  figures.cmd_vel_us.clear();
  const auto period = std::chrono::duration<double>(1.0 / o.rate_hz);
  auto next = std::chrono::steady_clock::now();
  for (int k = 0; k < o.messages; ++k) {
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    scan.stamp_ns = monotonicNs();
    (*bus)->publish(topics::scan(kRobot), scan);
    ++figures.sent;
    while (std::chrono::steady_clock::now() < next) {
      (*bus)->waitForData(std::chrono::duration<double>(next - std::chrono::steady_clock::now()).count());
      (*bus)->deliverPending();
    }
  }
  const auto drain = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - drain < std::chrono::milliseconds(500)) {
    (*bus)->waitForData(0.05);
    (*bus)->deliverPending();
  }
  const std::string text = finish(false);
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.contains("scan_us")) {
    // Killed before it printed: ask no more of it than the commands it answered.
    return makeError("bench dds: the echo process printed no latencies");
  }
  figures.scan_us = j["scan_us"].get<std::vector<double>>();
  return figures;
}

}  // namespace airground::mission
