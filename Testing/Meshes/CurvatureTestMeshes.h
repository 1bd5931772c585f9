// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurvatureTestMeshes.h
 * @brief Analytic test surfaces with exact principal directions, for the curvature tests
 * and Testing/Benchmarks/BenchCurvatureAccuracy.
 *
 * Every generator returns a consistently (outward) oriented PolygonSoup and, per point, the
 * exact unit minimum-curvature direction (smaller |k|) and an anisotropy
 * (|k_max| - |k_min|) / |k_max| in [0, 1] that is 0 at umbilics.
 */
#ifndef curvaturecycles_CurvatureTestMeshes_h
#define curvaturecycles_CurvatureTestMeshes_h

#include "CoreTypes.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

namespace curvaturecycles
{
namespace testing
{

constexpr double TestPi = 3.14159265358979323846;

struct AnalyticSurface
{
  PolygonSoup Soup;
  std::vector<double> MinDirection; // 3 per point, exact
  std::vector<double> Normal;       // 3 per point, exact, outward
  std::vector<double> Anisotropy;   // per point, 0 at umbilics
};

/** Small deterministic generator (no std::random: identical streams on every platform). */
struct Lcg
{
  std::uint64_t State = 0x9E3779B97F4A7C15ull;
  double Next() // uniform in [-0.5, 0.5)
  {
    this->State = this->State * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(this->State >> 11) / 9007199254740992.0 - 0.5;
  }
};

/** Quad (i, j) of a periodic-in-i grid, split in two triangles; alternate diagonals when
 * asked so that no diagonal direction is favoured. */
inline void AddGridQuad(PolygonSoup& soup, Id a, Id b, Id c, Id d, bool flip)
{
  if (flip)
  {
    soup.AddFace(std::vector<Id>{ a, b, d });
    soup.AddFace(std::vector<Id>{ b, c, d });
  }
  else
  {
    soup.AddFace(std::vector<Id>{ a, b, c });
    soup.AddFace(std::vector<Id>{ a, c, d });
  }
}

/**
 * Torus around z: ((R + r cos t) cos p, (R + r cos t) sin p, r sin t), nu steps in p and
 * nv in t, 2 nu nv triangles. The minimum direction is the parallel (-sin p, cos p, 0): its
 * curvature cos t / (R + r cos t) is smaller in magnitude than the meridian's 1 / r when
 * R > 2r. jitter moves points along the surface by that fraction of a grid step.
 */
inline AnalyticSurface MakeTorus(
  double R, double r, int nu, int nv, double jitter = 0.0, bool alternate = false)
{
  AnalyticSurface s;
  Lcg rng;
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const double p = 2 * TestPi * (i + jitter * rng.Next()) / nu;
      const double t = 2 * TestPi * (j + jitter * rng.Next()) / nv;
      const double rho = R + r * std::cos(t);
      s.Soup.AddPoint(rho * std::cos(p), rho * std::sin(p), r * std::sin(t));
      s.MinDirection.insert(s.MinDirection.end(), { -std::sin(p), std::cos(p), 0.0 });
      s.Normal.insert(
        s.Normal.end(), { std::cos(t) * std::cos(p), std::cos(t) * std::sin(p), std::sin(t) });
      s.Anisotropy.push_back(1.0 - std::abs(std::cos(t) / rho) * r);
    }
  }
  auto id = [nu, nv](int i, int j)
  { return static_cast<Id>(((j + nv) % nv) * nu + (i + nu) % nu); };
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      AddGridQuad(s.Soup, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1),
        alternate && ((i + j) % 2 == 1));
    }
  }
  return s;
}

/**
 * Torus around z of nu x nv quads, as MakeTorus but not triangulated: point (i, j) has id
 * j nu + i, quad (i, j) = (i, j), (i+1, j), (i+1, j+1), (i, j+1), outward oriented. The
 * minimum curvature direction is the parallel (-sin p, cos p, 0) when R > 2r.
 */
