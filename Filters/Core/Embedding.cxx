// SPDX-License-Identifier: BSD-3-Clause
#include "Embedding.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

namespace curvaturecycles
{

namespace
{

/** Relative tolerance of the orientation tests (a volume against a product of lengths). */
constexpr double OrientationTolerance = 1e-12;

int Sign(double x, double tolerance)
{
  return x > tolerance ? 1 : (x < -tolerance ? -1 : 0);
}

/**
 * 2D orientation of r against the line pq, with a relative tolerance: the sign of
 * o = u x w (u = q - p, w = r - p), 0 when |o| <= tol |u| |w|. The squares o^2 and
 * tol^2 |u|^2 |w|^2 decide without square roots wherever they differ by more than a
 * relative 1e-9 (each is within a few roundings of its exact value, about 1e-15, while
 * |u|^2 and |w|^2 lie in [1e-100, 1e100], so that nothing underflows); within that band, or
 * outside that range, the rounded square roots decide as they always did. So the sign is
 * the one of the square-root form on every input.
 */
inline int Orientation2d(
  const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r)
{
  const Eigen::Vector2d u = q - p, w = r - p;
  const double o = u.x() * w.y() - u.y() * w.x();
  const double uu = u.squaredNorm(), ww = w.squaredNorm();
  if (uu > 1e-100 && uu < 1e100 && ww > 1e-100 && ww < 1e100)
  {
    const double oo = o * o, bound = OrientationTolerance * OrientationTolerance * uu * ww;
    if (oo > bound * (1.0 + 1e-9))
    {
      return o > 0.0 ? 1 : -1;
    }
    if (oo < bound * (1.0 - 1e-9))
    {
      return 0;
    }
  }
  return Sign(o, OrientationTolerance * std::sqrt(uu) * std::sqrt(ww));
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

/** Segments pq and ab meet, given o1, o2: a and b against pq, o3, o4: p and q against ab
 * (Orientation2d). */
bool Segments2dMeet(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& a,
  const Eigen::Vector2d& b, int o1, int o2, int o3, int o4)
{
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

/** Three orientations of a point against the edges of a triangle say it is in the closed
 * triangle: none strictly on the other side of one edge than of another. */
bool InsideBySides(int s1, int s2, int s3)
{
  return !((s1 > 0 || s2 > 0 || s3 > 0) && (s1 < 0 || s2 < 0 || s3 < 0));
}

bool PointIn2dTriangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
  const Eigen::Vector2d& c)
{
  return InsideBySides(Orientation2d(a, b, p), Orientation2d(b, c, p), Orientation2d(c, a, p));
}

/**
 * The orientations CoplanarSegmentMeetsTriangle decides by, each computed when first asked
 * for and then kept: End(e, k), end point e (p, q) against the edge (corner k, corner k + 1)
 * of the triangle; Corner(k), corner k against the line pq. The tests ask for the same
 * Orientation2d(x, y, z) calls as before, only fewer of them (a result already decided
 * needs no more), so every answer is the same.
 */
class CoplanarSides
{
public:
  CoplanarSides(const std::array<Eigen::Vector2d, 2>& ends, const std::array<Eigen::Vector2d, 3>& t)
    : Ends(ends)
    , T(t)
  {
  }
  int End(int e, int k)
  {
    int& s = this->EndSide[e][k];
    return s != Unknown ? s : (s = Orientation2d(this->T[k], this->T[(k + 1) % 3], this->Ends[e]));
  }
  int Corner(int k)
  {
    int& s = this->CornerSide[k];
    return s != Unknown ? s : (s = Orientation2d(this->Ends[0], this->Ends[1], this->T[k]));
  }
  /** PointIn2dTriangle of end point e: not strictly on both sides of edges. */
  bool EndInside(int e)
  {
    bool positive = false, negative = false;
    for (int k = 0; k < 3 && !(positive && negative); ++k)
    {
      const int s = this->End(e, k);
      positive = positive || s > 0;
      negative = negative || s < 0;
    }
    return !(positive && negative);
  }
  /** Segments2dMeet(p, q, corner k, corner k + 1). */
  bool MeetsEdge(int k)
  {
    if (this->End(0, k) * this->End(1, k) > 0 || this->Corner(k) * this->Corner((k + 1) % 3) > 0)
    {
      return false;
    }
    return Segments2dMeet(this->Ends[0], this->Ends[1], this->T[k], this->T[(k + 1) % 3],
      this->Corner(k), this->Corner((k + 1) % 3), this->End(0, k), this->End(1, k));
  }

private:
  static constexpr int Unknown = 2;
  const std::array<Eigen::Vector2d, 2>& Ends;
  const std::array<Eigen::Vector2d, 3>& T;
  int EndSide[2][3] = { { Unknown, Unknown, Unknown }, { Unknown, Unknown, Unknown } };
  int CornerSide[3] = { Unknown, Unknown, Unknown };
};

/** Segment and triangle in one plane (n: a normal of that plane): an end point in the
 * triangle, or the segment meeting an edge. */
bool CoplanarSegmentMeetsTriangle(
  const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n)
{
  const Projection proj(n);
  const std::array<Eigen::Vector2d, 2> ends{ proj(p), proj(q) };
  const std::array<Eigen::Vector2d, 3> t{ proj(a), proj(b), proj(c) };
  CoplanarSides sides(ends, t);
  return sides.EndInside(0) || sides.EndInside(1) || sides.MeetsEdge(0) || sides.MeetsEdge(1) ||
    sides.MeetsEdge(2);
}

/**
 * Edges v -> x in the plane of triangle (v, y, z) that point into its closed corner; the
 * corner's projection and turn are computed once for the edges tested against it.
 * plane: OrientedPlane(v, y, z), whose Sign is OrientationSign(v, y, z, .).
 */
class CornerTest
{
public:
  CornerTest(const OrientedPlane& plane, const Vec3& v, const Vec3& y, const Vec3& z)
    : Plane(plane)
    , V(v)
    , Y(y)
    , Z(z)
  {
  }
  bool Enters(const Vec3& x);

private:
  const OrientedPlane& Plane;
  const Vec3 &V, &Y, &Z;
  bool Projected = false;
  Projection Proj{ Vec3::UnitZ() };
  Eigen::Vector2d V2, Y2, Z2;
  int Turn = 0;
};

bool CornerTest::Enters(const Vec3& x)
{
  if (this->Plane.Sign(x) != 0)
  {
    return false;
  }
  if (!this->Projected)
  {
    this->Proj = Projection(this->Plane.Normal); // (y - v) x (z - v)
    this->V2 = this->Proj(this->V);
    this->Z2 = this->Proj(this->Z);
    this->Y2 = this->Proj(this->Y);
    this->Turn = Orientation2d(this->V2, this->Y2, this->Z2);
    this->Projected = true;
  }
  if (this->Turn == 0)
  {
    return true; // degenerate corner: count as touching
  }
  const Eigen::Vector2d x2 = this->Proj(x);
  const int s1 = Orientation2d(this->V2, this->Y2, x2), s2 = Orientation2d(this->V2, x2, this->Z2);
  if (s1 == 0 && s2 == 0)
  {
    return true;
  }
  // Inside the corner (angle < 180 degrees) iff both turns agree with the corner's, or one
  // is collinear with a side and points along it.
  const auto along = [&](const Eigen::Vector2d& side)
  { return (side - this->V2).dot(x2 - this->V2) > 0.0; };
  if (s1 == 0)
  {
    return along(this->Y2);
  }
  if (s2 == 0)
  {
    return along(this->Z2);
  }
  return s1 == this->Turn && s2 == this->Turn;
}

/**
 * SegmentMeetsTriangle(p, q, a, b, c) given what it computes first: sp, sq, the sides
 * OrientationSign(a, b, c, .) of p and q, and n = (b - a) x (c - a) (an OrientedPlane's).
 */
bool SegmentMeetsTriangleBySides(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
  const Vec3& c, const Vec3& n, int sp, int sq)
{
  if (sp * sq > 0)
  {
    return false;
  }
  if (sp == 0 && sq == 0)
  {
    return CoplanarSegmentMeetsTriangle(p, q, a, b, c, n);
  }
  // The line pq crosses the plane inside the closed triangle iff it passes every edge on
  // the same side (or touches it).
  const int s1 = OrientationSign(p, q, a, b), s2 = OrientationSign(p, q, b, c),
            s3 = OrientationSign(p, q, c, a);
  return InsideBySides(s1, s2, s3);
}

/** The plane of the corner (v, y, z) of a triangle t = (t0, t1, t2): t's plane when v is t0
 * (the same arithmetic), else its own. */
OrientedPlane CornerPlane(const OrientedPlane& plane, const std::array<Vec3, 3>& t, const Vec3& v,
  const Vec3& y, const Vec3& z)
{
  return t[0] == v && t[1] == y && t[2] == z ? plane : OrientedPlane(v, y, z);
}

/** TrianglesMeetImproperly for triangles sharing the vertex v = a[ia] = b[ib] only, with
 * their planes planeA = OrientedPlane(a[0], a[1], a[2]) and planeB. */
bool SharedVertexTrianglesMeet(const std::array<Vec3, 3>& a, const OrientedPlane& planeA, int ia,
  const std::array<Vec3, 3>& b, const OrientedPlane& planeB, int ib)
{
  const Vec3& v = a[ia];
  const Vec3 &a1 = a[(ia + 1) % 3], &a2 = a[(ia + 2) % 3];
  const Vec3 &b1 = b[(ib + 1) % 3], &b2 = b[(ib + 2) % 3];
  // Quick: if one triangle's other two vertices lie strictly on one side of the other's
  // plane, the triangles meet in v only.
  const int s1 = planeB.Sign(a1), s2 = planeB.Sign(a2);
  if (s1 == s2 && s1 != 0)
  {
    return false;
  }
  const int s3 = planeA.Sign(b1), s4 = planeA.Sign(b2);
  if (s3 == s4 && s3 != 0)
  {
    return false;
  }
  // A contact away from v ends on an edge opposite v, or runs along an edge at v that
  // lies in the other triangle's plane.
  if (SegmentMeetsTriangleBySides(a1, a2, b[0], b[1], b[2], planeB.Normal, s1, s2) ||
    SegmentMeetsTriangleBySides(b1, b2, a[0], a[1], a[2], planeA.Normal, s3, s4))
  {
    return true;
  }
  const OrientedPlane planeVB = CornerPlane(planeB, b, v, b1, b2);
  CornerTest cornerB(planeVB, v, b1, b2);
  if (cornerB.Enters(a1) || cornerB.Enters(a2))
  {
    return true;
  }
  const OrientedPlane planeVA = CornerPlane(planeA, a, v, a1, a2);
  CornerTest cornerA(planeVA, v, a1, a2);
  return cornerA.Enters(b1) || cornerA.Enters(b2);
}

/** TrianglesMeetImproperly for triangles that share no vertex, with their planes. */
bool DisjointTrianglesMeet(const std::array<Vec3, 3>& a, const OrientedPlane& planeA,
  const std::array<Vec3, 3>& b, const OrientedPlane& planeB)
{
  int sb[3], sa[3];
  for (int i = 0; i < 3; ++i)
  {
    sb[i] = planeA.Sign(b[i]);
    sa[i] = planeB.Sign(a[i]);
  }
  const auto oneSide = [](const int* s)
  { return (s[0] > 0 && s[1] > 0 && s[2] > 0) || (s[0] < 0 && s[1] < 0 && s[2] < 0); };
  if (oneSide(sb) || oneSide(sa))
  {
    return false;
  }
  if (sb[0] == 0 && sb[1] == 0 && sb[2] == 0)
  {
    const Vec3& n = planeA.Normal; // (a1 - a0) x (a2 - a0)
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
    const int j = (i + 1) % 3;
    if (SegmentMeetsTriangleBySides(a[i], a[j], b[0], b[1], b[2], planeB.Normal, sa[i], sa[j]) ||
      SegmentMeetsTriangleBySides(b[i], b[j], a[0], a[1], a[2], planeA.Normal, sb[i], sb[j]))
    {
      return true;
    }
  }
  return false;
}

/**
 * The tests of Ericson 5.1.5 at corner q of the triangle a q r (q = b with r = c, and q = c
 * with r = b: the same tests with the roles of the two corners swapped). daq = aq . (p - a),
 * dar = ar . (p - a). Dq = aq . (p - q), Dr = ar . (p - q), Edge: the barycentric weight of
 * r times the triangle's doubled area (vc for q = b, vb for q = c). Nearest is q itself, or
 * a point of the edge aq, or neither (Nearest false).
 */
struct CornerRegion
{
  double Dq = 0.0, Dr = 0.0, Edge = 0.0;
  bool Nearest = false;
  Vec3 Point;
};
CornerRegion TestCorner(const Vec3& p, const Vec3& a, const Vec3& q, const Vec3& aq, const Vec3& ar,
  double daq, double dar)
{
  CornerRegion t;
  const Vec3 qp = p - q;
  t.Dq = aq.dot(qp);
  t.Dr = ar.dot(qp);
  if (t.Dq >= 0 && t.Dr <= t.Dq)
  {
    t.Nearest = true;
    t.Point = q;
    return t;
  }
  t.Edge = daq * t.Dr - t.Dq * dar;
  if (t.Edge <= 0 && daq >= 0 && t.Dq <= 0)
  {
    t.Nearest = true;
    t.Point = a + aq * (daq / (daq - t.Dq));
  }
  return t;
}

/** Ericson, Real-Time Collision Detection 5.1.5: closest point of triangle abc to p. */
Vec3 ClosestPointOnTriangleImpl(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0)
  {
    return a;
  }
  const CornerRegion atB = TestCorner(p, a, b, ab, ac, d1, d2); // d3, d4, vc
  if (atB.Nearest)
  {
    return atB.Point;
  }
  const CornerRegion atC = TestCorner(p, a, c, ac, ab, d2, d1); // d6, d5, vb
  if (atC.Nearest)
  {
    return atC.Point;
  }
  const double d3 = atB.Dq, d4 = atB.Dr, d5 = atC.Dr, d6 = atC.Dq;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
  {
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  }
  const double vb = atC.Edge, vc = atB.Edge;
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

/** Ericson 5.1.9: distance between segments p1q1 and p2q2. */
double SegmentSegmentDistance(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2)
{
  const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  const double tiny = 1e-300;
  if (a <= tiny && e <= tiny)
  {
    return r.norm();
  }
  if (a <= tiny)
  {
    t = std::clamp(f / e, 0.0, 1.0);
  }
  else
  {
    const double c = d1.dot(r);
    if (e <= tiny)
    {
      s = std::clamp(-c / a, 0.0, 1.0);
    }
    else
    {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 0.0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0)
      {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      }
      else if (t > 1.0)
      {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p1 + d1 * s) - (p2 + d2 * t)).norm();
}

/** The vertices two triangles share by id (ids < 0 are never shared): A[i], B[i] for
 * i < Count, in the order of a's corners. Triangles with repeated ids (never from a mesh:
 * BuildSurfaceMesh drops such faces) can match more than three times; Count stops at 3,
 * which reads as the same triangle twice (they meet). */
struct SharedIds
{
  int Count = 0, A[3] = { -1, -1, -1 }, B[3] = { -1, -1, -1 };
  SharedIds(const std::array<Id, 3>& aIds, const std::array<Id, 3>& bIds)
  {
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3 && this->Count < 3; ++j)
      {
        if (aIds[i] >= 0 && aIds[i] == bIds[j])
        {
          this->A[this->Count] = i;
          this->B[this->Count] = j;
          ++this->Count;
        }
      }
    }
  }
};

/** TrianglesMeetImproperly for a shared edge uw: they meet elsewhere only if folded onto
 * each other. */
bool SharedEdgeTrianglesMeet(
  const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b, const SharedIds& shared)
{
  const Vec3& u = a[shared.A[0]];
  const Vec3& w = a[shared.A[1]];
  const Vec3& ao = a[3 - shared.A[0] - shared.A[1]];
  const Vec3& bo = b[3 - shared.B[0] - shared.B[1]];
  if (OrientationSign(u, w, ao, bo) != 0)
  {
    return false;
  }
  const Vec3 axis = (w - u).normalized();
  const Vec3 pa = (ao - u) - axis * axis.dot(ao - u);
  const Vec3 pb = (bo - u) - axis * axis.dot(bo - u);
  return pa.dot(pb) >= 0.0;
}

/**
 * The segment pq stays further than 1e-6 of the extent of the five points from the triangle
 * abc (plus 1e-10 of their largest coordinate, for rounding): far beyond every tolerance of
 * these tests, so no tolerant contact is possible. Computed on the points moved to their box
 * corner and scaled to unit extent; any NaN reads as "not apart". Not used for a sliver
 * (twice its area under 1e-6 of its longest edge squared: its plane says little), nor beyond
 * coordinates of 1e60 or extents below 1e-60, where the tolerant answer stands. (The
 * orientation tests' products already overflow from coordinates of about 1e51 and read
 * "touching"; between that and 1e60 this check is what tells such pieces apart.)
 */
bool ClearlyApart(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const Vec3 lo = p.cwiseMin(q).cwiseMin(a).cwiseMin(b).cwiseMin(c);
  const Vec3 hi = p.cwiseMax(q).cwiseMax(a).cwiseMax(b).cwiseMax(c);
  const double extent = (hi - lo).maxCoeff();
  const double magnitude = std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff());
  if (!(extent > 1e-60) || !(magnitude < 1e60))
  {
    return false; // out of the range this check is written for: keep the tolerant answer
  }
  const double margin = 1e-6 + 1e-10 * (magnitude / extent); // in units of the extent
  const auto unit = [&](const Vec3& x) -> Vec3 { return (x - lo) / extent; };
  const Vec3 p1 = unit(p), q1 = unit(q), a1 = unit(a), b1 = unit(b), c1 = unit(c);
  const Vec3 n = (b1 - a1).cross(c1 - a1);
  const double longest =
    std::max({ (b1 - a1).squaredNorm(), (c1 - b1).squaredNorm(), (a1 - c1).squaredNorm() });
  if (!(n.norm() > 1e-6 * longest))
  {
    return false; // a sliver: its plane is no guide, keep the tolerant answer
  }
  const Vec3 segLo = p1.cwiseMin(q1), segHi = p1.cwiseMax(q1);
  const Vec3 triLo = a1.cwiseMin(b1).cwiseMin(c1), triHi = a1.cwiseMax(b1).cwiseMax(c1);
  if ((segLo - triHi).maxCoeff() > margin || (triLo - segHi).maxCoeff() > margin)
  {
    return true; // boxes apart by more than the margin along some axis
  }
  double d = std::min((ClosestPointOnTriangleImpl(p1, a1, b1, c1) - p1).norm(),
    (ClosestPointOnTriangleImpl(q1, a1, b1, c1) - q1).norm());
  d = std::min({ d, SegmentSegmentDistance(p1, q1, a1, b1), SegmentSegmentDistance(p1, q1, b1, c1),
    SegmentSegmentDistance(p1, q1, c1, a1) });
  const double hp = n.dot(p1 - a1), hq = n.dot(q1 - a1);
  if (hp != hq)
  {
    const Vec3 x = p1 + (q1 - p1) * std::clamp(hp / (hp - hq), 0.0, 1.0);
    d = std::min(d, (ClosestPointOnTriangleImpl(x, a1, b1, c1) - x).norm());
  }
  return d > margin;
}

