// SPDX-License-Identifier: BSD-3-Clause
// Unit test of Alignment (issue 12): the route and edge angles on an analytic torus (cycles
// along the parallels and the meridians route at 0 degrees; their edges at the tangent part
// of half the grid's central angle, exactly; a staircase routes far off), 22.5 degrees for random
// directions, equality with a brute-force oracle written here with acos, and no angle where nothing
// is anisotropic.
#include "Alignment.h"
#include "CurvatureTestMeshes.h"
#include "TestChecker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace curvaturecycles;
using namespace curvaturecycles::testing;

namespace
{
Checker check;

constexpr double R = 2.0, Rt = 0.7;
constexpr int Nu = 48, Nv = 20;

/** The exact frame of MakeTorus(R, Rt, Nu, Nv): min along the parallel (curvature
 * cos t / rho), max along the meridian (1 / r). */
CurvatureField ExactTorusFrame(const AnalyticSurface& s)
{
  CurvatureField f;
  const Id np = s.Soup.NumberOfPoints();
  for (Id p = 0; p < np; ++p)
  {
    const double* x = &s.Soup.Points[3 * p];
    const double *d = &s.MinDirection[3 * p], *n = &s.Normal[3 * p];
    const double rho = std::hypot(x[0], x[1]), cosT = (rho - R) / Rt;
    f.MinDirection.insert(f.MinDirection.end(), d, d + 3);
    f.MaxDirection.insert(f.MaxDirection.end(),
      { n[1] * d[2] - n[2] * d[1], n[2] * d[0] - n[0] * d[2], n[0] * d[1] - n[1] * d[0] });
    f.Normals.insert(f.Normals.end(), n, n + 3);
    f.MinCurvature.push_back(cosT / rho);
    f.MaxCurvature.push_back(1.0 / Rt);
  }
  return f;
}

Id GridId(int i, int j)
{
  return static_cast<Id>(((j + Nv) % Nv) * Nu + (i + Nu) % Nu);
}

void TestTorusCycles()
{
  const AnalyticSurface torus = MakeTorus(R, Rt, Nu, Nv);
  const CurvatureField f = ExactTorusFrame(torus);
  for (int j : { 0, 3, 7, 10 })
  {
    std::vector<Id> parallel;
    for (int i = 0; i <= Nu; ++i)
    {
      parallel.push_back(GridId(i, j)); // closed: the first vertex repeated
    }
    const CycleAlignment a = MeasureAlignment(torus.Soup.Points, f, { parallel });
    check(std::abs(a.Route.Angle) < 1e-9, "parallel routes at 0 degrees", a.Route.Angle);
    // A chord of a parallel leaves the tangent at its ends by half the central angle,
    // towards the axis; in the tangent plane only the part along the meridian remains
    // (sin t of it): atan(tan(pi / nu) |sin t|).
    const double t = 2 * TestPi * j / Nv;
    const double expected = std::atan(std::tan(TestPi / Nu) * std::abs(std::sin(t))) * 180 / TestPi;
    check(std::abs(a.Edge.Angle - expected) < 1e-9, "parallel edges, tangent part", a.Edge.Angle);
  }
  std::vector<Id> meridian;
  for (int j = 0; j < Nv; ++j)
  {
    meridian.push_back(GridId(5, j));
  }
  const CycleAlignment m = MeasureAlignment(torus.Soup.Points, f, { meridian });
  check(std::abs(m.Route.Angle) < 1e-9, "meridian routes at 0 degrees", m.Route.Angle);
  // A meridian is a normal section: its chords leave the tangent along the normal only.
  check(std::abs(m.Edge.Angle) < 1e-9, "meridian edges at 0 in the tangent plane", m.Edge.Angle);
  // A staircase (one step along, one across) routes at the grid diagonal's angle, far from 0.
  std::vector<Id> stairs;
  for (int i = 0; i < Nu; ++i)
  {
    stairs.push_back(GridId(i, i / 2 % Nv));
    if (i % 2 == 1)
    {
      stairs.push_back(GridId(i, (i / 2 + 1) % Nv));
    }
  }
  const CycleAlignment s = MeasureAlignment(torus.Soup.Points, f, { stairs });
  check(s.Route.Angle > 10.0, "a staircase routes off the lines", s.Route.Angle);
  check(s.Edge.Angle < 5.0, "... though its edges follow them", s.Edge.Angle);
}

/** Independent oracle: acos of the normalised projections, weights as the issue says. */
double OracleRoute(const std::vector<double>& x, const CurvatureField& f, const std::vector<Id>& v)
{
  const size_t n = v.size(), k = std::min<size_t>(4, n / 2);
  double sum = 0.0, weight = 0.0;
  for (size_t i = 0; i < n; ++i)
  {
    const Id a = v[i], b = v[(i + k) % n], c = v[(i + k / 2) % n];
    double d[3], t[3], len = 0.0, tl = 0.0;
    for (int q = 0; q < 3; ++q)
    {
      d[q] = x[3 * b + q] - x[3 * a + q];
      len += d[q] * d[q];
    }
    const double* nn = &f.Normals[3 * c];
    const double dn = d[0] * nn[0] + d[1] * nn[1] + d[2] * nn[2];
    for (int q = 0; q < 3; ++q)
    {
      t[q] = d[q] - dn * nn[q];
      tl += t[q] * t[q];
    }
    const double* e = &f.MinDirection[3 * c];
    const double* g = &f.MaxDirection[3 * c];
    const double c1 = std::abs(t[0] * e[0] + t[1] * e[1] + t[2] * e[2]) / std::sqrt(tl);
    const double c2 = std::abs(t[0] * g[0] + t[1] * g[1] + t[2] * g[2]) / std::sqrt(tl);
    const double angle = std::min(std::acos(std::min(1.0, c1)), std::acos(std::min(1.0, c2)));
    const double k1 = std::abs(f.MinCurvature[c]), k2 = std::abs(f.MaxCurvature[c]);
    const double w = std::sqrt(len) * std::abs(k2 - k1) / (k1 + k2);
    sum += w * angle;
    weight += w;
  }
  return sum / weight * 180.0 / TestPi;
}

void TestRandomDirections()
{
  Lcg rng;
  const Id np = 20000;
  CurvatureField f;
  std::vector<double> points;
  for (Id p = 0; p < np; ++p)
  {
    // A random orthonormal frame (min, max, normal) and random curvatures.
    double a[3] = { rng.Next(), rng.Next(), rng.Next() }, b[3] = { rng.Next(), rng.Next(), 0.3 };
    const double la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    for (double& c : a)
    {
      c /= la;
    }
    const double ab = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    for (int q = 0; q < 3; ++q)
    {
      b[q] -= ab * a[q];
    }
    const double lb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    for (double& c : b)
    {
      c /= lb;
    }
    f.MinDirection.insert(f.MinDirection.end(), a, a + 3);
    f.MaxDirection.insert(f.MaxDirection.end(), b, b + 3);
    f.Normals.insert(f.Normals.end(),
      { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] });
    f.MinCurvature.push_back(rng.Next());
    f.MaxCurvature.push_back(2.0 * rng.Next());
    points.insert(points.end(), { rng.Next(), rng.Next(), rng.Next() });
  }
  std::vector<std::vector<Id>> walks(np / 100);
  for (Id p = 0; p < np; ++p)
  {
    walks[p / 100].push_back(p);
  }
  const CycleAlignment a = MeasureAlignment(points, f, walks);
  check(std::abs(a.Route.Angle - 22.5) < 0.6, "random routes score 22.5", a.Route.Angle);
  check(std::abs(a.Edge.Angle - 22.5) < 0.6, "random edges score 22.5", a.Edge.Angle);
  std::printf("random directions: route %.3f, edge %.3f degrees\n", a.Route.Angle, a.Edge.Angle);
  for (size_t w = 0; w < 5; ++w)
  {
    const double got = MeasureAlignment(points, f, { walks[w] }).Route.Angle;
    check(std::abs(got - OracleRoute(points, f, walks[w])) < 1e-7, "route angle = oracle", got);
  }
  // Short walks: k = n / 2 edges (a 3-walk's chord is one edge, its middle its start).
  const std::vector<Id> three = { 7, 8, 9 };
  const double got = MeasureAlignment(points, f, { three }).Route.Angle;
  check(std::abs(got - OracleRoute(points, f, three)) < 1e-7, "short walk = oracle", got);
}

