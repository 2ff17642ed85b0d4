#pragma once
// Simulated 2D LiDAR: casts every beam of the scan geometry into an ObstacleField.

#include <cstdint>
#include <random>
#include <vector>

#include "airground/control/ground/lidar_scan.h"
#include "airground/control/ground/obstacle_field.h"
#include "airground/control/ground/unicycle_model.h"
#include "airground/core/result.h"

namespace airground::control {

/// Scan geometry and noise. Defaults: the TurtleBot3's LDS-01.
struct ScanSimulatorParams {
  int beam_count = 360;                         ///< beams over the full turn
  double angle_min = 0.0;                       ///< angle of beam 0 in B [rad]
  double range_min = 0.12;                      ///< [m]
  double range_max = 3.5;                       ///< [m]
  double range_noise_stddev = 0.0;              ///< Gaussian range noise [m]; needs a generator
};

class ScanSimulator {
public:
  /// Fails naming the field for a beam count < 1, a non-finite angle, a negative noise or
  /// not 0 ≤ range_min < range_max.
  static Result<ScanSimulator> create(const ScanSimulatorParams& params = {});

  const ScanSimulatorParams& params() const { return params_; }

  /// The scan seen by a sensor at pose (centre of the robot, I). Returns closer than
  /// range_min are reported as NaN (invalid), none within range_max as +∞. Noise is added
  /// only when rng is given and range_noise_stddev > 0.
  LidarScan simulate(const Pose2D& pose, const ObstacleField& field,
                     std::mt19937_64* rng = nullptr) const;

private:
  explicit ScanSimulator(const ScanSimulatorParams& params);
  ScanSimulatorParams params_;
  std::vector<double> cos_, sin_;  // per beam, in B
};

}  // namespace airground::control