/**
 * The tolerant tests above say "meets" for nearly coplanar pieces that lie clearly apart in
 * their plane: a segment with one end within the tolerance of a plane and the other just
 * beyond has all three edge orientations of the crossing test within the tolerance. That
 * refused flat CAD faces whose points lie 1e-13 off their plane (the bracket: 104 pairs, all
 * of them neighbours around a vertex on a straight crease). A "meets" is therefore checked
 * against the distances: two triangles meet only where an edge of one meets the other, so
 * six clearly apart edges mean no contact.
 */
bool TrianglesClearlyApart(const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b)
{
  for (int i = 0; i < 3; ++i)
  {
    const int j = (i + 1) % 3;
    if (!ClearlyApart(a[i], a[j], b[0], b[1], b[2]) || !ClearlyApart(b[i], b[j], a[0], a[1], a[2]))
    {
      return false;
    }
  }
  return true;
}

/** Triangles sharing the vertex v = a[ia] = b[ib] meet elsewhere only where the edge of one
 * opposite v meets the other (the far end of their common part is on such an edge, or is an
 * end of one): both opposite edges clearly apart mean no contact but v. */
bool OppositeEdgesClear(const std::array<Vec3, 3>& a, int ia, const std::array<Vec3, 3>& b, int ib)
{
  return ClearlyApart(a[(ia + 1) % 3], a[(ia + 2) % 3], b[0], b[1], b[2]) &&
    ClearlyApart(b[(ib + 1) % 3], b[(ib + 2) % 3], a[0], a[1], a[2]);
}