inline PolygonSoup MakeQuadTorus(double R, double r, int nu, int nv)
{
  PolygonSoup soup;
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const double p = 2 * TestPi * i / nu, t = 2 * TestPi * j / nv, rho = R + r * std::cos(t);
      soup.AddPoint(rho * std::cos(p), rho * std::sin(p), r * std::sin(t));
    }
  }
  auto id = [nu, nv](int i, int j) { return static_cast<Id>((j % nv) * nu + i % nu); };
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      soup.AddFace(std::array<Id, 4>{ id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return soup;
}

/** Exact frame of the ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 at a point on it, from the
 * shape operator P H P / |grad F| of the implicit function. */
inline void EllipsoidFrame(const Eigen::Vector3d& x, const Eigen::Vector3d& axes,
  Eigen::Vector3d& minDir, Eigen::Vector3d& normal, double& anisotropy)
{
  const Eigen::Vector3d inv2 = axes.cwiseProduct(axes).cwiseInverse();
  const Eigen::Vector3d g = 2.0 * x.cwiseProduct(inv2);
  normal = g.normalized();
  const Eigen::Matrix3d proj = Eigen::Matrix3d::Identity() - normal * normal.transpose();
  const Eigen::Matrix3d shape = proj * Eigen::Matrix3d(2.0 * inv2.asDiagonal()) * proj / g.norm();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(shape);
  // Eigenvalues ascend; the normal has 0, the two tangent ones are positive.
  int tangent[2], k = 0;
  for (int i = 0; i < 3; ++i)
  {
    if (std::abs(eig.eigenvectors().col(i).dot(normal)) < 0.5 && k < 2)
    {
      tangent[k++] = i;
    }
  }
  const double k0 = std::abs(eig.eigenvalues()[tangent[0]]);
  const double k1 = std::abs(eig.eigenvalues()[tangent[1]]);
  minDir = eig.eigenvectors().col(k0 <= k1 ? tangent[0] : tangent[1]);
  anisotropy = std::abs(k1 - k0) / std::max(k0, k1);
}

/** Latitude-longitude ellipsoid with axes (a, b, c) along x, y, z: nu longitudes, nv - 1
 * rings of latitude and two poles; 2 nu (nv - 1) triangles. */
inline AnalyticSurface MakeEllipsoid(
  double a, double b, double c, int nu, int nv, double jitter = 0.0)
{
  AnalyticSurface s;
  const Eigen::Vector3d axes(a, b, c);
  Lcg rng;
  auto add = [&](double p, double t)
  {
    const Eigen::Vector3d x(
      a * std::cos(t) * std::cos(p), b * std::cos(t) * std::sin(p), c * std::sin(t));
    Eigen::Vector3d d, n;
    double an;
    EllipsoidFrame(x, axes, d, n, an);
    s.Soup.AddPoint(x[0], x[1], x[2]);
    s.MinDirection.insert(s.MinDirection.end(), { d[0], d[1], d[2] });
    s.Normal.insert(s.Normal.end(), { n[0], n[1], n[2] });
    s.Anisotropy.push_back(an);
  };
  for (int j = 1; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      add(2 * TestPi * (i + jitter * rng.Next()) / nu,
        TestPi * ((j + jitter * rng.Next()) / nv - 0.5));
    }
  }
  add(0.0, -0.5 * TestPi);
  add(0.0, 0.5 * TestPi);
  const Id south = static_cast<Id>(nu * (nv - 1)), north = south + 1;
  auto id = [nu](int i, int ring) { return static_cast<Id>((ring - 1) * nu + (i + nu) % nu); };
  for (int i = 0; i < nu; ++i)
  {
    s.Soup.AddFace(std::vector<Id>{ south, id(i + 1, 1), id(i, 1) });
    s.Soup.AddFace(std::vector<Id>{ north, id(i, nv - 1), id(i + 1, nv - 1) });
    for (int j = 1; j + 1 < nv; ++j)
    {
      AddGridQuad(s.Soup, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1), false);
    }
  }
  return s;
}

/**
 * Ellipsoid with axes (a, b, c) from an icosahedron subdivided `levels` times (20 4^levels
 * triangles) and scaled: nearly uniform triangles without the slivers of a latitude-
 * longitude grid, which bias the normal-covariance estimator.
 */
inline AnalyticSurface MakeIcoEllipsoid(double a, double b, double c, int levels)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> v = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 },
    { 0, -1, t }, { 0, 1, t }, { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 },
    { -t, 0, -1 }, { -t, 0, 1 } };
  std::vector<std::array<Id, 3>> f = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 },
    { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 },
    { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 },
    { 8, 6, 7 }, { 9, 8, 1 } };
  for (auto& x : v)
  {
    x.normalize();
  }
  for (int level = 0; level < levels; ++level)
  {
    std::map<std::pair<Id, Id>, Id> midpoint;
    auto mid = [&](Id i, Id j)
    {
      const auto key = std::make_pair(std::min(i, j), std::max(i, j));
      const auto found = midpoint.find(key);
      if (found != midpoint.end())
      {
        return found->second;
      }
      v.push_back((v[i] + v[j]).normalized());
      return midpoint[key] = static_cast<Id>(v.size() - 1);
    };
    std::vector<std::array<Id, 3>> next;
    for (const auto& tri : f)
    {
      const Id ab = mid(tri[0], tri[1]), bc = mid(tri[1], tri[2]), ca = mid(tri[2], tri[0]);
      next.push_back({ tri[0], ab, ca });
      next.push_back({ tri[1], bc, ab });
      next.push_back({ tri[2], ca, bc });
      next.push_back({ ab, bc, ca });
    }
    f.swap(next);
  }
  AnalyticSurface s;
  const Eigen::Vector3d axes(a, b, c);
  for (const auto& x : v)
  {
    const Eigen::Vector3d p = x.cwiseProduct(axes);
    Eigen::Vector3d d, n;
    double an;
    EllipsoidFrame(p, axes, d, n, an);
    s.Soup.AddPoint(p[0], p[1], p[2]);
    s.MinDirection.insert(s.MinDirection.end(), { d[0], d[1], d[2] });
    s.Normal.insert(s.Normal.end(), { n[0], n[1], n[2] });
    s.Anisotropy.push_back(an);
  }
  for (const auto& tri : f)
  {
    s.Soup.AddFace(tri);
  }
  return s;
}

