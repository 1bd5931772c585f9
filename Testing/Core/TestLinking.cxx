// SPDX-License-Identifier: BSD-3-Clause
// Geometry of the handle / tunnel labels (Embedding.h, Linking.h): the closed-form Gauss
// integral of two segments against quadrature, polygon linking numbers against projection
// crossings, shortening keeps them; the grid's self-intersection search against brute
// force, refusals of self-intersecting surfaces, orientation by signed volume; push-offs on
// the right side (ray parity), their clearances against exact distances.
#include "Embedding.h"
#include "HandleTunnel.h"
#include "Intersection.h"
#include "Linking.h"
#include "LoopTestMeshes.h"
#include "TestChecker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>

using namespace curvaturecycles;
using namespace curvaturecycles::testing;

namespace
{

const double Pi = std::acos(-1.0);

/** (1 / 4 pi) * integral of (A - B) . (A' x B') / |A - B|^3 by Gauss-Legendre, 24 x 24. */
double QuadratureLinking(const Vec3& p1, const Vec3& p2, const Vec3& p3, const Vec3& p4)
{
  static const double x[12] = { 0.0640568928626056, 0.1911188674736163, 0.3150426796961634,
    0.4337935076260451, 0.5454214713888396, 0.6480936519369755, 0.7401241915785544,
    0.8200019859739029, 0.8864155270044011, 0.9382745520027328, 0.9747285559713095,
    0.9951872199970213 };
  static const double w[12] = { 0.1279381953467522, 0.1258374563468283, 0.1216704729278034,
    0.1155056680537256, 0.1074442701159656, 0.0976186521041139, 0.0861901615319533,
    0.0733464814110803, 0.0592985849154368, 0.0442774388174198, 0.0285313886289337,
    0.0123412297999872 };
  const Vec3 da = p2 - p1, db = p4 - p3;
  double sum = 0.0;
  for (int i = 0; i < 24; ++i)
  {
    const double s = 0.5 + 0.5 * (i < 12 ? -x[11 - i] : x[i - 12]);
    const double ws = 0.5 * (i < 12 ? w[11 - i] : w[i - 12]);
    for (int j = 0; j < 24; ++j)
    {
      const double t = 0.5 + 0.5 * (j < 12 ? -x[11 - j] : x[j - 12]);
      const double wt = 0.5 * (j < 12 ? w[11 - j] : w[j - 12]);
      const Vec3 r = (p1 + s * da) - (p3 + t * db);
      sum += ws * wt * r.dot(da.cross(db)) / std::pow(r.norm(), 3);
    }
  }
  return sum / (4 * Pi);
}

void TestSegmentFormula(Checker& check)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 300; ++trial)
  {
    const Vec3 p1(u(rng), u(rng), u(rng)), p2 = p1 + 0.6 * Vec3(u(rng), u(rng), u(rng));
    const Vec3 shift = 2.0 * Vec3(u(rng), u(rng), u(rng)).normalized();
    const Vec3 p3 = p1 + shift + 0.6 * Vec3(u(rng), u(rng), u(rng));
    const Vec3 p4 = p3 + 0.6 * Vec3(u(rng), u(rng), u(rng));
    worst = std::max(
      worst, std::abs(SegmentPairLinking(p1, p2, p3, p4) - QuadratureLinking(p1, p2, p3, p4)));
  }
  check(worst < 1e-9,
    "segment Gauss integral in closed form equals quadrature (worst " + std::to_string(worst) +
      ")");
  // Antisymmetric under swapping the segments, zero for coplanar ones.
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0.3, 1, 0.4), d(0.5, -0.2, 1.3);
  check(std::abs(SegmentPairLinking(a, b, c, d) - SegmentPairLinking(c, d, a, b)) < 1e-15,
    "segment linking is symmetric under exchanging the segments");
  check(std::abs(SegmentPairLinking(a, b, c, d) + SegmentPairLinking(b, a, c, d)) < 1e-15,
    "segment linking changes sign with the orientation of a segment");
  check(std::abs(SegmentPairLinking(a, b, Vec3(0, 1, 0), Vec3(2, 3, 0))) < 1e-15,
    "coplanar segments do not link");
}

/** A helix winding q times around the circle of radius R in the xy plane. */
Polygon3 Helix(double R, double r, int q, int n)
{
  return SampleCurve(
    [&](double t)
    {
      return Vec3((R + r * std::cos(q * t)) * std::cos(t), (R + r * std::cos(q * t)) * std::sin(t),
        r * std::sin(q * t));
    },
    n);
}

/** A closed random walk of n steps near centre c. */
Polygon3 RandomPolygon(std::mt19937& rng, const Vec3& c, int n, double step)
{
  std::normal_distribution<double> g;
  Polygon3 p{ c };
  for (int i = 1; i < n; ++i)
  {
    p.push_back(p.back() + step * Vec3(g(rng), g(rng), g(rng)));
  }
  // Close it: pull the walk back linearly.
  const Vec3 gap = p.back() - p.front();
  for (int i = 0; i < n; ++i)
  {
    p[i] -= gap * (static_cast<double>(i) / n);
  }
  return p;
}

