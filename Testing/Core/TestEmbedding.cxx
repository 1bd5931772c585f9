// SPDX-License-Identifier: BSD-3-Clause
// The self-intersection search (Embedding.h) gives the answers it gave before it was made
// cheaper: TrianglesMeetImproperly and SegmentMeetsTriangle against the old predicates
// (EmbeddingReference.h) on many random and adversarial triangle pairs (coplanar fans on
// integer grids, near-coplanar and near-collinear points within the tolerance, folds about a
// shared edge, slivers, duplicated points, tiny and huge coordinates), and CheckEmbedding
// against a brute force over all pairs with overlapping boxes using the old predicate
// (counts and first pairs per component, serial and in chunks in any order). One kind of
// answer may differ, by design: the old predicates said "meets" for nearly coplanar pieces
// that lie clearly apart in their plane (the CAD bracket's flat faces); each such difference
// must be confirmed apart by a bound that does not use the predicates (SampledGap).
#include "Embedding.h"
#include "EmbeddingReference.h"
#include "GeneratedMeshes.h"
#include "TestChecker.h"
#include "TestMeshes.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using namespace curvaturecycles;
using namespace curvaturecycles::testing;

namespace
{

using Pool = std::vector<Vec3>;

/** Tallies of one family: how many pairs met, how many did not (both must occur). */
struct Tally
{
  long long Met = 0, Apart = 0, Mismatches = 0, Cleared = 0;
};

/**
 * The distance between the segment pq and the triangle abc, free of the predicates under
 * test: t -> |x(t) - closest point of abc to x(t)| is convex along the segment, so a golden
 * section search (ClosestPointOnTriangle, Ericson's) finds its least value.
 */
double SegmentGap(const Vec3& p, const Vec3& q, const std::array<Vec3, 3>& t)
{
  const auto f = [&](double s)
  {
    const Vec3 x = p + (q - p) * s;
    return (ClosestPointOnTriangle(x, t[0], t[1], t[2]) - x).norm();
  };
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200 && hi - lo > 1e-17; ++i)
  {
    const double m1 = hi - r * (hi - lo), m2 = lo + r * (hi - lo);
    (f(m1) < f(m2) ? hi : lo) = f(m1) < f(m2) ? m2 : m1;
  }
  return std::min({ f(0.0), f(1.0), f(0.5 * (lo + hi)) });
}

/**
 * The distance between the triangles (or segments, c = b) a and b in units of the pair's box,
 * by SegmentGap: two triangles meet iff an edge of one meets the other. Positive beyond
 * rounding (1e-9; the library clears only beyond 1e-6): they are apart.
 */
double SampledGap(const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b)
{
  Vec3 lo = a[0], hi = a[0];
  for (const auto* t : { &a, &b })
  {
    for (const Vec3& v : *t)
    {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
  }
  const double extent = (hi - lo).maxCoeff();
  if (!(extent > 0.0))
  {
    return 0.0;
  }
  const auto unit = [&](const std::array<Vec3, 3>& t) {
    return std::array<Vec3, 3>{ (t[0] - lo) / extent, (t[1] - lo) / extent, (t[2] - lo) / extent };
  };
  const std::array<Vec3, 3> ua = unit(a), ub = unit(b);
  double gap = 1e300;
  for (int i = 0; i < 3; ++i)
  {
    gap = std::min(
      { gap, SegmentGap(ua[i], ua[(i + 1) % 3], ub), SegmentGap(ub[i], ub[(i + 1) % 3], ua) });
  }
  return gap - 1e-9;
}

/** The reference said "meets" and the library "apart", and the pair is apart (SampledGap). */
bool ClearedDifference(
  bool reference, bool now, const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b)
{
  return reference && !now && SampledGap(a, b) > 0.0;
}

/**
 * ClearedDifference for a triangle pair with ids. Sharing no vertex: the triangles are apart.
 * Sharing one vertex v: what the change can turn from "meets" to "apart" is only the edge
 * opposite v of either against the other triangle (the corner tests at v are the old ones),
 * so both opposite edges must be apart from the other triangle. Sharing an edge: no test
 * there changed, so no difference is cleared.
 */
bool ClearedDifference(bool reference, bool now, const std::array<Vec3, 3>& a,
  const std::array<Id, 3>& ia, const std::array<Vec3, 3>& b, const std::array<Id, 3>& ib)
{
  int shared = 0, va = -1, vb = -1;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      if (ia[i] >= 0 && ia[i] == ib[j])
      {
        ++shared;
        va = i;
        vb = j;
      }
    }
  }
  if (shared == 0)
  {
    return ClearedDifference(reference, now, a, b);
  }
  if (shared != 1)
  {
    return false;
  }
  const Vec3 &a1 = a[(va + 1) % 3], &a2 = a[(va + 2) % 3];
  const Vec3 &b1 = b[(vb + 1) % 3], &b2 = b[(vb + 2) % 3];
  return reference && !now && SampledGap({ a1, a2, a2 }, b) > 0.0 &&
    SampledGap({ b1, b2, b2 }, a) > 0.0;
}

