#pragma once
// `airground bench dds`: the latency of the ground robots' loop over DDS on this host. A
// LaserScan (360 rays) goes from this process, standing in for the sim, to an echo process
// standing in for a ugv node; the echo answers each with a cmd_vel Twist. Both ends stamp
// with CLOCK_MONOTONIC (shared by the processes of one host), so each direction is timed on
// its own: sim → ugv for the scan, ugv → sim for the command.

#include <cstdint>
#include <string>
#include <vector>

#include "airground/core/result.h"

namespace airground::mission {

struct DdsLatencyOptions {
  std::uint32_t domain = 0;
  int messages = 1000;
  double rate_hz = 100.0;
  std::string executable;  ///< the airground program for the echo (default: this one)
};

struct LatencyFigures {
  std::vector<double> scan_us;     ///< sim → ugv, one per scan received
  std::vector<double> cmd_vel_us;  ///< ugv → sim, one per command received
  int sent = 0;
};

/// Runs the exchange (the echo as a child process); fails when the echo never appears.
Result<LatencyFigures> measureDdsLatency(const DdsLatencyOptions& options);

/// The echo's side (`airground bench dds --echo`): answers scans for `seconds`, then prints
/// its scan latencies as one JSON line on stdout.
int runDdsLatencyEcho(std::uint32_t domain, double seconds);

/// The p-th quantile (0..1) of `values` (nearest rank); 0 when empty.
double quantile(std::vector<double> values, double p);

}  // namespace airground::mission
