#pragma once
// Fusion of repeated observations of one marker into one position estimate in the inertial
// frame. Two estimators: the paper's (section IV: "the mean of the position estimations"),
// and a robust one that down-weights observations taken far from the image centre or with a
// large reprojection error and rejects outliers (Huber IRLS started from the median, with
// the scale from the median absolute deviation).

#include <cstdint>
#include <map>
#include <vector>

#include <Eigen/Core>

namespace airground::perception {

/// One sighting of a marker: where it was, and how much that sighting is worth.
struct MarkerObservation {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< ITM's translation, metres
  double distance_to_image_centre_px = 0.0;  ///< of the marker's centre in the image
  double reprojection_error_px = 0.0;        ///< RMS, of the pose it came from
};

struct MarkerEstimate {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /// Covariance of `position` (m²): the weighted scatter of the kept observations divided by
  /// their effective number; isotropic single_observation_sigma_m² when fewer than two.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  int observations = 0;  ///< observations given
  int inliers = 0;       ///< observations kept
};

struct MarkerFusionParams {
  /// Prior weight 1 / (1 + (r / centre_scale_px)²) for a marker r pixels off the image
  /// centre, where lens distortion and tilt errors grow. 0 disables.
  double centre_scale_px = 120.0;
  /// Prior weight 1 / (1 + (e / reprojection_scale_px)²) for a pose of RMS reprojection
  /// error e. 0 disables.
  double reprojection_scale_px = 0.5;
  /// Huber's threshold, in robust standard deviations (1.345: 95% efficiency on Gaussians).
  double huber_threshold = 1.345;
  /// Observations farther than this many robust (per-axis) standard deviations are
  /// rejected; 4 keeps 99.9% of the distances of a 3-D Gaussian.
  double outlier_threshold = 4.0;
  /// Floor of the robust scale (m), so that identical repeats do not reject their neighbours.
  double min_sigma_m = 0.005;
  /// Standard deviation assumed for the covariance of an estimate from one observation (m).
  double single_observation_sigma_m = 0.05;
  /// IRLS stops after this many iterations or when the estimate moves less than 1e-9 m.
  int max_iterations = 50;
};

/// The paper's estimate: the plain mean of the positions.
MarkerEstimate fuseByMean(const std::vector<MarkerObservation>& observations,
                          const MarkerFusionParams& params = {});

/// The robust estimate: prior weights × Huber weights, outliers rejected.
MarkerEstimate fuseRobust(const std::vector<MarkerObservation>& observations,
                          const MarkerFusionParams& params = {});

/// The paper's mean of one id's observations so far, kept up to date in O(1) per observation
/// (running sum, and Welford's update of the scatter): what a live run reports after each
/// frame, with memory that stays flat however long it runs.
struct RunningMarkerMean {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< mean of the observed positions, m
  double spread_m = 0.0;          ///< RMS distance of the observations to the mean, m
  std::uint64_t observations = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();  ///< Σ position
  /// Σ (position − mean)(position − mean)ᵀ, m².
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();

  void add(const Eigen::Vector3d& p);
  /// As fuseByMean would give it: position, covariance of the mean, counts.
  MarkerEstimate estimate(const MarkerFusionParams& params = {}) const;
};

/// Fuses observations per marker id: the running mean after each add(), and on request the
/// paper's mean and the robust estimate of every id.
class MarkerFusion {
public:
  /// What is kept besides the running means.
  enum class Keep {
    kObservations,      ///< every observation: robustEstimates() and meanEstimates() re-fuse them
    kRunningMeansOnly,  ///< nothing more: memory stays flat over a long run (`airground live`)
  };

  explicit MarkerFusion(MarkerFusionParams params = {}, Keep keep = Keep::kObservations)
      : params_(params), keep_(keep) {}

  /// Adds one sighting of marker `id`; returns its running mean, this one included.
  const RunningMarkerMean& add(int id, const MarkerObservation& observation);

  /// The running mean of every id seen.
  const std::map<int, RunningMarkerMean>& runningMeans() const { return running_; }
  /// Every observation per id (empty with Keep::kRunningMeansOnly).
  const std::map<int, std::vector<MarkerObservation>>& observations() const { return observations_; }

  /// The paper's mean per id (fuseByMean); from the running means with kRunningMeansOnly.
  std::map<int, MarkerEstimate> meanEstimates() const;
  /// The robust estimate per id (fuseRobust). Needs Keep::kObservations: with
  /// kRunningMeansOnly there is nothing to reject outliers from, and it is meanEstimates().
  std::map<int, MarkerEstimate> robustEstimates() const;

private:
  MarkerFusionParams params_;
  Keep keep_;
  std::map<int, RunningMarkerMean> running_;
  std::map<int, std::vector<MarkerObservation>> observations_;
};

}  // namespace airground::perception