/** TrianglesMeetImproperly given the triangles' planes (OrientedPlane(t[0], t[1], t[2])) and
 * shared vertices. */
bool MeetImproperly(const std::array<Vec3, 3>& a, const OrientedPlane& planeA,
  const std::array<Vec3, 3>& b, const OrientedPlane& planeB, const SharedIds& shared)
{
  if (shared.Count == 0)
  {
    return DisjointTrianglesMeet(a, planeA, b, planeB) && !TrianglesClearlyApart(a, b);
  }
  if (shared.Count == 1)
  {
    return SharedVertexTrianglesMeet(a, planeA, shared.A[0], b, planeB, shared.B[0]) &&
      !OppositeEdgesClear(a, shared.A[0], b, shared.B[0]);
  }
  return shared.Count == 3 || SharedEdgeTrianglesMeet(a, b, shared);
}

} // namespace

int OrientationSign(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d)
{
  const Vec3 u = b - a, v = c - a, w = d - a;
  const double o = u.cross(v).dot(w);
  // |o| <= tol |u| |v| |w| without square roots.
  const double bound = OrientationTolerance * OrientationTolerance * u.squaredNorm() *
    v.squaredNorm() * w.squaredNorm();
  return o * o <= bound ? 0 : (o > 0.0 ? 1 : -1);
}