/** A random rigid motion with scale: rotation, then scale, then translation. */
struct Motion
{
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  double Scale = 1.0;
  Vec3 Shift = Vec3::Zero();
  Vec3 operator()(const Vec3& p) const { return this->R * p * this->Scale + this->Shift; }
};

Motion RandomMotion(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Motion m;
  switch (rng() % 6)
  {
    case 0: // identity: the plane z = 0, exact
      break;
    case 1: // an axis permutation: still exact
      m.R << 0, 0, 1, 1, 0, 0, 0, 1, 0;
      break;
    case 2: // 45 degrees about z: ties between projection axes
      m.R = Eigen::AngleAxisd(M_PI / 4, Vec3::UnitZ()).toRotationMatrix() *
        Eigen::AngleAxisd(M_PI / 2, Vec3::UnitX()).toRotationMatrix();
      break;
    default: // any rotation: rounded, so within the tolerance of coplanar
      m.R = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  }
  const double scales[] = { 1.0, 1e-3, 1e3, 1e-60, 1e60, 1e-120, 1e120 };
  m.Scale = scales[rng() % 7];
  if (rng() % 3 == 0)
  {
    m.Shift = Vec3(u(rng), u(rng), u(rng)) * m.Scale * 1e6; // cancellation
  }
  return m;
}

/** Offsets of the order of the tolerance (relative), or none. */
double TinyOffset(std::mt19937& rng)
{
  const double sizes[] = { 0.0, 1e-13, 5e-13, 1e-12, 2e-12, 1e-11, 1e-9, 1e-6 };
  return sizes[rng() % 8] * (rng() % 2 ? 1.0 : -1.0) * (0.5 + 0.001 * (rng() % 1000));
}

/** Points on a small integer grid in z = 0 (collinear and coincident points abound). */
Pool GridPool(std::mt19937& rng, int n, int size)
{
  Pool p;
  for (int i = 0; i < n; ++i)
  {
    p.emplace_back(static_cast<double>(rng() % size), static_cast<double>(rng() % size), 0.0);
  }
  return p;
}

/** A fan about the origin in z = 0: the first point is the apex, the others on a circle at
 * angles that often repeat (shared directions) or differ by a tiny amount. */
Pool FanPool(std::mt19937& rng, int n)
{
  Pool p{ Vec3::Zero() };
  std::uniform_real_distribution<double> u(0.0, 2 * M_PI);
  double last = u(rng);
  for (int i = 1; i < n; ++i)
  {
    const int kind = rng() % 4;
    const double angle = kind == 0 ? last : (kind == 1 ? last + TinyOffset(rng) : u(rng));
    const double radius = 0.5 + 0.5 * (rng() % 3);
    p.emplace_back(radius * std::cos(angle), radius * std::sin(angle), 0.0);
    last = angle;
  }
  return p;
}

