#include "airground/perception/marker_fusion.h"

#include <algorithm>
#include <cmath>

namespace airground::perception {
namespace {

// Median of the distance to the centre of a 3-D standard Gaussian (the chi distribution
// with 3 degrees of freedom): turns a median distance into a standard deviation.
constexpr double kMedianChi3 = 1.5382;

double median(std::vector<double> v) {
  const size_t n = v.size();
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n / 2), v.end());
  const double upper = v[n / 2];
  if (n % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n / 2)));
}

double priorWeight(const MarkerObservation& o, const MarkerFusionParams& p) {
  double w = 1.0;
  if (p.centre_scale_px > 0.0) {
    const double r = o.distance_to_image_centre_px / p.centre_scale_px;
    w /= 1.0 + r * r;
  }
  if (p.reprojection_scale_px > 0.0) {
    const double e = o.reprojection_error_px / p.reprojection_scale_px;
    w /= 1.0 + e * e;
  }
  return w;
}

// Weighted mean and the covariance of that mean (scatter over the effective count).
MarkerEstimate weightedEstimate(const std::vector<MarkerObservation>& obs,
                                const std::vector<double>& weights,
                                const MarkerFusionParams& params) {
  MarkerEstimate e;
  e.observations = static_cast<int>(obs.size());
  double sum_w = 0.0;
  double sum_w2 = 0.0;
  for (size_t i = 0; i < obs.size(); ++i) {
    if (weights[i] <= 0.0) continue;
    e.position += weights[i] * obs[i].position;
    sum_w += weights[i];
    sum_w2 += weights[i] * weights[i];
    ++e.inliers;
  }
  if (sum_w <= 0.0) return e;
  e.position /= sum_w;
  if (e.inliers < 2) {
    e.covariance = Eigen::Matrix3d::Identity() * params.single_observation_sigma_m *
                   params.single_observation_sigma_m;
    return e;
  }
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < obs.size(); ++i) {
    if (weights[i] <= 0.0) continue;
    const Eigen::Vector3d d = obs[i].position - e.position;
    scatter += weights[i] * d * d.transpose();
  }
  const double effective_n = sum_w * sum_w / sum_w2;
  // Unbiased weighted scatter (reliability weights), then the variance of the mean.
  const Eigen::Matrix3d spread = scatter / (sum_w - sum_w2 / sum_w);
  e.covariance = spread / effective_n;
  return e;
}

}  // namespace

MarkerEstimate fuseByMean(const std::vector<MarkerObservation>& observations,
                          const MarkerFusionParams& params) {
  return weightedEstimate(observations, std::vector<double>(observations.size(), 1.0), params);
}

MarkerEstimate fuseRobust(const std::vector<MarkerObservation>& observations,
                          const MarkerFusionParams& params) {
  const size_t n = observations.size();
  if (n == 0) return {};
  std::vector<double> prior(n);
  for (size_t i = 0; i < n; ++i) prior[i] = priorWeight(observations[i], params);

  // Start from the coordinate-wise median: it ignores up to half of the observations.
  Eigen::Vector3d centre;
  for (int k = 0; k < 3; ++k) {
    std::vector<double> c(n);
    for (size_t i = 0; i < n; ++i) c[i] = observations[i].position[k];
    centre[k] = median(c);
  }
  std::vector<double> distance(n);
  auto updateDistances = [&] {
    for (size_t i = 0; i < n; ++i) distance[i] = (observations[i].position - centre).norm();
  };
  updateDistances();
  const double sigma = std::max(median(distance) / kMedianChi3, params.min_sigma_m);

  std::vector<double> weights(n);
  for (int iteration = 0; iteration < params.max_iterations; ++iteration) {
    Eigen::Vector3d next = Eigen::Vector3d::Zero();
    double sum_w = 0.0;
    for (size_t i = 0; i < n; ++i) {
      const double u = distance[i] / sigma;
      const double huber = u <= params.huber_threshold ? 1.0 : params.huber_threshold / u;
      weights[i] = prior[i] * huber;
      next += weights[i] * observations[i].position;
      sum_w += weights[i];
    }
    next /= sum_w;
    const double moved = (next - centre).norm();
    centre = next;
    updateDistances();
    if (moved < 1e-9) break;
  }
  for (size_t i = 0; i < n; ++i) {
    if (distance[i] / sigma > params.outlier_threshold) weights[i] = 0.0;
  }
  return weightedEstimate(observations, weights, params);
}

void RunningMarkerMean::add(const Eigen::Vector3d& p) {
  const Eigen::Vector3d before = position;
  ++observations;
  sum += p;
  // Σp / n, as fuseByMean divides it: the running mean is the batch mean to the bit.
  position = sum / static_cast<double>(observations);
  // Welford: the scatter about the mean, without the cancellation of Σ|p|² − n|mean|².
  if (observations > 1) scatter += (p - before) * (p - position).transpose();
  spread_m = std::sqrt(std::max(0.0, scatter.trace() / static_cast<double>(observations)));
}

MarkerEstimate RunningMarkerMean::estimate(const MarkerFusionParams& params) const {
  MarkerEstimate e;
  e.observations = e.inliers = static_cast<int>(observations);
  e.position = position;
  if (observations < 2) {
    if (observations == 1)
      e.covariance = Eigen::Matrix3d::Identity() * params.single_observation_sigma_m * params.single_observation_sigma_m;
    return e;
  }
  const double n = static_cast<double>(observations);
  // As weightedEstimate with unit weights: the unbiased scatter over the count.
  e.covariance = scatter / (n - 1.0) / n;
  return e;
}

const RunningMarkerMean& MarkerFusion::add(int id, const MarkerObservation& observation) {
  if (keep_ == Keep::kObservations) observations_[id].push_back(observation);
  RunningMarkerMean& running = running_[id];
  running.add(observation.position);
  return running;
}

std::map<int, MarkerEstimate> MarkerFusion::meanEstimates() const {
  std::map<int, MarkerEstimate> out;
  if (keep_ == Keep::kRunningMeansOnly) {
    for (const auto& [id, running] : running_) out[id] = running.estimate(params_);
    return out;
  }
  for (const auto& [id, obs] : observations_) out[id] = fuseByMean(obs, params_);
  return out;
}

std::map<int, MarkerEstimate> MarkerFusion::robustEstimates() const {
  if (keep_ == Keep::kRunningMeansOnly) return meanEstimates();
  std::map<int, MarkerEstimate> out;
  for (const auto& [id, obs] : observations_) out[id] = fuseRobust(obs, params_);
  return out;
}

}  // namespace airground::perception
