// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Vec3Arrays.h
 * @brief Eigen 3-vectors read from and written to flat coordinate arrays.
 *
 * The core keeps points, normals and directions as flat arrays (x0 y0 z0 x1 y1 z1 ...,
 * STYLE.md 3); the curvature frame and the cross field compute on Eigen vectors. These are
 * the few lines that cross between the two, written once.
 */
#ifndef curvaturecycles_Vec3Arrays_h
#define curvaturecycles_Vec3Arrays_h

#include "CoreTypes.h"

#include <Eigen/Core>

#include <cmath>

namespace curvaturecycles
{

using Vec3 = Eigen::Vector3d;

/** Vector i of a flat array of 3-vectors. */
template<typename Array>
Vec3 Get3(const Array& a, Id i)
{
  return Vec3(a[3 * i], a[3 * i + 1], a[3 * i + 2]);
}

/** Stores v as vector i of a flat array of 3-vectors. */
template<typename Array>
void Set3(Array& a, Id i, const Vec3& v)
{
  a[3 * i] = v[0];
  a[3 * i + 1] = v[1];
  a[3 * i + 2] = v[2];
}

/** No NaN or infinite coordinate. */
inline bool IsFinite(const Vec3& v)
{
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

} // namespace curvaturecycles

#endif
