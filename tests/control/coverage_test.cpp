#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <vector>

#include "airground/control/trajectory/coverage_waypoints.h"
#include "airground/control/trajectory/polygon_coverage.h"

namespace airground::control {
namespace {

// True when point lies in the footprint (across × along, aligned with the lane) at some
// position of some lane of the plan.
bool covered(const CoveragePlan& plan, const Eigen::Vector2d& point) {
  for (const CoverageLane& lane : plan.lanes) {
    const Eigen::Vector2d d = lane.end - lane.start;
    const double len = d.norm();
    const Eigen::Vector2d u = len > 0 ? Eigen::Vector2d(d / len)
                                      : Eigen::Vector2d(std::cos(plan.direction), std::sin(plan.direction));
    const Eigen::Vector2d n(-u.y(), u.x());
    const Eigen::Vector2d r = point - lane.start;
    const double along = r.dot(u), across = r.dot(n);
    if (std::abs(across) <= plan.footprint_across / 2 + 1e-9 && along >= -plan.footprint_along / 2 - 1e-9 &&
        along <= len + plan.footprint_along / 2 + 1e-9)
      return true;
  }
  return false;
}

// Share of a fine grid of the polygon's points that the plan covers.
double coveredShare(const CoveragePlan& plan, const std::vector<Eigen::Vector2d>& polygon, double step) {
  Eigen::Vector2d lo = polygon[0], hi = polygon[0];
  for (const auto& v : polygon) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  int inside = 0, hit = 0;
  for (double x = lo.x() + step / 2; x < hi.x(); x += step)
    for (double y = lo.y() + step / 2; y < hi.y(); y += step) {
      const Eigen::Vector2d p(x, y);
      if (!pointInPolygon(polygon, p)) continue;
      ++inside;
      hit += covered(plan, p);
    }
  return inside ? double(hit) / inside : 0.0;
}

std::vector<Eigen::Vector2d> rectangle(const RectangleArea& a) {
  const Eigen::Vector2d h(a.length_x / 2, a.length_y / 2);
  return {a.centre - h, a.centre + Eigen::Vector2d(h.x(), -h.y()), a.centre + h, a.centre + Eigen::Vector2d(-h.x(), h.y())};
}

TEST(CameraFootprint, FollowsAltitudeTimesResolutionOverFocalTimesPixelDensity) {
  auto fp = cameraFootprint(CoverageCamera{}, 1.0);
  ASSERT_TRUE(fp.ok());
  EXPECT_NEAR(fp->length_x, 1.0 * 320 / (2e-3 * 1.6e5), 1e-12);
  EXPECT_NEAR(fp->length_y, 1.0 * 240 / (2e-3 * 1.6e5), 1e-12);
  EXPECT_NEAR(cameraFootprint(CoverageCamera{}, 2.0)->length_x, 2.0, 1e-12);
}

TEST(RectangleCoverage, PlacesTheMeetingPointsOfThePaper) {
  const RectangleArea area{Eigen::Vector2d(1.0, -1.0), 4.0, 4.0};
  const CameraFootprint fp{1.0, 0.75};
  auto plan = rectangleCoverage(area, fp, 0.1);
  ASSERT_TRUE(plan.ok());
  const auto wps = plan->waypoints(1.0);
  // ξ_m0 = p_c − ½(L_x, L_y) + ½(l_x, l_y); ξ_m1 = p_c − ½(L_x, −L_y) + ½(l_x, −l_y);
  // ξ_m2 = p_c − ½(L_x, L_y) + ½(3·l_x, l_y) − ½(2·δ_r, 0).
  EXPECT_TRUE(wps[0].isApprox(Eigen::Vector3d(1 - 2 + 0.5, -1 - 2 + 0.375, 1.0)));
  EXPECT_TRUE(wps[1].isApprox(Eigen::Vector3d(1 - 2 + 0.5, -1 + 2 - 0.375, 1.0)));
  EXPECT_TRUE(wps[2].isApprox(Eigen::Vector3d(1 - 2 + 1.5 - 0.1, -1 - 2 + 0.375, 1.0)));
  EXPECT_TRUE(wps[3].isApprox(Eigen::Vector3d(1 - 2 + 1.5 - 0.1, -1 + 2 - 0.375, 1.0)));
  EXPECT_NEAR(wps.back().x(), 1 + 2 - 0.5, 1e-12);  // last lane at the far edge
}

TEST(RectangleCoverage, FootprintsCoverTheWholeRectangle) {
  for (const RectangleArea& area : {RectangleArea{Eigen::Vector2d::Zero(), 4.0, 4.0},
                                    RectangleArea{Eigen::Vector2d(2.0, 3.0), 7.3, 2.1},
                                    RectangleArea{Eigen::Vector2d::Zero(), 0.6, 0.5}}) {
    auto plan = rectangleCoverage(area, *cameraFootprint(CoverageCamera{}, 1.0), 0.1);
    ASSERT_TRUE(plan.ok());
    EXPECT_EQ(coveredShare(*plan, rectangle(area), 0.01), 1.0) << area.length_x << " x " << area.length_y;
  }
}

TEST(RectangleCoverage, RejectsOverlapNotBelowTheFootprintAndBadSizes) {
  const CameraFootprint fp{1.0, 0.75};
  EXPECT_FALSE(rectangleCoverage(RectangleArea{}, fp, 1.0).ok());
  EXPECT_FALSE(rectangleCoverage(RectangleArea{}, fp, -0.1).ok());
  EXPECT_FALSE(rectangleCoverage(RectangleArea{Eigen::Vector2d::Zero(), 0.0, 4.0}, fp, 0.1).ok());
  EXPECT_FALSE(cameraFootprint(CoverageCamera{}, 0.0).ok());
}

TEST(PolygonCoverage, FootprintsCoverARectangleInAnyLaneDirection) {
  const auto poly = rectangle(RectangleArea{Eigen::Vector2d::Zero(), 4.0, 3.0});
  for (double direction : {0.0, M_PI / 2, 0.4, -2.0}) {
    auto plan = polygonCoverage(poly, 1.0, 0.75, {direction, 0.1});
    ASSERT_TRUE(plan.ok());
    EXPECT_EQ(coveredShare(*plan, poly, 0.01), 1.0) << "direction " << direction;
  }
}

TEST(PolygonCoverage, FootprintsCoverAConcavePolygon) {
  // A U (concave, with a notch lanes cross) and an L.
  const std::vector<Eigen::Vector2d> u{{0, 0}, {5, 0}, {5, 4}, {3.8, 4}, {3.6, 1.2}, {1.3, 1.0}, {1.2, 4}, {0, 4}};
  const std::vector<Eigen::Vector2d> l{{0, 0}, {4, 0}, {4, 1}, {1.1, 1.3}, {1, 5}, {0, 5}};
  for (const auto& poly : {u, l})
    for (double direction : {0.0, M_PI / 2, 0.7}) {
      auto plan = polygonCoverage(poly, 1.0, 0.75, {direction, 0.15});
      ASSERT_TRUE(plan.ok());
      EXPECT_EQ(coveredShare(*plan, poly, 0.01), 1.0) << "direction " << direction;
    }
}

TEST(PolygonCoverage, SplitsLanesThatCrossTheNotchOfAConcavePolygon) {
  const std::vector<Eigen::Vector2d> u{{0, 0}, {5, 0}, {5, 4}, {4, 4}, {4, 1}, {1, 1}, {1, 4}, {0, 4}};
  auto plan = polygonCoverage(u, 0.5, 0.5, {0.0, 0.0});
  ASSERT_TRUE(plan.ok());
  // Lanes along x: 8 bands of 0.5 m; the six above y = 1 cross the notch and split in two.
  EXPECT_EQ(plan->lanes.size(), 2u + 2u * 6u);
}

TEST(PolygonCoverage, FliesAlternateLanesInOppositeDirections) {
  const auto poly = rectangle(RectangleArea{Eigen::Vector2d::Zero(), 4.0, 3.0});
  auto plan = polygonCoverage(poly, 1.0, 0.75, {0.0, 0.1});
  ASSERT_TRUE(plan.ok());
  ASSERT_GE(plan->lanes.size(), 2u);
  EXPECT_GT(plan->lanes[0].end.x(), plan->lanes[0].start.x());
  EXPECT_LT(plan->lanes[1].end.x(), plan->lanes[1].start.x());
}

TEST(PolygonCoverage, RejectsDegenerateOrSelfIntersectingPolygons) {
  EXPECT_FALSE(polygonCoverage({{0, 0}, {1, 0}}, 1.0, 1.0).ok());
  auto bowtie = polygonCoverage({{0, 0}, {2, 2}, {2, 0}, {0, 2}}, 1.0, 1.0);
  ASSERT_FALSE(bowtie.ok());
  EXPECT_NE(bowtie.error().message.find("simple"), std::string::npos);
  EXPECT_FALSE(polygonCoverage({{0, 0}, {1, 0}, {2, 0}}, 1.0, 1.0).ok());  // zero area
  const std::vector<Eigen::Vector2d> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_FALSE(polygonCoverage(square, 1.0, 1.0, {0.0, 1.0}).ok());
  EXPECT_FALSE(polygonCoverage(square, -1.0, 1.0).ok());
}

}  // namespace
}  // namespace airground::control