void TestPolygonLinking(Checker& check)
{
  const Polygon3 circle = Circle(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 2.0, 60);
  for (int q = -4; q <= 4; ++q)
  {
    const Polygon3 helix = Helix(2.0, 0.5, q, 300);
    const double lk = PolygonLinking(circle, helix);
    const int crossing = CrossingLinkingNumber(circle, helix);
    check(std::abs(lk - std::round(lk)) < 1e-9 && static_cast<int>(std::round(lk)) == crossing &&
        std::abs(crossing) == std::abs(q),
      "helix winding " + std::to_string(q) + " times links the circle: Gauss " +
        std::to_string(lk) + ", crossings " + std::to_string(crossing));
    // Shortening either curve against the other keeps the number and drops vertices.
    const auto shortCircle = ShortenAgainst({ circle }, { helix }, 1e-6)[0];
    const auto shortHelix = ShortenAgainst({ helix }, { shortCircle }, 1e-6)[0];
    const double lk2 = PolygonLinking(shortCircle, shortHelix);
    check(std::abs(lk2 - lk) < 1e-9, "shortening keeps the linking number of the helix");
    check(shortHelix.size() < helix.size() && shortCircle.size() <= circle.size(),
      "shortening drops vertices");
  }
  // Random polygons: Gauss sums are integers and equal the crossing count.
  std::mt19937 rng(11);
  int disagreements = 0, linked = 0;
  for (int trial = 0; trial < 60; ++trial)
  {
    const Polygon3 a = RandomPolygon(rng, Vec3::Zero(), 40, 0.3);
    const Polygon3 b = RandomPolygon(rng, Vec3(0.3, 0.1, 0.0), 50, 0.3);
    const double lk = PolygonLinking(a, b);
    const int crossing = CrossingLinkingNumber(a, b, trial + 1);
    disagreements += std::abs(lk - crossing) > 1e-6;
    linked += crossing != 0;
    const auto sa = ShortenAgainst({ a }, { b }, 1e-9)[0];
    const auto sb = ShortenAgainst({ b }, { sa }, 1e-9)[0];
    disagreements += std::abs(PolygonLinking(sa, sb) - crossing) > 1e-6;
  }
  check(disagreements == 0,
    "random polygons: Gauss sum = crossing count, also after shortening (" +
      std::to_string(disagreements) + " disagreements)");
  check(linked > 5, "random polygon pairs include linked ones (" + std::to_string(linked) + ")");
  // Far apart, two circles shrink to triangles.
  const Polygon3 far = Circle(Vec3(10, 0, 0), Vec3::UnitX(), Vec3::UnitY(), 1.0, 50);
  const auto s = ShortenAgainst({ circle }, { far }, 1e-6)[0];
  check(s.size() == 3, "a circle far from another shrinks to a triangle");
}

/** Is `part` what is left of `whole` after removing vertices (in cyclic order)? */
bool IsCyclicSubsequence(const Polygon3& part, const Polygon3& whole)
{
  for (size_t start = 0; start < whole.size(); ++start)
  {
    if (whole[start] != part[0])
    {
      continue;
    }
    size_t next = 1;
    for (size_t k = 1; k < whole.size() && next < part.size(); ++k)
    {
      next += whole[(start + k) % whole.size()] == part[next];
    }
    if (next == part.size())
    {
      return true;
    }
  }
  return false;
}

/**
 * The shortening's long runs (many more fan triangles than one block holds) on curves that
 * run side by side, as push-offs do: a (p, q) torus knot pushed off the torus by +-delta
 * along its normal. The two push-offs link p q times (the surface framing of a torus
 * knot). Oracles: that number, and the Gauss sum over every segment pair of the unshortened
 * curves. The shortened curves must be the originals with vertices removed, and much
 * shorter.
 */
void TestShorteningSideBySide(Checker& check)
{
  const double delta = 0.01;
  for (const auto& [p, q] : { std::pair<int, int>{ 2, 3 }, { 3, 2 }, { 1, 5 } })
  {
    const int n = 1200;
    Polygon3 inner, outer;
    for (int k = 0; k < n; ++k)
    {
      const double t = 2.0 * std::acos(-1.0) * k / n;
      const double theta = p * t, phi = q * t;
      const Vec3 normal(
        std::cos(phi) * std::cos(theta), std::cos(phi) * std::sin(theta), std::sin(phi));
      const Vec3 point = Vec3(2.0 * std::cos(theta), 2.0 * std::sin(theta), 0.0) + 0.7 * normal;
      inner.push_back(point - delta * normal);
      outer.push_back(point + delta * normal);
    }
    const std::string name = "torus knot (" + std::to_string(p) + ", " + std::to_string(q) + ")";
    const double full = PolygonLinking(inner, outer);
    const LinkingNumbers ln = ComputeLinkingNumbers({ inner }, { outer }, 0.25 * delta, {});
    check(ln.Valid && std::abs(full - std::round(full)) < 1e-6 &&
        ln.Matrix[0] == static_cast<int>(std::round(full)) && std::abs(ln.Matrix[0]) == p * q,
      name + ": its push-offs link p q times, shortened (" + std::to_string(ln.Matrix[0]) +
        ") as unshortened (" + std::to_string(full) + ")");
    check(ln.SegmentPairs < static_cast<Id>(n) * n / 100,
      name + ": shortening leaves few Gauss terms (" + std::to_string(ln.SegmentPairs) + ")");
    const auto a = ShortenAgainst({ inner }, { outer }, 0.25 * delta)[0];
    const auto b = ShortenAgainst({ outer }, { a }, 0.25 * delta)[0];
    check(a.size() >= 3 && b.size() >= 3 && IsCyclicSubsequence(a, inner) &&
        IsCyclicSubsequence(b, outer),
      name + ": the shortened curves are the originals with vertices removed");
  }
}