/** Triangle (0, 1, 2) and the fold of point 2 about the edge 01 by a special angle as 3. */
Pool FoldPool(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Pool p{ Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(u(rng), 1.0 + u(rng), 0), Vec3::Zero() };
  const double angles[] = { 0.0, M_PI, 1e-12, M_PI - 1e-12, 1e-6, u(rng) * M_PI };
  const double a = angles[rng() % 6];
  p[3] = Eigen::AngleAxisd(a, Vec3::UnitX()) * p[2];
  p.push_back(Vec3(u(rng), u(rng), TinyOffset(rng))); // a fifth point, near the plane
  return p;
}

/** Perturbs points off the plane z = 0 (or within it) by tolerance-sized amounts. */
void Perturb(std::mt19937& rng, Pool& p, bool inPlane)
{
  for (Vec3& x : p)
  {
    if (rng() % 2)
    {
      x[inPlane ? static_cast<int>(rng() % 2) : 2] += TinyOffset(rng) * (1.0 + x.norm());
    }
  }
}

/** Random generic points, or points where some are copies of others (duplicated points). */
Pool GenericPool(std::mt19937& rng, int n, bool duplicates)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Pool p;
  for (int i = 0; i < n; ++i)
  {
    p.emplace_back(u(rng), u(rng), u(rng));
    if (duplicates && i > 0 && rng() % 3 == 0)
    {
      p.back() = p[rng() % i];
    }
    if (duplicates && i > 1 && rng() % 4 == 0) // a sliver: near the segment of two others
    {
      p.back() = p[0] + (p[1] - p[0]) * 0.37 + Vec3::Constant(TinyOffset(rng));
    }
  }
  return p;
}

/** Compares both predicates with the reference on triangles picked from the pool: point ids
 * are pool indices, so the pool's size decides how many vertices the two share. */
void ComparePairs(std::mt19937& rng, const Pool& pool, Tally& tally)
{
  const int n = static_cast<int>(pool.size());
  std::vector<Id> ids(n);
  for (int i = 0; i < n; ++i)
  {
    ids[i] = i;
  }
  for (int round = 0; round < 8; ++round)
  {
    std::shuffle(ids.begin(), ids.end(), rng);
    const std::array<Id, 3> ia{ ids[0], ids[1], ids[2] };
    std::shuffle(ids.begin(), ids.end(), rng);
    std::array<Id, 3> ib{ ids[0], ids[1], ids[2] };
    if (rng() % 8 == 0)
    {
      ib = { ia[rng() % 3], ia[rng() % 3], ia[rng() % 3] }; // repeated ids, same triangle
    }
    const std::array<Vec3, 3> a{ pool[ia[0]], pool[ia[1]], pool[ia[2]] };
    const std::array<Vec3, 3> b{ pool[ib[0]], pool[ib[1]], pool[ib[2]] };
    const bool now = TrianglesMeetImproperly(a, ia, b, ib);
    const bool swapped = TrianglesMeetImproperly(b, ib, a, ia);
    const bool ref = reference::TrianglesMeetImproperly(a, ia, b, ib);
    const bool refSwapped = reference::TrianglesMeetImproperly(b, ib, a, ia);
    const int e = static_cast<int>(rng() % 3);
    const bool segNow = SegmentMeetsTriangle(a[e], a[(e + 1) % 3], b[0], b[1], b[2]);
    const bool segRef = reference::SegmentMeetsTriangle(a[e], a[(e + 1) % 3], b[0], b[1], b[2]);
    const bool cleared = ClearedDifference(ref, now, a, ia, b, ib) ||
      ClearedDifference(refSwapped, swapped, b, ib, a, ia);
    tally.Cleared += cleared;
    const bool ok = (now == ref || ClearedDifference(ref, now, a, ia, b, ib)) &&
      (swapped == refSwapped || ClearedDifference(refSwapped, swapped, b, ib, a, ia));
    const bool segOk = segNow == segRef;
    tally.Mismatches += !ok + !segOk;
    ++(now ? tally.Met : tally.Apart);
  }
}

