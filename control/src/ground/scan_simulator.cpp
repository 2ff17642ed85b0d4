#include "airground/control/ground/scan_simulator.h"

#include <cmath>
#include <limits>

#include "../validation.h"

namespace airground::control {

Result<ScanSimulator> ScanSimulator::create(const ScanSimulatorParams& p) {
  if (p.beam_count < 1) return makeError("scan.beam_count: must be at least 1, got " + std::to_string(p.beam_count));
  for (Status s : {detail::requireFinite("scan.angle_min", p.angle_min),
                   detail::requireNonNegative("scan.range_min", p.range_min),
                   detail::requirePositive("scan.range_max", p.range_max),
                   detail::requireNonNegative("scan.range_noise_stddev", p.range_noise_stddev)})
    if (!s) return s.error();
  if (p.range_max <= p.range_min) return makeError("scan.range_max: must exceed range_min");
  return ScanSimulator(p);
}

ScanSimulator::ScanSimulator(const ScanSimulatorParams& p) : params_(p) {
  const double inc = 2.0 * M_PI / p.beam_count;
  for (int i = 0; i < p.beam_count; ++i) {
    cos_.push_back(std::cos(p.angle_min + i * inc));
    sin_.push_back(std::sin(p.angle_min + i * inc));
  }
}

LidarScan ScanSimulator::simulate(const Pose2D& pose, const ObstacleField& field, std::mt19937_64* rng) const {
  LidarScan scan;
  scan.angle_min = params_.angle_min;
  scan.angle_increment = 2.0 * M_PI / params_.beam_count;
  scan.range_min = params_.range_min;
  scan.range_max = params_.range_max;
  scan.ranges.resize(cos_.size());
  const double c = std::cos(pose.heading), s = std::sin(pose.heading);
  std::normal_distribution<double> noise(0.0, params_.range_noise_stddev);
  const bool noisy = rng != nullptr && params_.range_noise_stddev > 0.0;
  for (std::size_t i = 0; i < cos_.size(); ++i) {
    const Eigen::Vector2d dir(c * cos_[i] - s * sin_[i], s * cos_[i] + c * sin_[i]);  // beam in I
    double r = field.raycast(pose.position, dir, params_.range_max);
    if (std::isfinite(r) && noisy) r += noise(*rng);
    if (r < params_.range_min) r = std::numeric_limits<double>::quiet_NaN();
    else if (r > params_.range_max) r = std::numeric_limits<double>::infinity();
    scan.ranges[i] = r;
  }
  return scan;
}

}  // namespace airground::control