/**
 * Refusal, not rounding: a curve through a vertex of the other has no linking number (the
 * Gauss sum is a half-integer), so ComputeLinkingNumbers must refuse it at the default
 * tolerance 0.1; the same curve moved off the circle, to either side, gets 1 or 0.
 */
void TestRoundingRefusal(Checker& check)
{
  const Polygon3 circle = Circle(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 1.0, 64);
  // A rectangle in the half-plane through the circle's first vertex p and the axis, its
  // near side at s p.
  const Vec3 p = circle[0], z = Vec3::UnitZ();
  const auto rectangle = [&](double s) {
    return Polygon3{ s * p - z, s * p + z, 3.0 * p + z, 3.0 * p - z };
  };
  const LinkingOptions options;
  const LinkingNumbers through =
    ComputeLinkingNumbers({ circle }, { rectangle(1.0) }, 1e-6, options);
  check(!through.Valid && std::abs(through.MaximumRoundingError - 0.5) < 0.05,
    "a curve through the other is refused (rounding error " +
      std::to_string(through.MaximumRoundingError) + ")");
  const LinkingNumbers inside =
    ComputeLinkingNumbers({ circle }, { rectangle(0.9) }, 1e-6, options);
  const LinkingNumbers outside =
    ComputeLinkingNumbers({ circle }, { rectangle(1.1) }, 1e-6, options);
  check(inside.Valid && std::abs(inside.Matrix[0]) == 1 && outside.Valid && outside.Matrix[0] == 0,
    "moved off the circle: linking number 1 inside, 0 outside");
}

/** Brute force: every pair of triangles of the mesh. */
Id BruteForceIntersections(const SurfaceMesh& m)
{
  std::vector<unsigned char> all(m.Components.size(), 1);
  const FaceTriangles t = TriangulateFaces(m, all);
  Id count = 0;
  for (size_t i = 0; i < t.Vertices.size(); ++i)
  {
    for (size_t j = i + 1; j < t.Vertices.size(); ++j)
    {
      if (t.Face[i] == t.Face[j] || m.FaceComponent[t.Face[i]] != m.FaceComponent[t.Face[j]])
      {
        continue;
      }
      const std::array<Vec3, 3> a{ PointOf(m, t.Vertices[i][0]), PointOf(m, t.Vertices[i][1]),
        PointOf(m, t.Vertices[i][2]) };
      const std::array<Vec3, 3> b{ PointOf(m, t.Vertices[j][0]), PointOf(m, t.Vertices[j][1]),
        PointOf(m, t.Vertices[j][2]) };
      count += TrianglesMeetImproperly(a, t.Vertices[i], b, t.Vertices[j]);
    }
  }
  return count;
}

void TestGridAgainstBruteForce(Checker& check)
{
  for (const PolygonSoup& soup : { Torus(16, 10, true, 0.5, 0.8), Torus(12, 8, false, 1.0, 0.9),
         GenusPlate(2, true), Torus(16, 10, true) })
  {
    const SurfaceMesh m = BuildSurfaceMesh(soup);
    std::vector<unsigned char> all(m.Components.size(), 1);
    const FaceTriangles t = TriangulateFaces(m, all);
    TriangleGrid grid;
    grid.Build(m, t);
    const auto e = CheckEmbedding(m, t, grid, all, true);
    const Id brute = BruteForceIntersections(m);
    check(e[0].IntersectingPairs == brute,
      "grid pair search finds the brute-force count (" + std::to_string(e[0].IntersectingPairs) +
        " vs " + std::to_string(brute) + ")");
  }
}