/** Triangles that both repeat an id (a mesh never gives them) match more than three times:
 * no write past the three shared slots (ASan), and they read as meeting. */
void TestRepeatedIds(Checker& check)
{
  const std::array<Vec3, 3> a{ Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(1, 0, 0) };
  const std::array<Id, 3> ids{ 7, 7, 7 };
  check(TrianglesMeetImproperly(a, ids, a, ids) &&
      TrianglesMeetImproperly(a, { 7, 7, 8 }, a, { 7, 7, 8 }),
    "triangles repeating ids: nine matches, counted as the same triangle twice");
}

void TestPredicatesAgainstReference(Checker& check)
{
  std::mt19937 rng(13);
  const char* names[] = { "generic", "generic with duplicates and slivers", "coplanar grid",
    "grid perturbed off the plane", "grid perturbed in the plane", "coplanar fan",
    "fan perturbed off the plane", "folds about an edge" };
  for (int family = 0; family < 8; ++family)
  {
    Tally tally;
    for (int trial = 0; trial < 40000; ++trial)
    {
      const int n = 4 + static_cast<int>(rng() % 3); // 4: an edge or more shared, 6: maybe none
      Pool pool;
      switch (family)
      {
        case 0:
          pool = GenericPool(rng, n, false);
          break;
        case 1:
          pool = GenericPool(rng, n, true);
          break;
        case 2:
        case 3:
        case 4:
          pool = GridPool(rng, n, 2 + static_cast<int>(rng() % 3));
          break;
        case 5:
        case 6:
          pool = FanPool(rng, n);
          break;
        default:
          pool = FoldPool(rng);
      }
      if (family == 3 || family == 6)
      {
        Perturb(rng, pool, false);
      }
      if (family == 4)
      {
        Perturb(rng, pool, true);
      }
      const Motion m = RandomMotion(rng);
      for (Vec3& p : pool)
      {
        p = m(p);
      }
      ComparePairs(rng, pool, tally);
    }
    std::printf("%s: %lld pairs met, %lld apart, %lld differ from the reference and are apart\n",
      names[family], tally.Met, tally.Apart, tally.Cleared);
    check(tally.Mismatches == 0,
      std::string(names[family]) + ": every answer as the reference's (" +
        std::to_string(tally.Mismatches) + " differ)");
    check(tally.Met > 0 && tally.Apart > 0,
      std::string(names[family]) + ": both answers occur (" + std::to_string(tally.Met) + " met, " +
        std::to_string(tally.Apart) + " apart)");
  }
}

/** Per component: the pair count and least face pair of the reference over all pairs of
 * triangles with overlapping boxes (the pairs the grid reports). */
std::vector<ComponentEmbedding> BruteForce(const SurfaceMesh& m, const FaceTriangles& t)
{
  std::vector<ComponentEmbedding> r(m.Components.size());
  const size_t n = t.Vertices.size();
  std::vector<std::array<Vec3, 3>> p(n);
  std::vector<Vec3> lo(n), hi(n);
  for (size_t i = 0; i < n; ++i)
  {
    p[i] = { PointOf(m, t.Vertices[i][0]), PointOf(m, t.Vertices[i][1]),
      PointOf(m, t.Vertices[i][2]) };
    lo[i] = p[i][0].cwiseMin(p[i][1]).cwiseMin(p[i][2]);
    hi[i] = p[i][0].cwiseMax(p[i][1]).cwiseMax(p[i][2]);
  }
  for (size_t i = 0; i < n; ++i)
  {
    for (size_t j = i + 1; j < n; ++j)
    {
      const Id fi = t.Face[i], fj = t.Face[j], c = m.FaceComponent[fi];
      if (fi == fj || c != m.FaceComponent[fj] || (lo[i].array() > hi[j].array()).any() ||
        (lo[j].array() > hi[i].array()).any() ||
        !reference::TrianglesMeetImproperly(p[i], t.Vertices[i], p[j], t.Vertices[j]) ||
        ClearedDifference(true, TrianglesMeetImproperly(p[i], t.Vertices[i], p[j], t.Vertices[j]),
          p[i], t.Vertices[i], p[j], t.Vertices[j]))
      {
        continue;
      }
      ++r[c].IntersectingPairs;
      const std::array<Id, 2> pair{ std::min(fi, fj), std::max(fi, fj) };
      if (r[c].FirstIntersection[0] == NoId || pair < r[c].FirstIntersection)
      {
        r[c].FirstIntersection = pair;
      }
    }
  }
  return r;
}

