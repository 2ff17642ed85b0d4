#include "airground/perception/robust_marker_detector.h"

#include <gtest/gtest.h>

namespace airground::perception {
namespace {

TEST(RobustMarkerDetector, Placeholder) { SUCCEED(); }

}  // namespace
}  // namespace airground::perception