void TestEmbeddingChecks(Checker& check)
{
  // Self-intersecting: a spindle torus (tube radius larger than the major radius).
  {
    const SurfaceMesh m = BuildSurfaceMesh(Torus(16, 10, true, 0.5, 0.8));
    const LinkingContext ctx(m, LinkingOptions());
    check(!ctx.Embedding(0).Embedded && ctx.Embedding(0).IntersectingPairs > 0,
      "spindle torus: self-intersections found");
    check(!ctx.Classifiable(0) && ctx.Problem(0).find("intersects itself") != std::string::npos,
      "spindle torus refused: " + ctx.Problem(0));
  }
  // One vertex of a torus pushed through the opposite wall of the tube.
  {
    PolygonSoup t = Torus(16, 10, true);
    const Id v = 4 * 10 + 0; // outer equator at i = 4
    for (int k = 0; k < 3; ++k)
    {
      t.Points[3 * v + k] *= 0.4; // towards the axis, through the inner wall
    }
    const SurfaceMesh m = BuildSurfaceMesh(t);
    const LinkingContext ctx(m, LinkingOptions());
    check(!ctx.Embedding(0).Embedded, "a vertex pushed through the tube is found");
    LinkingOptions trusting;
    trusting.CheckEmbedding = false;
    const LinkingContext trust(m, trusting);
    check(trust.Classifiable(0), "with CheckEmbedding off the input is trusted");
  }
  // Nothing found on the valid test surfaces; orientation from the signed volume.
  for (const SpaceSurface& s :
    { TorusWithCurves(16, 10), PlateWithCurves(3), TrefoilWithCurves(120, 8, 0.35) })
  {
    for (bool reversed : { false, true })
    {
      const SurfaceMesh m = BuildSurfaceMesh(reversed ? Reversed(s.Soup) : s.Soup);
      const LinkingContext ctx(m, LinkingOptions());
      check(ctx.Embedding(0).Embedded && ctx.Embedding(0).IntersectingPairs == 0,
        s.Name + " is embedded (" + std::to_string(ctx.Embedding(0).IntersectingPairs) + " pairs)");
      const double volume = ComponentVolumes(m)[0].SignedVolume;
      check(ctx.OutwardSign(0) == (volume > 0 ? 1 : -1) && std::abs(volume) > 1.0,
        s.Name + ": the signed volume orients the component");
    }
  }
}

/**
 * ComponentVolumes sums fixed blocks of faces: the same numbers whatever order a parallel
 * loop runs the blocks in, and the values of a plain sum over the faces (volume by the
 * divergence theorem from the origin, area, box, longest edge) written here.
 */
void TestVolumeBlocks(Checker& check)
{
  const SpaceSurface s = TrefoilWithCurves(1200, 16, 0.35); // 38,400 faces: three blocks
  const SurfaceMesh m = BuildSurfaceMesh(s.Soup);
  check(m.NumberOfRealFaces > 2 * 16384, "the volume test mesh spans more than two blocks");
  MeshExtent serialExtent, blockExtent;
  const std::vector<ComponentVolume> serial = ComponentVolumes(m, &serialExtent);
  const auto backwards = [](Id n, const std::function<void(Id, Id)>& body)
  {
    for (Id k = n - 1; k >= 0; --k)
    {
      body(k, k + 1);
    }
  };
  const std::vector<ComponentVolume> blocks = ComponentVolumes(m, &blockExtent, backwards);
  check(serial.size() == 1 && blocks.size() == 1 &&
      serial[0].SignedVolume == blocks[0].SignedVolume && serial[0].Area == blocks[0].Area &&
      serialExtent.Lo == blockExtent.Lo && serialExtent.Hi == blockExtent.Hi &&
      serialExtent.LongestEdge == blockExtent.LongestEdge,
    "ComponentVolumes: the same sums for blocks run in any order");
  double volume = 0.0, area = 0.0, longest = 0.0;
  Vec3 lo = Vec3::Constant(1e300), hi = -lo;
  for (Id f = 0; f < s.Soup.NumberOfFaces(); ++f)
  {
    std::vector<Vec3> p;
    for (Id k = s.Soup.Offsets[f]; k < s.Soup.Offsets[f + 1]; ++k)
    {
      const double* x = &s.Soup.Points[3 * static_cast<size_t>(s.Soup.Connectivity[k])];
      p.emplace_back(x[0], x[1], x[2]);
      lo = lo.cwiseMin(p.back());
      hi = hi.cwiseMax(p.back());
    }
    for (size_t k = 0; k < p.size(); ++k)
    {
      longest = std::max(longest, (p[(k + 1) % p.size()] - p[k]).norm());
    }
    for (size_t k = 1; k + 1 < p.size(); ++k)
    {
      volume += p[0].dot(p[k].cross(p[k + 1])) / 6.0;
      area += 0.5 * (p[k] - p[0]).cross(p[k + 1] - p[0]).norm();
    }
  }
  // The mesh may orient the faces against the input: compare the magnitude.
  check(std::abs(std::abs(blocks[0].SignedVolume) - std::abs(volume)) <= 1e-9 * std::abs(volume) &&
      std::abs(blocks[0].Area - area) <= 1e-9 * area && (blockExtent.Lo - lo).norm() == 0.0 &&
      (blockExtent.Hi - hi).norm() == 0.0 &&
      std::abs(blockExtent.LongestEdge - longest) <= 1e-12 * longest,
    "ComponentVolumes: volume, area, box and longest edge as a plain sum over the faces gives");
}

