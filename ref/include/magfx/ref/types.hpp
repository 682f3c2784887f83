// Vector and matrix types of the reference model.
#pragma once

#include <Eigen/Core>

namespace magfx::ref {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

}  // namespace magfx::ref