OrientedPlane::OrientedPlane(const Vec3& a, const Vec3& b, const Vec3& c)
  : Origin(a)
{
  const Vec3 u = b - a, v = c - a;
  this->Normal = u.cross(v);
  this->Scale = OrientationTolerance * OrientationTolerance * u.squaredNorm() * v.squaredNorm();
}

bool SegmentMeetsTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c)
{
  const OrientedPlane plane(a, b, c);
  return SegmentMeetsTriangleBySides(p, q, a, b, c, plane.Normal, plane.Sign(p), plane.Sign(q));
}

bool TrianglesMeetImproperly(const std::array<Vec3, 3>& a, const std::array<Id, 3>& aIds,
  const std::array<Vec3, 3>& b, const std::array<Id, 3>& bIds)
{
  const SharedIds shared(aIds, bIds);
  if (shared.Count == 0 || shared.Count == 1)
  {
    const OrientedPlane planeA(a[0], a[1], a[2]), planeB(b[0], b[1], b[2]);
    return MeetImproperly(a, planeA, b, planeB, shared);
  }
  return shared.Count == 3 || SharedEdgeTrianglesMeet(a, b, shared);
}

Vec3 ClosestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
  return ClosestPointOnTriangleImpl(p, a, b, c);
}

double SegmentTriangleDistance(
  const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c)
{
  if (SegmentMeetsTriangle(p, q, a, b, c))
  {
    return 0.0;
  }
  double d = std::min((ClosestPointOnTriangleImpl(p, a, b, c) - p).norm(),
    (ClosestPointOnTriangleImpl(q, a, b, c) - q).norm());
  d = std::min(d, SegmentSegmentDistance(p, q, a, b));
  d = std::min(d, SegmentSegmentDistance(p, q, b, c));
  return std::min(d, SegmentSegmentDistance(p, q, c, a));
}