/** Surface of the cube [0, n]^3 scaled to [0, 1]^3 as n x n outward quads per side. */
inline PolygonSoup MakeCube(int n)
{
  PolygonSoup soup;
  const int m = n + 1;
  std::vector<Id> index(static_cast<size_t>(m) * m * m, NoId);
  auto point = [&](int x, int y, int z)
  {
    Id& slot = index[(static_cast<size_t>(z) * m + y) * m + x];
    if (slot == NoId)
    {
      slot = soup.AddPoint(double(x) / n, double(y) / n, double(z) / n);
    }
    return slot;
  };
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = 0; side < 2; ++side)
    {
      for (int v = 0; v < n; ++v)
      {
        for (int u = 0; u < n; ++u)
        {
          Id q[4];
          const int du[4] = { 0, 1, 1, 0 }, dv[4] = { 0, 0, 1, 1 };
          for (int k = 0; k < 4; ++k)
          {
            int c[3];
            c[axis] = side * n;
            c[(axis + 1) % 3] = u + du[k];
            c[(axis + 2) % 3] = v + dv[k];
            q[k] = point(c[0], c[1], c[2]);
          }
          if (side == 0)
          {
            soup.AddFace(std::vector<Id>{ q[0], q[3], q[2], q[1] });
          }
          else
          {
            soup.AddFace(std::vector<Id>{ q[0], q[1], q[2], q[3] });
          }
        }
      }
    }
  }
  return soup;
}

/** n x n triangulated unit square in z = 0: flat, with a boundary. */
inline PolygonSoup MakeFlatGrid(int n)
{
  PolygonSoup soup;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      soup.AddPoint(double(i) / n, double(j) / n, 0.0);
    }
  }
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const Id a = j * (n + 1) + i;
      AddGridQuad(soup, a, a + 1, a + n + 2, a + n + 1, (i + j) % 2 == 1);
    }
  }
  return soup;
}

/** Open cylinder of radius r and height h around z (nu around, nv along): a bounded surface
 * whose minimum direction is the axis everywhere, boundary included. */
inline AnalyticSurface MakeOpenCylinder(double r, double h, int nu, int nv)
{
  AnalyticSurface s;
  for (int j = 0; j <= nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const double p = 2 * TestPi * i / nu;
      s.Soup.AddPoint(r * std::cos(p), r * std::sin(p), h * j / nv);
      s.MinDirection.insert(s.MinDirection.end(), { 0.0, 0.0, 1.0 });
      s.Normal.insert(s.Normal.end(), { std::cos(p), std::sin(p), 0.0 });
      s.Anisotropy.push_back(1.0);
    }
  }
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const Id a = j * nu + i, b = j * nu + (i + 1) % nu;
      AddGridQuad(s.Soup, a, b, b + nu, a + nu, (i + j) % 2 == 1);
    }
  }
  return s;
}

/** Points moved along the exact normal by up to +-fraction of the mean edge length (a fixed
 * seed: the same noisy surface in the tests and the benchmarks). */
inline AnalyticSurface Noisy(AnalyticSurface s, double fraction)
{
  double sum = 0.0;
  Id count = 0;
  for (Id f = 0; f < s.Soup.NumberOfFaces(); ++f)
  {
    for (Id c = s.Soup.Offsets[f]; c < s.Soup.Offsets[f + 1]; ++c)
    {
      const Id a = s.Soup.Connectivity[c];
      const Id b = s.Soup.Connectivity[c + 1 < s.Soup.Offsets[f + 1] ? c + 1 : s.Soup.Offsets[f]];
      sum +=
        (Eigen::Vector3d(&s.Soup.Points[3 * a]) - Eigen::Vector3d(&s.Soup.Points[3 * b])).norm();
      ++count;
    }
  }
  Lcg rng;
  rng.State = 12345;
  for (Id p = 0; p < s.Soup.NumberOfPoints(); ++p)
  {
    const double d = 2.0 * fraction * (sum / count) * rng.Next();
    for (int k = 0; k < 3; ++k)
    {
      s.Soup.Points[3 * p + k] += d * s.Normal[3 * p + k];
    }
  }
  return s;
}

/** Sign-free angle (radians) between two lines. */
inline double LineAngle(const double* a, const double* b)
{
  const Eigen::Vector3d u(a[0], a[1], a[2]), v(b[0], b[1], b[2]);
  const double c = std::abs(u.dot(v)) / (u.norm() * v.norm());
  return std::acos(std::min(1.0, c));
}

/** Value at fraction q in [0, 1] of the sorted values (nearest rank). */
inline double Quantile(std::vector<double> values, double q)
{
  if (values.empty())
  {
    return 0.0;
  }
  std::sort(values.begin(), values.end());
  const size_t k = static_cast<size_t>(std::llround(q * (values.size() - 1)));
  return values[k];
}

} // namespace testing
} // namespace curvaturecycles

#endif