void TestIsotropic()
{
  const AnalyticSurface torus = MakeTorus(R, Rt, Nu, Nv);
  CurvatureField f = ExactTorusFrame(torus);
  std::fill(f.MinCurvature.begin(), f.MinCurvature.end(), 1.0);
  std::fill(f.MaxCurvature.begin(), f.MaxCurvature.end(), -1.0); // |k1| = |k2|: umbilic
  const CycleAlignment a = MeasureAlignment(torus.Soup.Points, f, { { 0, 1, 2, 3, 4, 5 } });
  check(a.Route.Weight == 0.0 && std::isnan(a.Route.Angle), "no anisotropy: no angle");
  const CycleAlignment bad = MeasureAlignment(torus.Soup.Points, f, { { 0, 1, -3 }, { 2 } });
  check(bad.Edge.Weight == 0.0, "walks out of range or of one vertex are skipped");
}
/** The nearer metric's weight: 0 along the principal lines where fully anisotropic,
 * pi / 8 where isotropic, the diagonal pi / 4, always the mean of the two ends. */
void TestNearerWeight()
{
  const AnalyticSurface torus = MakeTorus(R, Rt, Nu, Nv);
  CurvatureField f = ExactTorusFrame(torus);
  const std::vector<double>& x = torus.Soup.Points;
  // Along a meridian from the outer equator (t = 0: k1 = 1 / (R + r), k2 = 1 / r): the
  // chord's tangent part is exactly the meridian direction, so only (1 - alpha) pi / 8 is
  // left at each end.
  const double k1 = 1.0 / (R + Rt), k2 = 1.0 / Rt, alpha0 = (k2 - k1) / (k1 + k2);
  const double w = NearerEdgeWeight(x, f, GridId(0, 0), GridId(0, 1));
  const double alpha1 = Anisotropy(f, GridId(0, 1));
  const double expected = 0.5 * ((1 - alpha0) + (1 - alpha1)) * TestPi / 8;
  check(std::abs(w - expected) < 1e-12, "nearer weight along a meridian", w - expected);
  std::fill(f.MinCurvature.begin(), f.MinCurvature.end(), 0.0); // fully anisotropic
  check(std::abs(NearerEdgeWeight(x, f, GridId(0, 0), GridId(0, 1))) < 1e-12,
    "alpha 1, along the line: 0");
  const double diagonal[3] = { x[0] + 0.01 * (f.MinDirection[0] + f.MaxDirection[0]),
    x[1] + 0.01 * (f.MinDirection[1] + f.MaxDirection[1]),
    x[2] + 0.01 * (f.MinDirection[2] + f.MaxDirection[2]) };
  std::vector<double> two(x.begin(), x.begin() + 3);
  two.insert(two.end(), diagonal, diagonal + 3);
  CurvatureField g;
  for (int k = 0; k < 2; ++k)
  {
    g.MinDirection.insert(g.MinDirection.end(), f.MinDirection.begin(), f.MinDirection.begin() + 3);
    g.MaxDirection.insert(g.MaxDirection.end(), f.MaxDirection.begin(), f.MaxDirection.begin() + 3);
    g.MinCurvature.push_back(0.0);
    g.MaxCurvature.push_back(1.0);
  }
  check(std::abs(NearerEdgeWeight(two, g, 0, 1) - TestPi / 4) < 1e-12, "the diagonal: pi / 4");
  g.MinCurvature.assign(2, 1.0);
  check(std::abs(NearerEdgeWeight(two, g, 0, 1) - TestPi / 8) < 1e-12, "isotropic: pi / 8");
  check(std::abs(NearerEdgeWeight(two, g, 0, 0) - TestPi / 8) < 1e-12, "zero length: pi / 8");
  // The side contract: entry Offsets[f] + i weighs the side from corner i to corner i + 1.
  const std::vector<double> sides = NearerSideWeights(torus.Soup, f);
  bool contract = sides.size() == torus.Soup.Connectivity.size();
  for (Id face = 0; contract && face < torus.Soup.NumberOfFaces(); ++face)
  {
    const Id b = torus.Soup.Offsets[face], n = torus.Soup.Offsets[face + 1] - b;
    for (Id i = 0; i < n; ++i)
    {
      const Id u = torus.Soup.Connectivity[b + i], v = torus.Soup.Connectivity[b + (i + 1) % n];
      contract = contract && sides[b + i] == NearerEdgeWeight(x, f, u, v) &&
        sides[b + i] == NearerEdgeWeight(x, f, v, u);
    }
  }
  check(contract, "NearerSideWeights follows the side contract, symmetric in the ends");
}
/** The line metrics' weight: along a meridian (the max line of the torus's outer equator)
 * 0 for the max line and pi / 2 for the min line where fully anisotropic, pi / 4 for both
 * where isotropic, the diagonal pi / 4, symmetric in the ends. */