/** A ParallelFor that runs chunks of 5 in reverse order (the result must not care). */
void ReverseChunks(Id n, const std::function<void(Id, Id)>& body)
{
  for (Id end = n; end > 0; end -= 5)
  {
    body(std::max<Id>(0, end - 5), end);
  }
}

PolygonSoup Generated(const std::string& name)
{
  return MakeGeneratedMesh(*FindMeshCase(name)).Soup;
}

/** A torus with one vertex pushed through the opposite wall of the tube. */
PolygonSoup PushedTorus()
{
  PolygonSoup t = Torus(16, 10, true);
  for (int k = 0; k < 3; ++k)
  {
    t.Points[3 * 40 + k] *= 0.4;
  }
  return t;
}

/** Two copies of a torus, the second shifted to overlap the first (across components, not
 * counted) and with its quads as polygons (fans). */
PolygonSoup OverlappingTori()
{
  PolygonSoup a = Torus(12, 8, true), b = Torus(12, 8, false);
  for (size_t i = 0; i < b.Points.size(); i += 3)
  {
    b.Points[i] += 0.5;
  }
  return Concatenate({ a, b });
}

void TestSearchAgainstBruteForce(Checker& check)
{
  const std::vector<std::pair<std::string, PolygonSoup>> meshes{ { "spindle torus",
                                                                   Torus(16, 10, true, 0.5, 0.8) },
    { "torus", Torus(16, 10, true) }, { "quad torus (fans)", Torus(12, 8, false, 1.0, 0.9) },
    { "pushed torus", PushedTorus() }, { "overlapping tori", OverlappingTori() },
    { "genus plate", GenusPlate(2, true) }, { "bracket", Generated("bracket") } };
  for (const auto& [name, soup] : meshes)
  {
    const SurfaceMesh m = BuildSurfaceMesh(soup);
    std::vector<unsigned char> all(m.Components.size(), 1);
    const FaceTriangles t = TriangulateFaces(m, all);
    TriangleGrid grid;
    grid.Build(m, t);
    const std::vector<ComponentEmbedding> brute = BruteForce(m, t);
    std::printf("%s: %zu triangles, %lld intersecting pairs in component 0\n", name.c_str(),
      t.Vertices.size(), static_cast<long long>(brute[0].IntersectingPairs));
    for (const ParallelFor& f : { ParallelFor(), ParallelFor(ReverseChunks) })
    {
      const std::vector<ComponentEmbedding> e = CheckEmbedding(m, t, grid, all, true, f);
      for (size_t c = 0; c < e.size(); ++c)
      {
        check(e[c].IntersectingPairs == brute[c].IntersectingPairs &&
            e[c].FirstIntersection == brute[c].FirstIntersection &&
            e[c].Embedded == (brute[c].IntersectingPairs == 0),
          name + ", component " + std::to_string(c) + ": the brute force's " +
            std::to_string(brute[c].IntersectingPairs) + " pairs, first (" +
            std::to_string(brute[c].FirstIntersection[0]) + ", " +
            std::to_string(brute[c].FirstIntersection[1]) + "); found " +
            std::to_string(e[c].IntersectingPairs) + ", first (" +
            std::to_string(e[c].FirstIntersection[0]) + ", " +
            std::to_string(e[c].FirstIntersection[1]) + ")");
      }
    }
  }
}

} // namespace

int main()
{
  Checker check;
  TestPredicatesAgainstReference(check);
  TestRepeatedIds(check);
  TestSearchAgainstBruteForce(check);
  return check.Result("TestEmbedding");
}