/**
 * Faces of three components (triangles and quads) in shuffled order, so that one block of
 * ComponentVolumes meets each component many times: per component, the volume and area
 * of a plain sum over the mesh's faces, an area bound at least the area.
 */
void TestVolumeInterleaved(Checker& check)
{
  PolygonSoup parts =
    Concatenate({ Torus(24, 12, true), UvSphere(4.0, 16, 20), Torus(12, 8, false, 2.0, 0.5) });
  parts.Points.insert(parts.Points.end(), { 100.0, -100.0, 100.0 }); // in no face
  const SurfaceMesh m = BuildSurfaceMesh(Shuffle(parts, 7, false));
  Vec3 lo = Vec3::Constant(1e300), hi = -lo;
  for (Id h = 0; h < m.FaceOffsets[m.NumberOfRealFaces]; ++h)
  {
    lo = lo.cwiseMin(PointOf(m, m.FaceVertices[h]));
    hi = hi.cwiseMax(PointOf(m, m.FaceVertices[h]));
  }
  MeshExtent extent;
  ComponentVolumes(m, &extent, {}, false);
  check(extent.Lo == lo && extent.Hi == hi && m.NumberOfPoints == parts.NumberOfPoints(),
    "ComponentVolumes: the box of the faces' corners, not of a point in no face");
  const size_t nc = m.Components.size();
  std::vector<double> volume(nc, 0.0), area(nc, 0.0);
  Id switches = 0;
  for (Id f = 0; f < m.NumberOfRealFaces; ++f)
  {
    const Id c = m.FaceComponent[f];
    switches += f > 0 && c != m.FaceComponent[f - 1];
    const Id first = m.FaceOffsets[f], last = m.FaceOffsets[f + 1];
    const Vec3 p0 = PointOf(m, m.FaceVertices[first]);
    for (Id h = first + 1; h + 1 < last; ++h)
    {
      const Vec3 p = PointOf(m, m.FaceVertices[h]), q = PointOf(m, m.FaceVertices[h + 1]);
      volume[c] += p0.dot(p.cross(q)) / 6.0;
      area[c] += 0.5 * (p - p0).cross(q - p0).norm();
    }
  }
  bool same = nc == 3 && switches > 100;
  for (bool withArea : { true, false })
  {
    const std::vector<ComponentVolume> v = ComponentVolumes(m, nullptr, {}, withArea);
    for (size_t c = 0; c < nc && same; ++c)
    {
      same = std::abs(v[c].SignedVolume - volume[c]) <= 1e-9 * std::abs(volume[c]) &&
        (withArea ? std::abs(v[c].Area - area[c]) <= 1e-9 * area[c] : v[c].Area == 0.0) &&
        v[c].AreaBound >= area[c] && v[c].AreaBound <= 3.0 * area[c];
    }
  }
  check(same,
    "ComponentVolumes on interleaved components: the plain sums per component (" +
      std::to_string(switches) + " component switches)");
}

/**
 * "Encloses no volume" (|V| <= 1e-9 A^1.5) on tori flattened in z by factors from 1e-10 to
 * 1e-6: the context decides it from an area bound without square roots and sums the areas
 * only when the bound cannot clear a component. Its verdict must be the plain test's, with
 * V and A from ComponentVolumes (checked against a plain sum in TestVolumeBlocks), also where
 * the bound could not clear it and the areas decided.
 */
void TestNoVolume(Checker& check)
{
  int flagged = 0, cleared = 0, decidedByArea = 0;
  bool agree = true, bounded = true;
  for (double s = 1e-10; s < 1e-6; s *= 1.25)
  {
    PolygonSoup soup = Torus(16, 10, true);
    for (Id v = 0; v < soup.NumberOfPoints(); ++v)
    {
      soup.Points[3 * static_cast<size_t>(v) + 2] *= s;
    }
    const SurfaceMesh m = BuildSurfaceMesh(soup);
    LinkingOptions options;
    options.CheckEmbedding = false; // so thin, the tolerant intersection test would refuse it
    const LinkingContext ctx(m, options);
    const ComponentVolume cv = ComponentVolumes(m)[0];
    const bool none = std::abs(cv.SignedVolume) <= 1e-9 * std::pow(cv.Area, 1.5);
    const bool byArea = std::abs(cv.SignedVolume) <= 1e-9 * std::pow(1.001 * cv.AreaBound, 1.5);
    agree = agree && ctx.Classifiable(0) == !none &&
      (none == (ctx.Problem(0).find("encloses no volume") != std::string::npos));
    bounded = bounded && cv.AreaBound >= cv.Area && cv.AreaBound <= 3.0 * cv.Area;
    flagged += none;
    cleared += !byArea;
    decidedByArea += byArea && !none;
  }
  check(agree, "no volume: the context's verdict is |V| <= 1e-9 A^1.5 on every flattened torus");
  check(bounded, "no volume: the area bound lies between the area and 3 times it");
  check(flagged > 0 && cleared > 0 && decidedByArea > 0,
    "no volume: flattened tori refused (" + std::to_string(flagged) + "), cleared by the bound (" +
      std::to_string(cleared) + ") and decided by the area (" + std::to_string(decidedByArea) +
      ")");
}

