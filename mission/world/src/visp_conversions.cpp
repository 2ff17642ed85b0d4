#include "airground/mission/visp_conversions.h"

namespace airground::mission {

vpHomogeneousMatrix toVisp(const Eigen::Isometry3d& t) {
  vpHomogeneousMatrix m;
  for (unsigned r = 0; r < 3; ++r) {
    for (unsigned c = 0; c < 3; ++c) m[r][c] = t.linear()(r, c);
    m[r][3] = t.translation()(r);
  }
  return m;
}

Eigen::Isometry3d toEigen(const vpHomogeneousMatrix& m) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) t.linear()(r, c) = m[static_cast<unsigned>(r)][static_cast<unsigned>(c)];
    t.translation()(r) = m[static_cast<unsigned>(r)][3];
  }
  return t;
}

}  // namespace airground::mission