void AppendFaceTriangles(const SurfaceMesh& mesh, Id f, FaceTriangles& t)
{
  const Id begin = mesh.FaceOffsets[f], end = mesh.FaceOffsets[f + 1];
  for (Id h = begin + 1; h + 1 < end; ++h)
  {
    t.Vertices.push_back(
      { mesh.FaceVertices[begin], mesh.FaceVertices[h], mesh.FaceVertices[h + 1] });
    t.Face.push_back(f);
    t.WholeFace.push_back(end - begin == 3);
  }
}

namespace
{

/** The running sums of one component (SumVolumes keeps them in registers). */
struct RunningSums
{
  double Volume = 0.0, Area = 0.0, Squares = 0.0; ///< Squares: sum of squared edges
};

/** ComponentVolumes over faces [begin, end): sums per component, box and longest edge. */
struct VolumeBlock
{
  std::vector<RunningSums> Sums;
  Vec3 Lo = Vec3::Constant(std::numeric_limits<double>::infinity()), Hi = -Lo;
  double Longest = 0.0; ///< squared
};

/** 1 / (4 sqrt 3): Weitzenboeck's factor from squared edges to an area bound. */
const double SquaresToArea = 1.0 / (4.0 * std::sqrt(3.0));

/**
 * Fan triangle (p, q, r) into the sums (the volume relative to the component's origin o);
 * with the box of its corners and its longest squared edge when Extent (a triangular face).
 */
template<bool Extent, bool Area>
inline void AddTriangle(
  const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& o, RunningSums& sums, VolumeBlock& block)
{
  const Vec3 a = p - o, b = q - o, d = r - o;
  sums.Volume += a.dot(b.cross(d)) / 6.0;
  if (Area)
  {
    sums.Area += 0.5 * (b - a).cross(d - a).norm();
  }
  const double pr = (p - r).squaredNorm(), qp = (q - p).squaredNorm(), rq = (r - q).squaredNorm();
  sums.Squares += pr + qp + rq;
  if (Extent)
  {
    block.Longest = std::max({ block.Longest, pr, qp, rq });
  }
}

/** The longest squared boundary edge of a polygon. */
void AddPolygonExtent(const SurfaceMesh& mesh, Id first, Id last, VolumeBlock& block)
{
  const Id* corners = mesh.FaceVertices.data();
  Vec3 prev = PointOf(mesh, corners[last - 1]);
  for (Id h = first; h < last; ++h)
  {
    const Vec3 p = PointOf(mesh, corners[h]);
    block.Longest = std::max(block.Longest, (p - prev).squaredNorm());
    prev = p;
  }
}

/** The box of points [begin, end) that are corners of real faces (VertexComponent set):
 * the box of those corners, as min and max do not depend on the order. */
void AddPointBox(const SurfaceMesh& mesh, Id begin, Id end, VolumeBlock& block)
{
  for (Id v = begin; v < end; ++v)
  {
    if (mesh.VertexComponent[v] != NoId)
    {
      const Vec3 p = PointOf(mesh, v);
      block.Lo = block.Lo.cwiseMin(p);
      block.Hi = block.Hi.cwiseMax(p);
    }
  }
}

/**
 * Faces [begin, end) into block: per component the sums of the fan triangles' signed
 * volumes a . (b x d) / 6, squared edges and (when Area) areas, relative to the component's
 * origin, in face order; the longest boundary edge when Extent (the box: AddPointBox).
 * The running sums of the current component stay in registers (consecutive faces are nearly
 * always of one component): the same additions in the same order as one sum per component
 * in memory. Triangles, nearly every face, read their corners once. Each sum is the same
 * whichever others are taken.
 */
template<bool Extent, bool Area>
void SumVolumes(
  const SurfaceMesh& mesh, const std::vector<Vec3>& origin, Id begin, Id end, VolumeBlock& block)
{
  const Id* offsets = mesh.FaceOffsets.data();
  const Id* corners = mesh.FaceVertices.data();
  Id current = NoId;
  RunningSums sums;
  Vec3 o = Vec3::Zero();
  if (mesh.Components.size() == 1 && offsets[mesh.NumberOfRealFaces] == 3 * mesh.NumberOfRealFaces)
  {
    // One component of triangles only (each face has at least 3 corners): the same sums
    // without reading the offsets and the components.
    o = origin[0];
    for (Id f = begin; f < end; ++f)
    {
      const Id* t = corners + 3 * f;
      AddTriangle<Extent, Area>(
        PointOf(mesh, t[0]), PointOf(mesh, t[1]), PointOf(mesh, t[2]), o, sums, block);
    }
    if (end > begin)
    {
      block.Sums[0] = sums;
    }
    return;
  }
  for (Id f = begin; f < end; ++f)
  {
    const Id c = mesh.FaceComponent[f];
    if (c != current)
    {
      if (current != NoId)
      {
        block.Sums[current] = sums;
      }
      current = c;
      sums = block.Sums[c];
      o = origin[c];
    }
    const Id first = offsets[f], last = offsets[f + 1];
    const Vec3 p0 = PointOf(mesh, corners[first]), p1 = PointOf(mesh, corners[first + 1]);
    if (last - first == 3)
    {
      AddTriangle<Extent, Area>(p0, p1, PointOf(mesh, corners[first + 2]), o, sums, block);
      continue;
    }
    if (Extent)
    {
      AddPolygonExtent(mesh, first, last, block);
    }
    Vec3 q = p1;
    for (Id h = first + 2; h < last; ++h)
    {
      const Vec3 r = PointOf(mesh, corners[h]);
      AddTriangle<false, Area>(p0, q, r, o, sums, block);
      q = r;
    }
  }
  if (current != NoId)
  {
    block.Sums[current] = sums;
  }
}

/** The blocks' sums added in block order (deterministic), their boxes and edges merged. */
VolumeBlock MergeBlocks(std::vector<VolumeBlock>& partial)
{
  VolumeBlock total = std::move(partial[0]);
  for (size_t k = 1; k < partial.size(); ++k)
  {
    for (size_t c = 0; c < total.Sums.size(); ++c)
    {
      total.Sums[c].Volume += partial[k].Sums[c].Volume;
      total.Sums[c].Area += partial[k].Sums[c].Area;
      total.Sums[c].Squares += partial[k].Sums[c].Squares;
    }
    total.Lo = total.Lo.cwiseMin(partial[k].Lo);
    total.Hi = total.Hi.cwiseMax(partial[k].Hi);
    total.Longest = std::max(total.Longest, partial[k].Longest);
  }
  return total;
}

} // namespace