/** Push-offs lie off the surface on the right side: inner points inside (ray parity). */
void TestPushOffSides(Checker& check)
{
  const SpaceSurface s = TrefoilWithCurves(120, 8, 0.35);
  const SurfaceMesh m = BuildSurfaceMesh(s.Soup);
  const LinkingContext ctx(m, LinkingOptions());
  std::vector<Cycle> cycles = { WalkThrough(m, GridLoop(120, 8, 5, 0, 0, 1)),
    WalkThrough(m, GridLoop(120, 8, 0, 2, 1, 3)) };
  std::vector<unsigned char> all(1, 1);
  const FaceTriangles tris = TriangulateFaces(m, all);
  // Inside iff a ray crosses the surface an odd number of times.
  const auto inside = [&](const Vec3& p)
  {
    const Vec3 q = p + Vec3(1000.0, 317.0, 91.0);
    int crossings = 0;
    for (const auto& t : tris.Vertices)
    {
      crossings += SegmentMeetsTriangle(p, q, PointOf(m, t[0]), PointOf(m, t[1]), PointOf(m, t[2]));
    }
    return crossings % 2 == 1;
  };
  int wrong = 0, total = 0;
  for (const Cycle& c : cycles)
  {
    PushedCycle p;
    std::string why;
    check(ctx.PushOff(c, p, why), "trefoil loop pushed off: " + why);
    for (size_t i = 0; i < p.Inner.size(); ++i)
    {
      wrong += !inside(p.Inner[i]) + inside(p.Outer[i]);
      total += 2;
    }
  }
  check(wrong == 0,
    "every inner push-off point is inside, every outer one outside (" + std::to_string(wrong) +
      " of " + std::to_string(total) + " wrong)");
}

/**
 * The clearance of an edge against a brute-force oracle: a torus ring loop, then the same
 * torus with small tetrahedra (other components) near some of the loop's edges, above an
 * edge's middle and past its end (where the segment's line crosses the triangles: the
 * cases that EdgeClearance's plane bounds must not skip). Nothing else changes (stars,
 * frames, ribbons), so each offset must be, bit for bit, min(offset on the bare torus,
 * ClearanceFraction * the exact distance of its two edges to the nearest tetrahedron
 * triangle), and some must be bound by it.
 */
void TestPushOffClearanceOracle(Checker& check)
{
  const int n = 24, m = 8;
  const PolygonSoup torus = Torus(n, m, true);
  const SurfaceMesh bare = BuildSurfaceMesh(torus);
  const Cycle loop = WalkThrough(bare, GridLoop(n, m, 0, 2, 1, 0));
  const LinkingOptions options;
  PushedCycle plain;
  std::string why;
  check(LinkingContext(bare, options).PushOff(loop, plain, why), "bare torus loop pushed off");
  const std::vector<Id>& v = loop.Vertices;
  const size_t count = v.size();
  PolygonSoup soup = torus;
  for (size_t i = 0; i < count; i += 3)
  {
    const Vec3 a = PointOf(bare, v[i]), b = PointOf(bare, v[(i + 1) % count]);
    const Vec3 ring(a[0], a[1], 0.0);
    const Vec3 normal = (a - 2.0 * ring.normalized()).normalized();
    const double reach =
      std::min(plain.Offset[i], plain.Offset[(i + 1) % count]) / options.ClearanceFraction;
    // Above the middle, or past b along the edge and a little up; inside the search radius.
    const Vec3 c = i % 2 == 0 ? Vec3(0.5 * (a + b) + 0.6 * reach * normal)
                              : Vec3(b + 0.5 * reach * (b - a).normalized() + 0.3 * reach * normal);
    const double e = 0.15 * reach;
    const Id base = soup.NumberOfPoints();
    soup.AddPoint(c[0] + e, c[1] + e, c[2] + e);
    soup.AddPoint(c[0] + e, c[1] - e, c[2] - e);
    soup.AddPoint(c[0] - e, c[1] + e, c[2] - e);
    soup.AddPoint(c[0] - e, c[1] - e, c[2] + e);
    for (const std::array<Id, 3>& f :
      { std::array<Id, 3>{ 0, 1, 2 }, { 0, 3, 1 }, { 0, 2, 3 }, { 1, 3, 2 } })
    {
      soup.AddFace(std::array<Id, 3>{ base + f[0], base + f[1], base + f[2] });
    }
  }
  const SurfaceMesh mesh = BuildSurfaceMesh(soup);
  PushedCycle near;
  check(LinkingContext(mesh, options).PushOff(loop, near, why), "loop beside tetrahedra: " + why);
  // The exact distance of each loop edge to the nearest tetrahedron triangle (corners in the
  // mesh's face order, as the grid lists them).
  std::vector<double> clear(count, std::numeric_limits<double>::infinity());
  for (size_t i = 0; i < count; ++i)
  {
    const Vec3 a = PointOf(mesh, v[i]), b = PointOf(mesh, v[(i + 1) % count]);
    for (Id f = 2 * n * m; f < mesh.NumberOfFaces(); ++f)
    {
      const Id* c = &mesh.FaceVertices[mesh.FaceOffsets[f]];
      clear[i] = std::min(clear[i],
        SegmentTriangleDistance(
          a, b, PointOf(mesh, c[0]), PointOf(mesh, c[1]), PointOf(mesh, c[2])));
    }
  }
  int wrong = 0, bound = 0;
  for (size_t i = 0; near.Offset.size() == count && i < count; ++i)
  {
    const double byTetra =
      options.ClearanceFraction * std::min(clear[i], clear[(i + count - 1) % count]);
    wrong += near.Offset[i] != std::min(plain.Offset[i], byTetra);
    bound += byTetra < plain.Offset[i];
  }
  check(near.Offset.size() == count && wrong == 0 && bound >= static_cast<int>(count) / 3,
    "offsets beside tetrahedra = min(bare offset, ClearanceFraction * exact distance), bit "
    "for bit (" +
      std::to_string(wrong) + " wrong, " + std::to_string(bound) + " of " + std::to_string(count) +
      " bound by a tetrahedron)");
}

