#include "airground/perception/marker_fusion.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace airground::perception {
namespace {

std::vector<MarkerObservation> gaussianCloud(const Eigen::Vector3d& centre, double sigma, int n,
                                             std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<MarkerObservation> obs(static_cast<size_t>(n));
  for (auto& o : obs) o.position = centre + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  return obs;
}

TEST(MarkerFusion, MeanIsThePapersPlainAverage) {
  std::vector<MarkerObservation> obs(3);
  obs[0].position = {1, 0, 0};
  obs[1].position = {2, 0, 0};
  obs[2].position = {6, 3, 0};
  obs[2].distance_to_image_centre_px = 500;  // the mean ignores weights
  const MarkerEstimate e = fuseByMean(obs);
  EXPECT_DOUBLE_EQ(e.position.x(), 3.0);
  EXPECT_DOUBLE_EQ(e.position.y(), 1.0);
  EXPECT_EQ(e.observations, 3);
  EXPECT_EQ(e.inliers, 3);
}

TEST(MarkerFusion, CovarianceOfTheMeanShrinksWithTheCount) {
  const auto obs = gaussianCloud({1, 2, 0}, 0.02, 400, 3);
  const MarkerEstimate e = fuseByMean(obs);
  // Var(mean) = σ²/n per axis.
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(e.covariance(k, k), 0.02 * 0.02 / 400, 0.3e-6);
  EXPECT_NEAR(e.covariance(0, 1), 0.0, 0.3e-6);
}

TEST(MarkerFusion, SingleObservationGetsThePriorCovariance) {
  std::vector<MarkerObservation> obs(1);
  MarkerFusionParams params;
  params.single_observation_sigma_m = 0.1;
  const MarkerEstimate e = fuseRobust(obs, params);
  EXPECT_EQ(e.observations, 1);
  EXPECT_NEAR(e.covariance(2, 2), 0.01, 1e-15);
}

TEST(MarkerFusion, RobustEstimateRejectsGrossOutliersTheMeanFollows) {
  auto obs = gaussianCloud({1, 2, 0}, 0.01, 20, 5);
  for (int k = 0; k < 5; ++k) {  // a misdecoded id seen elsewhere, 25% of the sightings
    MarkerObservation o;
    o.position = {4.0 + 0.01 * k, -1.0, 0.0};
    obs.push_back(o);
  }
  const MarkerEstimate mean = fuseByMean(obs);
  const MarkerEstimate robust = fuseRobust(obs);
  EXPECT_GT((mean.position - Eigen::Vector3d(1, 2, 0)).norm(), 0.5);
  EXPECT_LT((robust.position - Eigen::Vector3d(1, 2, 0)).norm(), 0.01);
  EXPECT_EQ(robust.observations, 25);
  EXPECT_EQ(robust.inliers, 20);
}

TEST(MarkerFusion, ObservationsFarFromTheImageCentreWeighLess) {
  std::vector<MarkerObservation> obs(2);
  obs[0].position = {0, 0, 0};
  obs[1].position = {0.004, 0, 0};  // within the robust scale: not an outlier
  obs[1].distance_to_image_centre_px = 240;
  MarkerFusionParams params;
  params.centre_scale_px = 120;  // weight 1/5 at 240 px
  const MarkerEstimate e = fuseRobust(obs, params);
  EXPECT_NEAR(e.position.x(), 0.004 * (0.2 / 1.2), 1e-9);
  EXPECT_EQ(e.inliers, 2);
}

TEST(MarkerFusion, LargeReprojectionErrorWeighsLess) {
  std::vector<MarkerObservation> obs(2);
  obs[0].position = {0, 0, 0};
  obs[1].position = {0, 0.003, 0};
  obs[1].reprojection_error_px = 1.0;
  MarkerFusionParams params;
  params.reprojection_scale_px = 0.5;  // weight 1/5 at 1 px
  params.centre_scale_px = 0.0;
  const MarkerEstimate e = fuseRobust(obs, params);
  EXPECT_NEAR(e.position.y(), 0.003 * (0.2 / 1.2), 1e-9);
}

TEST(MarkerFusion, CollectsPerIdAndFusesEach) {
  MarkerFusion fusion;
  for (const auto& o : gaussianCloud({1, 1, 0}, 0.01, 10, 1)) fusion.add(3, o);
  for (const auto& o : gaussianCloud({-2, 5, 0}, 0.01, 6, 2)) fusion.add(7, o);
  const auto robust = fusion.robustEstimates();
  const auto mean = fusion.meanEstimates();
  ASSERT_EQ(robust.size(), 2u);
  EXPECT_EQ(robust.at(3).observations, 10);
  EXPECT_EQ(mean.at(7).observations, 6);
  EXPECT_LT((robust.at(7).position - Eigen::Vector3d(-2, 5, 0)).norm(), 0.02);
}

TEST(MarkerFusion, AddReturnsTheRunningMeanAndSpreadOfThatId) {
  MarkerFusion fusion;
  fusion.add(4, {{1.0, 2.0, 0.0}});
  fusion.add(9, {{5.0, 5.0, 0.0}});
  const RunningMarkerMean& f = fusion.add(4, {{1.2, 2.0, 0.0}});
  EXPECT_EQ(f.observations, 2u);
  EXPECT_NEAR(f.position.x(), 1.1, 1e-12);
  EXPECT_NEAR(f.position.y(), 2.0, 1e-12);
  EXPECT_NEAR(f.spread_m, 0.1, 1e-9);  // RMS distance to the mean
  EXPECT_EQ(fusion.runningMeans().size(), 2u);
  EXPECT_EQ(fusion.runningMeans().at(9).spread_m, 0.0);
}

TEST(MarkerFusion, RunningMeanIsTheBatchMean) {
  MarkerFusion fusion;
  const auto cloud = gaussianCloud({3, -1, 0.2}, 0.02, 40, 5);
  for (const auto& o : cloud) fusion.add(1, o);
  const MarkerEstimate batch = fuseByMean(cloud);
  const RunningMarkerMean& running = fusion.runningMeans().at(1);
  EXPECT_EQ(running.position, batch.position);  // the same sum, divided the same way
  EXPECT_TRUE(running.estimate().covariance.isApprox(batch.covariance, 1e-9));
  double sq = 0.0;
  for (const auto& o : cloud) sq += (o.position - batch.position).squaredNorm();
  EXPECT_NEAR(running.spread_m, std::sqrt(sq / cloud.size()), 1e-12);
}

TEST(MarkerFusion, RunningSpreadStaysExactFarFromTheOrigin) {
  // 10 km from the origin, observations 1 mm apart: Σ|p|² − n|mean|² would lose the mm.
  MarkerFusion fusion;
  fusion.add(2, {{1e4, 1e4, 0.0}});
  const RunningMarkerMean& f = fusion.add(2, {{1e4 + 0.002, 1e4, 0.0}});
  EXPECT_NEAR(f.spread_m, 0.001, 1e-9);
}

TEST(MarkerFusion, KeepingOnlyTheRunningMeansStoresNoObservation) {
  MarkerFusion fusion({}, MarkerFusion::Keep::kRunningMeansOnly);
  const auto cloud = gaussianCloud({1, 1, 0}, 0.01, 10, 3);
  for (const auto& o : cloud) fusion.add(3, o);
  EXPECT_TRUE(fusion.observations().empty());
  const auto mean = fusion.meanEstimates();
  ASSERT_EQ(mean.size(), 1u);
  EXPECT_EQ(mean.at(3).observations, 10);
  EXPECT_EQ(mean.at(3).position, fuseByMean(cloud).position);
  EXPECT_EQ(fusion.robustEstimates().at(3).position, mean.at(3).position);
}

}  // namespace
}  // namespace airground::perception