std::vector<ComponentVolume> ComponentVolumes(
  const SurfaceMesh& mesh, MeshExtent* extent, const ParallelFor& pfor, bool area)
{
  const size_t nc = mesh.Components.size();
  std::vector<Vec3> origin(nc, Vec3::Zero());
  for (size_t c = 0; c < nc; ++c)
  {
    if (mesh.Components[c].FirstVertex != NoId)
    {
      origin[c] = PointOf(mesh, mesh.Components[c].FirstVertex);
    }
  }
  // Fixed blocks (not the threads' ranges), summed in order: deterministic sums. Many
  // components would make the per-block sums large: then one block.
  const Id faces = mesh.NumberOfRealFaces;
  constexpr Id BlockSize = 16384;
  const Id blocks = nc <= 64 ? std::max<Id>(1, (faces + BlockSize - 1) / BlockSize) : 1;
  std::vector<VolumeBlock> partial(blocks);
  const Id points = mesh.NumberOfPoints, pointBlock = (points + blocks - 1) / blocks;
  const auto sum = extent != nullptr
    ? (area ? &SumVolumes<true, true> : &SumVolumes<true, false>)
    : (area ? &SumVolumes<false, true> : &SumVolumes<false, false>);
  const auto body = [&](Id begin, Id end)
  {
    for (Id k = begin; k < end; ++k)
    {
      partial[k].Sums.assign(nc, RunningSums());
      const Id from = blocks == 1 ? 0 : k * BlockSize;
      const Id to = blocks == 1 ? faces : std::min(faces, from + BlockSize);
      sum(mesh, origin, from, to, partial[k]);
      if (extent)
      {
        AddPointBox(mesh, std::min(points, k * pointBlock), std::min(points, (k + 1) * pointBlock),
          partial[k]);
      }
    }
  };
  if (pfor && blocks > 1)
  {
    pfor(blocks, body);
  }
  else
  {
    body(0, blocks);
  }
  const VolumeBlock total = MergeBlocks(partial);
  if (extent)
  {
    extent->Lo = faces > 0 ? total.Lo : Vec3::Zero();
    extent->Hi = faces > 0 ? total.Hi : Vec3::Zero();
    extent->LongestEdge = std::sqrt(total.Longest);
  }
  std::vector<ComponentVolume> volumes(nc);
  for (size_t c = 0; c < nc; ++c)
  {
    volumes[c].SignedVolume = total.Sums[c].Volume;
    volumes[c].Area = total.Sums[c].Area;
    volumes[c].AreaBound = total.Sums[c].Squares * SquaresToArea;
  }
  return volumes;
}

