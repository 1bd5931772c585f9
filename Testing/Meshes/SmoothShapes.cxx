// SPDX-License-Identifier: BSD-3-Clause
// Smooth implicit shapes of the catalog: pretzels, knot tubes, tori, ellipsoid.
#include "ShapeLibrary.h"

#include <Eigen/Geometry>

#include <cmath>
#include <memory>

namespace curvaturecycles
{
namespace testing
{
namespace
{

const double Pi = std::acos(-1.0);

void SetBounds(ImplicitSurface& s, const Point3& lo, const Point3& hi)
{
  s.Lower = lo;
  s.Upper = hi;
}

// ---------------------------------------------------------------------------------------
// Smooth shapes

struct TorusSpec
{
  Point3 C;
  double R, r;
};

/** Tori in the xy-plane, each overlapping the next, smoothly united: a pretzel of genus
 * tori.size() when no two non-consecutive tori meet. */
ImplicitShape Pretzel(const std::vector<TorusSpec>& tori, double blend)
{
  ImplicitShape shape;
  shape.Surface.Value = [tori, blend](const Point3& p)
  {
    double f = SdTorusZ(p, tori[0].C, tori[0].R, tori[0].r);
    for (size_t i = 1; i < tori.size(); ++i)
    {
      f = SmoothMin(f, SdTorusZ(p, tori[i].C, tori[i].R, tori[i].r), blend);
    }
    return f;
  };
  Point3 lo = Point3::Constant(1e300), hi = Point3::Constant(-1e300);
  for (const TorusSpec& t : tori)
  {
    const Point3 e(t.R + t.r, t.R + t.r, t.r);
    lo = lo.cwiseMin(t.C - e);
    hi = hi.cwiseMax(t.C + e);
  }
  SetBounds(shape.Surface, lo, hi);
  // SmoothMin lowers f by at most blend / 4: the union reaches that far beyond the tori.
  shape.Surface.Margin = 0.25 * blend;
  shape.Genus = { static_cast<int>(tori.size()) };
  double thinnest = tori[0].r;
  for (const TorusSpec& t : tori)
  {
    thinnest = std::min(thinnest, t.r);
  }
  shape.Surface.FeatureSize = thinnest;
  return shape;
}

ReferenceCurve Meridian(const std::vector<double>& core, double radius)
{
  const size_t n = core.size() / 3;
  auto at = [&](size_t i) { return Point3(core[3 * i], core[3 * i + 1], core[3 * i + 2]); };
  const Point3 c = at(0);
  const Point3 t = (at(1) - at(n - 1)).normalized();
  Point3 u = t.cross(Point3(0, 0, 1));
  if (u.norm() < 1e-3)
  {
    u = t.cross(Point3(1, 0, 0));
  }
  u.normalize();
  const Point3 w = t.cross(u);
  ReferenceCurve m{ "meridian", {} };
  for (int i = 0; i < 64; ++i)
  {
    const double s = 2 * Pi * i / 64;
    const Point3 p = c + radius * (std::cos(s) * u + std::sin(s) * w);
    m.Points.insert(m.Points.end(), { p.x(), p.y(), p.z() });
  }
  return m;
}

/** Tubes of radius `radius` around closed curves (knots, links). */
ImplicitShape KnotTubes(const std::vector<std::vector<double>>& cores, double radius)
{
  ImplicitShape shape;
  auto distance = std::make_shared<PolylineDistance>(cores, 1.5 * radius);
  shape.Surface.Value = [distance, radius](const Point3& p) { return (*distance)(p)-radius; };
  Point3 lo = Point3::Constant(1e300), hi = Point3::Constant(-1e300);
  for (const auto& c : cores)
  {
    for (size_t i = 0; i < c.size() / 3; ++i)
    {
      const Point3 p(c[3 * i], c[3 * i + 1], c[3 * i + 2]);
      lo = lo.cwiseMin(p - Point3::Constant(radius));
      hi = hi.cwiseMax(p + Point3::Constant(radius));
    }
    shape.Curves.push_back({ "core", c });
    shape.Curves.push_back(Meridian(c, 2 * radius));
    shape.Genus.push_back(1);
  }
  SetBounds(shape.Surface, lo, hi);
  shape.TubeRadius = radius;
  shape.Surface.FeatureSize = radius;
  return shape;
}

} // namespace

ImplicitShape Pretzel2()
{
  return Pretzel({ { Point3(-1.05, 0, 0), 1.0, 0.4 }, { Point3(1.05, 0, 0), 1.0, 0.4 } }, 0.25);
}

ImplicitShape Pretzel3()
{
  return Pretzel({ { Point3(-2.1, 0, 0), 1.0, 0.4 }, { Point3(0, 0, 0), 1.0, 0.4 },
                   { Point3(2.1, 0, 0), 1.0, 0.4 } },
    0.25);
}

/** Held out: rings of different sizes. */
ImplicitShape Pretzel2Uneven()
{
  return Pretzel({ { Point3(-1.1, 0, 0), 1.1, 0.42 }, { Point3(0.9, 0, 0), 0.8, 0.33 } }, 0.2);
}

/** Held out: three rings along a bent chain (the first and last do not meet). */
ImplicitShape Pretzel3Bent()
{
  const double d = 2.1;
  return Pretzel({ { Point3(0, 0, 0), 1.0, 0.38 }, { Point3(d, 0, 0), 1.0, 0.38 },
                   { Point3(d + d * std::cos(Pi / 3), d * std::sin(Pi / 3), 0), 1.0, 0.38 } },
    0.25);
}

ImplicitShape Trefoil()
{
  return KnotTubes({ TorusKnotCurve(2, 3, 2.0, 1.0, 0.0, 240) }, 0.35);
}

/** Held out: two trefoils on one torus, the second turned by pi/3 about z (the curves
 * 3 phi - 2 theta = 0 and = pi: disjoint and linked, at least 0.87 apart). */
ImplicitShape TwoTrefoils()
{
  return KnotTubes(
    { TorusKnotCurve(2, 3, 2.0, 1.0, 0.0, 240), TorusKnotCurve(2, 3, 2.0, 1.0, Pi / 3, 240) },
    0.25);
}

/** Torus (R = 2, r = 0.7) with 8 Gaussian bumps at fixed spots of its surface. */
ImplicitShape TorusBumps()
{
  ImplicitShape shape;
  const double R = 2.0, r = 0.7, height = 0.25, sigma = 0.35;
  std::vector<Point3> bumps;
  const double spots[8][2] = { { 0.1, 0.3 }, { 0.9, 2.0 }, { 1.7, 4.1 }, { 2.5, 1.1 }, { 3.4, 3.0 },
    { 4.2, 5.3 }, { 5.0, 0.6 }, { 5.8, 2.6 } };
  for (const auto& s : spots)
  {
    bumps.emplace_back((R + r * std::cos(s[1])) * std::cos(s[0]),
      (R + r * std::cos(s[1])) * std::sin(s[0]), r * std::sin(s[1]));
  }
  shape.Surface.Value = [=](const Point3& p)
  {
    double f = SdTorusZ(p, Point3::Zero(), R, r);
    for (const Point3& b : bumps)
    {
      f -= height * std::exp(-(p - b).squaredNorm() / (sigma * sigma));
    }
    return f;
  };
  // |grad| of one bump is at most height sqrt(2/e) / sigma; bumps are far apart.
  shape.Surface.Lipschitz = 1.0 + 1.5 * height * std::sqrt(2.0 / std::exp(1.0)) / sigma;
  const double e = R + r + height;
  SetBounds(shape.Surface, Point3(-e, -e, -r - height), Point3(e, e, r + height));
  shape.Genus = { 1 };
  shape.Surface.FeatureSize = sigma;
  return shape;
}

/** Ellipsoid with axes a > b > c; its 4 umbilics (x, 0, z) are marked. */
ImplicitShape Ellipsoid(double a, double b, double c)
{
  ImplicitShape shape;
  const Point3 axes(a, b, c);
  // |p / axes| - 1 has |grad| <= 1 / c; scaled by c it is 1-Lipschitz.
  shape.Surface.Value = [axes, c](const Point3& p)
  { return c * (p.cwiseQuotient(axes).norm() - 1.0); };
  SetBounds(shape.Surface, -axes, axes);
  shape.Genus = { 0 };
  const double x = a * std::sqrt((a * a - b * b) / (a * a - c * c));
  const double z = c * std::sqrt((b * b - c * c) / (a * a - c * c));
  for (int sx : { -1, 1 })
  {
    for (int sz : { -1, 1 })
    {
      shape.MarkedPoints.insert(shape.MarkedPoints.end(), { sx * x, 0.0, sz * z });
    }
  }
  return shape;
}

/**
 * A large torus (R = 1.5, r = 0.6) carrying a tiny handle and a tiny tunnel: genus 3, whose
 * two shortest non-trivial loops are the tiny features (issue 13's removal test).
 *  - The handle is an arch: a small torus (ring radius 0.3, tube 0.12) standing on top of
 *    the tube at (1.5, 0, 0.6), half sunk into it. Its meridian (length 2 pi 0.12 = 0.75)
 *    is a handle loop.
 *  - The tunnel is a hole of radius 0.12 drilled vertically through the tube at
 *    (-1.5, 0, 0). Its rim (length 2 pi 0.12 = 0.75) is a tunnel loop.
 * The big torus's own loops are 3.8 (meridian) and 5.7 (inner longitude) long. Tiny means
 * The grid is 0.063 (1.9 cells per tiny radius), then the mesh is coarsened to the default
 * 30k faces: about 13 edges around each tiny loop. Tiny is a choice of cost: half of it
 * quadruples the marching work.
 */
ImplicitShape TorusTinyFeatures()
{
  ImplicitShape shape;
  const double R = 1.5, r = 0.6, archR = 0.3, tiny = 0.12;
  const Point3 archCentre(R, 0, r);
  shape.Surface.Value = [=](const Point3& p)
  {
    const double torus = SdTorusZ(p, Point3::Zero(), R, r);
    // The arch's ring lies in the yz-plane: a torus about the x axis.
    const Point3 q = p - archCentre;
    const double arch = Norm2(Norm2(q.y(), q.z()) - archR, q.x()) - tiny;
    const double hole = SdCylinder(p, Point3(-R, 0, 0), 2, tiny, 2.0);
    return std::max(std::min(torus, arch), -hole);
  };
  SetBounds(shape.Surface, Point3(-R - r, -R - r, -r), Point3(R + r, R + r, r + archR + tiny));
  shape.Genus = { 3 };
  ReferenceCurve core{ "handle-core", {} }, meridian{ "handle-meridian", {} };
  for (int i = 0; i < 64; ++i)
  {
    const double s = 2 * Pi * i / 64;
    const Point3 c = archCentre + archR * Point3(0, std::cos(s), std::sin(s));
    core.Points.insert(core.Points.end(), { c.x(), c.y(), c.z() });
    // Around the arch's bar at its apex (R, 0, r + archR), in the xz-plane.
    const Point3 m =
      archCentre + Point3(0, 0, archR) + 2 * tiny * Point3(std::cos(s), 0, std::sin(s));
    meridian.Points.insert(meridian.Points.end(), { m.x(), m.y(), m.z() });
  }
  // Through the drilled hole and back around the outside of the tube.
  ReferenceCurve axis{ "tunnel-axis",
    { -R, 0, 1.5, -R, 0, -1.5, -R - r - 1, 0, -1.5, -R - r - 1, 0, 1.5 } };
  shape.Curves = { core, meridian, axis };
  shape.TubeRadius = tiny;
  shape.Surface.FeatureSize = 0.09; // grid 0.063: 1.9 cells per tiny radius
  return shape;
}

/**
 * The large torus of TorusTinyFeatures (R = 1.5, r = 0.6) with two small handles and two
 * small tunnels of different sizes, for removal at several sizes (issue 13): arches of tube
 * radius 0.10 and 0.14 (meridians 0.63 and 0.88, handle loops; each also opens a tunnel
 * under it) on top of the tube at angles 0 and pi, and holes of radius 0.10 and 0.14 (rims
 * 0.63 and 0.88, tunnel loops) drilled vertically through it at pi / 2 and 3 pi / 2.
 * Genus 5. The grid resolves the thinnest feature as TorusTinyFeatures does its own.
 */
ImplicitShape TorusSmallFeatures()
{
  ImplicitShape shape;
  const double R = 1.5, r = 0.6, archR = 0.3;
  const double arches[2][2] = { { 0.0, 0.10 }, { Pi, 0.14 } }; // angle, tube radius
  const double holes[2][2] = { { 0.5 * Pi, 0.10 }, { 1.5 * Pi, 0.14 } };
  shape.Surface.Value = [=](const Point3& p)
  {
    double solid = SdTorusZ(p, Point3::Zero(), R, r);
    for (const auto& a : arches)
    {
      // Rotated to angle 0, the arch's ring lies in the yz-plane about (R, 0, r).
      const double c = std::cos(a[0]), s = std::sin(a[0]);
      const Point3 q =
        Point3(c * p.x() + s * p.y(), -s * p.x() + c * p.y(), p.z()) - Point3(R, 0, r);
      solid = std::min(solid, Norm2(Norm2(q.y(), q.z()) - archR, q.x()) - a[1]);
    }
    for (const auto& h : holes)
    {
      const Point3 axis(R * std::cos(h[0]), R * std::sin(h[0]), 0);
      solid = std::max(solid, -SdCylinder(p, axis, 2, h[1], 2.0));
    }
    return solid;
  };
  SetBounds(shape.Surface, Point3(-R - r, -R - r, -r), Point3(R + r, R + r, r + archR + 0.14));
  shape.Genus = { 5 };
  shape.Surface.FeatureSize = 0.075; // 0.75 x the thinnest radius, as TorusTinyFeatures
  return shape;
}

/** A torus (R = 1.8, r = 0.6) inside a sphere (radius 3): the solid is the ball minus the
 * solid torus, so the sphere's normals point out and the torus's point into its tube.
 * Two components, the sphere first. */
/**
 * A mug: a round-edged cup (outer radius 1, height 2, wall 0.2 thick, bottom 0.2) with a
 * handle, a torus tube (centre line a circle of radius 0.6 around (1, 0, 1) in the xz-plane,
 * tube radius 0.14) cut at x = 0.9 inside the wall; smooth fillets. Genus 1: the handle
 * loop goes around the handle's cross-section (it bounds a disk in the ceramic), the tunnel
 * loop through the hole between handle and cup. Curves: "core", the handle's centre line
 * closed by a chord through the wall (x = 0.92, inside the solid); "meridian", a circle of
 * radius 0.3 around the handle's outermost cross-section (outside the solid).
 */
ImplicitShape Mug()
{
  ImplicitShape shape;
  constexpr double R = 0.6, r = 0.14, cx = 1.0, cz = 1.0;
  shape.Surface.Value = [](const Point3& p)
  {
    // The cup is bent (z - 0.06 (x^2 + y^2)): no flat bottom or rim, which the relaxation
    // of a smooth shape would fold.
    const double rounding = 0.1;
    const Point3 w(p.x(), p.y(), p.z() - 0.06 * (p.x() * p.x() + p.y() * p.y()));
    const double outer =
      SdCylinder(w, Point3(0, 0, 1), 2, 1.0 - rounding, 1.0 - rounding) - rounding;
    const double cavity =
      SdCylinder(w, Point3(0, 0, 1.35), 2, 0.8 - rounding, 1.15 - rounding) - rounding;
    const double cup = SmoothMax(outer, -cavity, 0.08);
    const Point3 q(p.x() - cx, p.z() - cz, p.y()); // the handle's plane xz as the torus' xy
    const double handle = std::max(SdTorusZ(q, Point3::Zero(), R, r), 0.9 - p.x());
    return SmoothMin(cup, handle, 0.06);
  };
  // The bend's Jacobian has norm below 1.15 on the box.
  shape.Surface.Lipschitz = 1.15;
  SetBounds(shape.Surface, Point3(-1.05, -1.05, -0.05), Point3(cx + R + r + 0.05, 1.05, 2.2));
  shape.Genus = { 1 };
  shape.Surface.FeatureSize = r;
  std::vector<double> core, meridian;
  const double end = std::acos((0.92 - cx) / R);
  const int samples = 96;
  for (int i = 0; i <= samples; ++i)
  {
    const double t = -end + 2.0 * end * i / samples;
    core.insert(core.end(), { cx + R * std::cos(t), 0.0, cz + R * std::sin(t) });
  }
  for (int i = 1; i < 16; ++i) // the chord back through the wall
  {
    const double z = cz + R * std::sin(end) * (1.0 - 2.0 * i / 16.0);
    core.insert(core.end(), { 0.92, 0.0, z });
  }
  for (int i = 0; i < 64; ++i)
  {
    const double t = 2.0 * Pi * i / 64;
    meridian.insert(meridian.end(), { cx + R + 0.3 * std::cos(t), 0.3 * std::sin(t), cz });
  }
  shape.Curves.push_back({ "core", core });
  shape.Curves.push_back({ "meridian", meridian });
  return shape;
}

ImplicitShape TorusInSphere()
{
  ImplicitShape shape;
  shape.Surface.Value = [](const Point3& p)
  { return std::max(SdSphere(p, Point3::Zero(), 3.0), -SdTorusZ(p, Point3::Zero(), 1.8, 0.6)); };
  SetBounds(shape.Surface, Point3::Constant(-3.0), Point3::Constant(3.0));
  shape.Genus = { 0, 1 };
  shape.Surface.FeatureSize = 0.6;
  return shape;
}

} // namespace testing
} // namespace curvaturecycles