/**
 * TrianglesNear on a shuffled mesh of four components (a triangle torus, a quad torus of
 * 20,000 faces inside it: two blocks of the parallel pass, a sphere around both, a bounded
 * torus around that): the same triangles serially and in blocks run last to first; in face
 * order, each face's fan as AppendFaceTriangles gives it; every triangle within reach
 * (OffsetFraction / ClearanceFraction |ab|) of a cycle edge ab among them (brute force);
 * nothing for no cycles.
 */
void TestTrianglesNear(Checker& check)
{
  const SurfaceMesh m = BuildSurfaceMesh(
    Shuffle(Concatenate({ Torus(24, 12, true), Torus(200, 100, false, 2.0, 0.5),
              UvSphere(4.0, 16, 20), DropFaces(Torus(16, 10, true, 6.0, 0.7), { 5 }) }),
      5, false));
  LinkingOptions serial, blocks;
  blocks.For = [](Id n, const std::function<void(Id, Id)>& body)
  {
    for (Id k = n; k-- > 0;)
    {
      body(k, k + 1);
    }
  };
  const LinkingContext one(m, serial), many(m, blocks);
  const std::vector<Cycle> cycles = ReferenceBasis(m);
  std::vector<const Cycle*> list;
  for (const Cycle& c : cycles)
  {
    list.push_back(&c);
  }
  const NearbyTriangles a = one.TrianglesNear(list), b = many.TrianglesNear(list);
  check(m.Components.size() == 4 && m.NumberOfRealFaces > 16384 && cycles.size() >= 4,
    "near test mesh: four components, more than one block of faces, cycles on the tori");
  check(a.Triangles.Vertices == b.Triangles.Vertices && a.Triangles.Face == b.Triangles.Face &&
      a.Triangles.WholeFace == b.Triangles.WholeFace,
    "TrianglesNear: the same triangles serially and in blocks run last to first");
  FaceTriangles fans;
  bool ordered = true;
  for (size_t k = 0; k < a.Triangles.Face.size(); ++k)
  {
    const Id f = a.Triangles.Face[k];
    if (k == 0 || f != a.Triangles.Face[k - 1])
    {
      ordered = ordered && (k == 0 || f > a.Triangles.Face[k - 1]);
      AppendFaceTriangles(m, f, fans);
    }
  }
  check(ordered && fans.Vertices == a.Triangles.Vertices && fans.Face == a.Triangles.Face &&
      fans.WholeFace == a.Triangles.WholeFace,
    "TrianglesNear: whole fans of faces in increasing order, as AppendFaceTriangles gives them");
  std::vector<unsigned char> everyComponent(m.Components.size(), 1), near(m.NumberOfRealFaces, 0);
  for (Id f : a.Triangles.Face)
  {
    near[f] = 1;
  }
  const FaceTriangles all = TriangulateFaces(m, everyComponent);
  const double reach = serial.OffsetFraction / serial.ClearanceFraction;
  Id missing = 0, within = 0;
  for (const Cycle& c : cycles)
  {
    const size_t n = c.Vertices.size();
    for (size_t i = 0; i < n; ++i)
    {
      const Vec3 p = PointOf(m, c.Vertices[i]), q = PointOf(m, c.Vertices[(i + 1) % n]);
      const double r = reach * (q - p).norm();
      const Vec3 lo = p.cwiseMin(q).array() - r, hi = p.cwiseMax(q).array() + r;
      for (size_t t = 0; t < all.Vertices.size(); ++t)
      {
        const Vec3 x = PointOf(m, all.Vertices[t][0]), y = PointOf(m, all.Vertices[t][1]),
                   z = PointOf(m, all.Vertices[t][2]);
        if ((x.cwiseMin(y).cwiseMin(z).array() > hi.array()).any() ||
          (x.cwiseMax(y).cwiseMax(z).array() < lo.array()).any() ||
          SegmentTriangleDistance(p, q, x, y, z) > r)
        {
          continue;
        }
        ++within;
        missing += !near[all.Face[t]];
      }
    }
  }
  check(missing == 0 && within > 0 && a.Triangles.Face.size() < all.Face.size(),
    "TrianglesNear: every triangle within reach of a cycle edge, not all (" +
      std::to_string(missing) + " of " + std::to_string(within) + " missing)");
  check(
    one.TrianglesNear({}).Triangles.Face.empty() && many.TrianglesNear({}).Triangles.Face.empty(),
    "TrianglesNear: no triangles for no cycles");
}

} // namespace