FaceTriangles TriangulateFaces(const SurfaceMesh& mesh, const std::vector<unsigned char>& include)
{
  FaceTriangles t;
  for (Id f = 0; f < mesh.NumberOfRealFaces; ++f)
  {
    if (include[mesh.FaceComponent[f]])
    {
      AppendFaceTriangles(mesh, f, t);
    }
  }
  return t;
}

void TriangleGrid::Build(const SurfaceMesh& mesh, const FaceTriangles& triangles, double cellSize)
{
  const Id n = static_cast<Id>(triangles.Vertices.size());
  this->Lo.resize(n);
  this->Hi.resize(n);
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  double edgeSum = 0.0;
  for (Id t = 0; t < n; ++t)
  {
    const auto& tv = triangles.Vertices[t];
    const Vec3 a = PointOf(mesh, tv[0]), b = PointOf(mesh, tv[1]), c = PointOf(mesh, tv[2]);
    this->Lo[t] = a.cwiseMin(b).cwiseMin(c);
    this->Hi[t] = a.cwiseMax(b).cwiseMax(c);
    lo = lo.cwiseMin(this->Lo[t]);
    hi = hi.cwiseMax(this->Hi[t]);
    if (cellSize <= 0.0)
    {
      edgeSum += (b - a).norm() + (c - b).norm() + (a - c).norm();
    }
  }
  if (n == 0)
  {
    lo = hi = Vec3::Zero();
  }
  const Vec3 extent = (hi - lo).cwiseMax(Vec3::Constant(1e-300));
  double size = cellSize > 0.0 ? cellSize : (n > 0 ? 2.0 * edgeSum / (3.0 * n) : 1.0);
  size = std::max(size, extent.maxCoeff() * 1e-6);
  // At most about 4 cells per triangle (and never an overflow of the 32-bit cell index).
  const double limit = std::max(4.0 * n, 64.0);
  for (;;)
  {
    double cells = 1.0;
    for (int k = 0; k < 3; ++k)
    {
      cells *= std::floor(extent[k] / size) + 1.0;
    }
    if (cells <= limit)
    {
      break;
    }
    size *= std::max(1.01, std::cbrt(cells / limit));
  }
  this->Origin = lo;
  this->Size = size;
  for (int k = 0; k < 3; ++k)
  {
    this->Dims[k] = static_cast<Id>(std::floor(extent[k] / size)) + 1;
  }
  const Id cells = this->Dims[0] * this->Dims[1] * this->Dims[2];
  this->FirstCell.resize(n);
  this->CellStart.assign(static_cast<size_t>(cells) + 1, 0);
  std::vector<std::array<Id, 3>> lastCell(n);
  for (Id t = 0; t < n; ++t)
  {
    this->FirstCell[t] = this->CellOf(this->Lo[t]);
    lastCell[t] = this->CellOf(this->Hi[t]);
    for (Id k = this->FirstCell[t][2]; k <= lastCell[t][2]; ++k)
      for (Id j = this->FirstCell[t][1]; j <= lastCell[t][1]; ++j)
        for (Id i = this->FirstCell[t][0]; i <= lastCell[t][0]; ++i)
          ++this->CellStart[this->CellIndex(i, j, k) + 1];
  }
  for (Id c = 0; c < cells; ++c)
  {
    this->CellStart[c + 1] += this->CellStart[c];
  }
  this->CellTriangles.resize(this->CellStart[cells]);
  std::vector<Id> fill(this->CellStart.begin(), this->CellStart.end() - 1);
  for (Id t = 0; t < n; ++t)
  {
    for (Id k = this->FirstCell[t][2]; k <= lastCell[t][2]; ++k)
      for (Id j = this->FirstCell[t][1]; j <= lastCell[t][1]; ++j)
        for (Id i = this->FirstCell[t][0]; i <= lastCell[t][0]; ++i)
          this->CellTriangles[fill[this->CellIndex(i, j, k)]++] = t;
  }
}

