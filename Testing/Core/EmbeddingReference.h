// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file EmbeddingReference.h
 * @brief The triangle-pair predicates of Embedding.cxx as they were before the
 * self-intersection search was made cheaper (commit c8db0c7), verbatim: the oracle that
 * TestEmbedding holds today's TrianglesMeetImproperly and SegmentMeetsTriangle to, answer
 * for answer. Test-only; do not change it with the library.
 */
#ifndef curvaturecycles_testing_EmbeddingReference_h
#define curvaturecycles_testing_EmbeddingReference_h

#include "Embedding.h"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>

namespace curvaturecycles
{
namespace testing
{
namespace reference
{
// clang-format off
inline int OrientationSign(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
inline bool SegmentMeetsTriangle(
  const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c);

/** Relative tolerance of the orientation tests (a volume against a product of lengths). */
constexpr double OrientationTolerance = 1e-12;

inline int Sign(double x, double tolerance)
{
  return x > tolerance ? 1 : (x < -tolerance ? -1 : 0);
}

/** 2D orientation of r against the line pq, with a relative tolerance. */
inline int Orientation2d(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r)
{
  const Eigen::Vector2d u = q - p, w = r - p;
  const double o = u.x() * w.y() - u.y() * w.x();
  return Sign(o, OrientationTolerance * u.norm() * w.norm());
}

/** Drops the coordinate along which the normal n is largest. */
struct Projection
{
  int X = 0, Y = 1;
  explicit Projection(const Vec3& n)
  {
    Vec3 a = n.cwiseAbs();
    int drop = 2;
    if (a.x() >= a.y() && a.x() >= a.z())
    {
      drop = 0;
    }
    else if (a.y() >= a.z())
    {
      drop = 1;
    }
    this->X = drop == 0 ? 1 : 0;
    this->Y = drop == 2 ? 1 : 2;
  }
  Eigen::Vector2d operator()(const Vec3& p) const
  {
    return Eigen::Vector2d(p[this->X], p[this->Y]);
  }
};

inline bool Segments2dMeet(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& a,
  const Eigen::Vector2d& b)
{
  const int o1 = Orientation2d(p, q, a), o2 = Orientation2d(p, q, b);
  const int o3 = Orientation2d(a, b, p), o4 = Orientation2d(a, b, q);
  if (o1 * o2 > 0 || o3 * o4 > 0)
  {
    return false;
  }
  if (o1 == 0 && o2 == 0)
  {
    // Collinear: overlapping extents along the line.
    const Eigen::Vector2d d = q - p;
    const double ta = d.dot(a - p), tb = d.dot(b - p), tq = d.dot(d);
    return std::max(ta, tb) >= 0.0 && std::min(ta, tb) <= tq;
  }
  return true;
}

inline bool PointIn2dTriangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
  const Eigen::Vector2d& c)
{
  const int s1 = Orientation2d(a, b, p), s2 = Orientation2d(b, c, p), s3 = Orientation2d(c, a, p);
  return !((s1 > 0 || s2 > 0 || s3 > 0) && (s1 < 0 || s2 < 0 || s3 < 0));
}

/** Segment and triangle in one plane (n: a normal of that plane). */
inline bool CoplanarSegmentMeetsTriangle(
  const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n)
{
  const Projection proj(n);
  const Eigen::Vector2d p2 = proj(p), q2 = proj(q), a2 = proj(a), b2 = proj(b), c2 = proj(c);
  return PointIn2dTriangle(p2, a2, b2, c2) || PointIn2dTriangle(q2, a2, b2, c2) ||
    Segments2dMeet(p2, q2, a2, b2) || Segments2dMeet(p2, q2, b2, c2) ||
    Segments2dMeet(p2, q2, c2, a2);
}

/** Edge v -> x lies in the plane of triangle (v, y, z) and points into its closed corner. */
inline bool InPlaneEdgeEntersCorner(const Vec3& v, const Vec3& x, const Vec3& y, const Vec3& z)
{
  if (OrientationSign(v, y, z, x) != 0)
  {
    return false;
  }
  const Projection proj((y - v).cross(z - v));
  const Eigen::Vector2d v2 = proj(v), x2 = proj(x), y2 = proj(y), z2 = proj(z);
  const int turn = Orientation2d(v2, y2, z2);
  const int s1 = Orientation2d(v2, y2, x2), s2 = Orientation2d(v2, x2, z2);
  if (turn == 0)
  {
    return true; // degenerate corner: count as touching
  }
  if (s1 == 0 && s2 == 0)
  {
    return true;
  }
  // Inside the corner (angle < 180 degrees) iff both turns agree with the corner's, or one
  // is collinear with a side and points along it.
  const auto along = [&](const Eigen::Vector2d& side) { return (side - v2).dot(x2 - v2) > 0.0; };
  if (s1 == 0)
  {
    return along(y2);
  }
  if (s2 == 0)
  {
    return along(z2);
  }
  return s1 == turn && s2 == turn;
}

inline bool DisjointTrianglesMeet(const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b)
{
  int sb[3], sa[3];
  for (int i = 0; i < 3; ++i)
  {
    sb[i] = OrientationSign(a[0], a[1], a[2], b[i]);
    sa[i] = OrientationSign(b[0], b[1], b[2], a[i]);
  }
  const auto oneSide = [](const int* s)
  { return (s[0] > 0 && s[1] > 0 && s[2] > 0) || (s[0] < 0 && s[1] < 0 && s[2] < 0); };
  if (oneSide(sb) || oneSide(sa))
  {
    return false;
  }
  if (sb[0] == 0 && sb[1] == 0 && sb[2] == 0)
  {
    const Vec3 n = (a[1] - a[0]).cross(a[2] - a[0]);
    for (int i = 0; i < 3; ++i)
    {
      if (CoplanarSegmentMeetsTriangle(a[i], a[(i + 1) % 3], b[0], b[1], b[2], n))
      {
        return true;
      }
    }
    const Projection proj(n);
    return PointIn2dTriangle(proj(b[0]), proj(a[0]), proj(a[1]), proj(a[2]));
  }
  for (int i = 0; i < 3; ++i)
  {
    if (SegmentMeetsTriangle(a[i], a[(i + 1) % 3], b[0], b[1], b[2]) ||
      SegmentMeetsTriangle(b[i], b[(i + 1) % 3], a[0], a[1], a[2]))
    {
      return true;
    }
  }
  return false;
}


inline int OrientationSign(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  const Vec3 u = b - a, v = c - a, w = d - a;
  const double o = u.cross(v).dot(w);
  // |o| <= tol |u| |v| |w| without square roots.
  const double bound = OrientationTolerance * OrientationTolerance * u.squaredNorm() *
    v.squaredNorm() * w.squaredNorm();
  return o * o <= bound ? 0 : (o > 0.0 ? 1 : -1);
}


inline bool SegmentMeetsTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const int sp = OrientationSign(a, b, c, p), sq = OrientationSign(a, b, c, q);
  if (sp * sq > 0)
  {
    return false;
  }
  if (sp == 0 && sq == 0)
  {
    return CoplanarSegmentMeetsTriangle(p, q, a, b, c, (b - a).cross(c - a));
  }
  // The line pq crosses the plane inside the closed triangle iff it passes every edge on
  // the same side (or touches it).
  const int s1 = OrientationSign(p, q, a, b), s2 = OrientationSign(p, q, b, c),
            s3 = OrientationSign(p, q, c, a);
  return !((s1 > 0 || s2 > 0 || s3 > 0) && (s1 < 0 || s2 < 0 || s3 < 0));
}

inline bool TrianglesMeetImproperly(const std::array<Vec3, 3>& a, const std::array<Id, 3>& aIds,
  const std::array<Vec3, 3>& b, const std::array<Id, 3>& bIds)
{
  int shared = 0, ia[3] = { -1, -1, -1 }, ib[3] = { -1, -1, -1 };
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      if (aIds[i] >= 0 && aIds[i] == bIds[j])
      {
        ia[shared] = i;
        ib[shared] = j;
        ++shared;
      }
    }
  }
  if (shared == 0)
  {
    return DisjointTrianglesMeet(a, b);
  }
  if (shared == 3)
  {
    return true; // the same triangle twice
  }
  if (shared == 1)
  {
    const Vec3& v = a[ia[0]];
    const Vec3 &a1 = a[(ia[0] + 1) % 3], &a2 = a[(ia[0] + 2) % 3];
    const Vec3 &b1 = b[(ib[0] + 1) % 3], &b2 = b[(ib[0] + 2) % 3];
    // Quick: if one triangle's other two vertices lie strictly on one side of the other's
    // plane, the triangles meet in v only.
    const int s1 = OrientationSign(b[0], b[1], b[2], a1),
              s2 = OrientationSign(b[0], b[1], b[2], a2);
    if (s1 == s2 && s1 != 0)
    {
      return false;
    }
    const int s3 = OrientationSign(a[0], a[1], a[2], b1),
              s4 = OrientationSign(a[0], a[1], a[2], b2);
    if (s3 == s4 && s3 != 0)
    {
      return false;
    }
    // A contact away from v ends on an edge opposite v, or runs along an edge at v that
    // lies in the other triangle's plane.
    return SegmentMeetsTriangle(a1, a2, b[0], b[1], b[2]) ||
      SegmentMeetsTriangle(b1, b2, a[0], a[1], a[2]) || InPlaneEdgeEntersCorner(v, a1, b1, b2) ||
      InPlaneEdgeEntersCorner(v, a2, b1, b2) || InPlaneEdgeEntersCorner(v, b1, a1, a2) ||
      InPlaneEdgeEntersCorner(v, b2, a1, a2);
  }
  // A shared edge uw: the triangles meet elsewhere only if folded onto each other.
  const Vec3& u = a[ia[0]];
  const Vec3& w = a[ia[1]];
  const Vec3& ao = a[3 - ia[0] - ia[1]];
  const Vec3& bo = b[3 - ib[0] - ib[1]];
  if (OrientationSign(u, w, ao, bo) != 0)
  {
    return false;
  }
  const Vec3 axis = (w - u).normalized();
  const Vec3 pa = (ao - u) - axis * axis.dot(ao - u);
  const Vec3 pb = (bo - u) - axis * axis.dot(bo - u);
  return pa.dot(pb) >= 0.0;
}
// clang-format on
} // namespace reference
} // namespace testing
} // namespace curvaturecycles

#endif