/**
 * PushOffAll shares frames, clearances and first-round ribbons between the cycles through
 * them; each result must be bit for bit that of PushOff on the cycle alone, in any
 * partition of the parallel loops (here: blocks of one, run last to first). Cycles: the
 * reference cycles of a genus-3 plate (they share tree paths), one of them twice, a detour
 * of it (sharing its directed edges but not its offsets near the detours), one reversed,
 * and an empty one (refused).
 */
void TestPushOffAllShared(Checker& check)
{
  const SurfaceMesh m = BuildSurfaceMesh(GenusPlate(3, true));
  LinkingOptions options;
  options.For = [](Id n, const std::function<void(Id, Id)>& body)
  {
    for (Id k = n; k-- > 0;)
    {
      body(k, k + 1);
    }
  };
  const LinkingContext ctx(m, options);
  std::vector<Cycle> cycles = ReferenceBasis(m);
  const size_t basis = cycles.size();
  cycles.push_back(cycles[0]);
  // A detour of cycle 0 around one face at each of 8 edges: the same directed edges
  // elsewhere, parting from it (other offsets) at the ends of each detour.
  std::vector<Id> detour;
  const std::vector<Id>& v0 = cycles[0].Vertices;
  for (size_t i = 0; i < v0.size(); ++i)
  {
    detour.push_back(v0[i]);
    const Id a = v0[i], b = v0[(i + 1) % v0.size()];
    const Id h0 = m.VertexHalfEdge[a];
    Id h = h0, x = NoId;
    do
    {
      const Id t = m.Target(h);
      if (x == NoId && i % (v0.size() / 8 + 1) == 0 && t != b && EdgeBetween(m, t, b) != NoId &&
        std::find(v0.begin(), v0.end(), t) == v0.end())
      {
        x = t;
      }
      h = m.RotateCcw(h);
    } while (h != h0 && h != NoId);
    if (x != NoId)
    {
      detour.push_back(x);
    }
  }
  cycles.push_back(WalkThrough(m, detour));
  Cycle reversed = cycles[1];
  std::reverse(reversed.Vertices.begin(), reversed.Vertices.end());
  std::reverse(reversed.Edges.begin(), reversed.Edges.end());
  std::rotate(reversed.Edges.begin(), reversed.Edges.begin() + 1, reversed.Edges.end());
  cycles.push_back(reversed);
  cycles.emplace_back();
  std::vector<const Cycle*> list;
  for (const Cycle& c : cycles)
  {
    list.push_back(&c);
  }
  std::vector<PushedCycle> pushed;
  std::vector<std::string> why;
  const std::vector<unsigned char> ok = ctx.PushOffAll(list, pushed, why);
  int differ = 0;
  for (size_t k = 0; k < cycles.size(); ++k)
  {
    PushedCycle alone;
    std::string problem;
    const bool done = ctx.PushOff(cycles[k], alone, problem);
    differ += done != (ok[k] != 0) || problem != why[k] || alone.Inner != pushed[k].Inner ||
      alone.Outer != pushed[k].Outer || alone.Offset != pushed[k].Offset;
  }
  check(basis == 6 && std::count(ok.begin(), ok.end(), 1) == 9 && !ok.back() &&
      cycles[basis + 1].Vertices.size() > cycles[0].Vertices.size(),
    "genus-3 plate: the basis, a repeat, a detour and a reversed cycle pushed off, the empty "
    "one refused");
  check(differ == 0,
    "PushOffAll = PushOff of each cycle alone, bit for bit (" + std::to_string(differ) +
      " differ)");
}

int main()
{
  Checker check;
  TestSegmentFormula(check);
  TestPolygonLinking(check);
  TestRoundingRefusal(check);
  TestShorteningSideBySide(check);
  TestGridAgainstBruteForce(check);
  TestEmbeddingChecks(check);
  TestVolumeBlocks(check);
  TestVolumeInterleaved(check);
  TestNoVolume(check);
  TestPushOffSides(check);
  TestPushOffClearanceOracle(check);
  TestPushOffAllShared(check);
  TestTrianglesNear(check);
  return check.Result("TestLinking");
}