void TriangleGrid::GatherCell(Id cell, std::vector<CellEntry>& entries) const
{
  const Id i = cell % this->Dims[0], j = (cell / this->Dims[0]) % this->Dims[1],
           k = cell / (this->Dims[0] * this->Dims[1]);
  entries.clear();
  for (Id s = this->CellStart[cell]; s < this->CellStart[cell + 1]; ++s)
  {
    const Id t = this->CellTriangles[s];
    const auto& f = this->FirstCell[t];
    entries.push_back({ this->Lo[t], this->Hi[t], t,
      (f[0] == i ? 1 : 0) | (f[1] == j ? 2 : 0) | (f[2] == k ? 4 : 0) });
  }
}

namespace
{

/** OrientedPlane(a, b, c) of every triangle (a, b, c) (points in that order). */
std::vector<OrientedPlane> TrianglePlanes(
  const SurfaceMesh& mesh, const FaceTriangles& triangles, const ParallelFor& For)
{
  std::vector<OrientedPlane> planes(triangles.Vertices.size());
  const auto body = [&](Id begin, Id end)
  {
    for (Id t = begin; t < end; ++t)
    {
      const auto& v = triangles.Vertices[t];
      planes[t] = OrientedPlane(PointOf(mesh, v[0]), PointOf(mesh, v[1]), PointOf(mesh, v[2]));
    }
  };
  if (For)
  {
    For(static_cast<Id>(planes.size()), body);
  }
  else
  {
    body(0, static_cast<Id>(planes.size()));
  }
  return planes;
}

} // namespace

std::vector<ComponentEmbedding> CheckEmbedding(const SurfaceMesh& mesh,
  const FaceTriangles& triangles, const TriangleGrid& grid, const std::vector<unsigned char>& check,
  bool findIntersections, const ParallelFor& For)
{
  const size_t nc = mesh.Components.size();
  std::vector<ComponentEmbedding> result(nc);
  const std::vector<ComponentVolume> volumes = ComponentVolumes(mesh, nullptr, For, false);
  for (size_t c = 0; c < nc; ++c)
  {
    result[c].Checked = check[c] != 0;
    result[c].Embedded = result[c].Checked;
    result[c].SignedVolume = volumes[c].SignedVolume;
  }
  if (!findIntersections)
  {
    return result;
  }
  const std::vector<OrientedPlane> planes = TrianglePlanes(mesh, triangles, For);
  // Per chunk of cells: counts and the least face pair per component; merged under a lock,
  // so the result is the same for any partition.
  std::mutex lock;
  const auto body = [&](Id begin, Id end)
  {
    std::vector<Id> count(nc, 0);
    std::vector<std::array<Id, 2>> first(nc, { NoId, NoId });
    grid.ForEachOverlappingPair(begin, end,
      [&](Id t1, Id t2)
      {
        const Id f1 = triangles.Face[t1], f2 = triangles.Face[t2];
        const Id c = mesh.FaceComponent[f1];
        if (f1 == f2 || c != mesh.FaceComponent[f2] || !check[c])
        {
          return;
        }
        const auto &i1 = triangles.Vertices[t1], &i2 = triangles.Vertices[t2];
        const std::array<Vec3, 3> p1{ PointOf(mesh, i1[0]), PointOf(mesh, i1[1]),
          PointOf(mesh, i1[2]) };
        const std::array<Vec3, 3> p2{ PointOf(mesh, i2[0]), PointOf(mesh, i2[1]),
          PointOf(mesh, i2[2]) };
        if (MeetImproperly(p1, planes[t1], p2, planes[t2], SharedIds(i1, i2)))
        {
          ++count[c];
          const std::array<Id, 2> pair{ std::min(f1, f2), std::max(f1, f2) };
          if (first[c][0] == NoId || pair < first[c])
          {
            first[c] = pair;
          }
        }
      });
    std::lock_guard<std::mutex> guard(lock);
    for (size_t c = 0; c < nc; ++c)
    {
      result[c].IntersectingPairs += count[c];
      if (first[c][0] != NoId &&
        (result[c].FirstIntersection[0] == NoId || first[c] < result[c].FirstIntersection))
      {
        result[c].FirstIntersection = first[c];
      }
    }
  };
  if (For)
  {
    For(grid.CellCount(), body);
  }
  else
  {
    body(0, grid.CellCount());
  }
  for (size_t c = 0; c < nc; ++c)
  {
    result[c].Embedded = result[c].Checked && result[c].IntersectingPairs == 0;
  }
  return result;
}

} // namespace curvaturecycles
