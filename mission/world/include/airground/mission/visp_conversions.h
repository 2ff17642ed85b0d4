#pragma once
// ViSP ↔ Eigen for rigid transforms, at the boundary between the mission (Eigen) and
// perception, calibration and the renderer (vpHomogeneousMatrix).

#include <Eigen/Geometry>
#include <visp3/core/vpHomogeneousMatrix.h>

namespace airground::mission {

vpHomogeneousMatrix toVisp(const Eigen::Isometry3d& t);
Eigen::Isometry3d toEigen(const vpHomogeneousMatrix& t);

}  // namespace airground::mission