void TestLineWeight()
{
  const AnalyticSurface torus = MakeTorus(R, Rt, Nu, Nv);
  CurvatureField f = ExactTorusFrame(torus);
  const std::vector<double>& x = torus.Soup.Points;
  const Id a = GridId(0, 0), b = GridId(0, 1);
  // Partly anisotropic, the exact frame: alpha x (0 or pi / 2) + (1 - alpha) x pi / 4 per end.
  const double alphas = Anisotropy(f, a) + Anisotropy(f, b);
  const double expectMax = 0.5 * (2.0 - alphas) * TestPi / 4;
  const double expectMin = 0.5 * (alphas * TestPi / 2 + (2.0 - alphas) * TestPi / 4);
  check(std::abs(LineEdgeWeight(x, f, a, b, true) - expectMax) < 1e-12,
    "max line, along a meridian", LineEdgeWeight(x, f, a, b, true) - expectMax);
  check(std::abs(LineEdgeWeight(x, f, a, b, false) - expectMin) < 1e-12,
    "min line, along a meridian", LineEdgeWeight(x, f, a, b, false) - expectMin);
  check(LineEdgeWeight(x, f, a, b, false) == LineEdgeWeight(x, f, b, a, false),
    "symmetric in the ends");
  std::fill(f.MinCurvature.begin(), f.MinCurvature.end(), 0.0); // fully anisotropic
  check(std::abs(LineEdgeWeight(x, f, a, b, true)) < 1e-12, "alpha 1, along the max line: 0");
  check(std::abs(LineEdgeWeight(x, f, a, b, false) - TestPi / 2) < 1e-12,
    "alpha 1, across the min line: pi / 2");
  std::fill(f.MinCurvature.begin(), f.MinCurvature.end(), -1.0);
  std::fill(f.MaxCurvature.begin(), f.MaxCurvature.end(), 1.0); // umbilic: alpha 0
  check(std::abs(LineEdgeWeight(x, f, a, b, false) - TestPi / 4) < 1e-12 &&
      std::abs(LineEdgeWeight(x, f, a, b, true) - TestPi / 4) < 1e-12,
    "isotropic: pi / 4 for both lines");
  check(std::abs(LineEdgeWeight(x, f, a, a, true) - TestPi / 4) < 1e-12, "zero length: pi / 4");
}
} // namespace

int main()
{
  TestTorusCycles();
  TestRandomDirections();
  TestIsotropic();
  TestNearerWeight();
  TestLineWeight();
  return check.Result("TestAlignment");
}
