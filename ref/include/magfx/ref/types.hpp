// Vector and matrix types of the reference model.
#pragma once

#include <Eigen/Core>

namespace magfx::ref {

using vec3 = Eigen::Vector3d;
using mat3 = Eigen::Matrix3d;

}  // namespace magfx::ref
