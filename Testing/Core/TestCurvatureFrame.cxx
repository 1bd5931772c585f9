// SPDX-License-Identifier: BSD-3-Clause
// Unit test of CurvatureFrame (paper Sec. 5): both estimators against the exact principal
// directions of a torus and an ellipsoid, a valid frame (finite, unit, tangent, orthogonal)
// on sharp features, boundaries, flat regions and bad input, and the smoothing's effect.
#include "CurvatureFrame.h"
#include "CurvatureTestMeshes.h"
#include "EdgeWeighting.h"
#include "PrepareSurface.h"
#include "SurfaceMesh.h"
#include "TestChecker.h"
#include "TestMeshes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <vector>

using namespace curvaturecycles;
using namespace curvaturecycles::testing;
using Estimator = CurvatureFrameOptions::Estimator;

namespace
{
Checker check;

double Dot(const double* a, const double* b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/** Worst violation of: finite, unit Min/Max/Normal, Min and Max tangent and orthogonal. */
double FrameDefect(const CurvatureField& f)
{
  double worst = 0.0;
  for (size_t p = 0; p < f.Turbulence.size(); ++p)
  {
    const double *a = &f.MinDirection[3 * p], *b = &f.MaxDirection[3 * p];
    const double* n = &f.Normals[3 * p];
    const double defects[] = { std::abs(Dot(a, a) - 1), std::abs(Dot(b, b) - 1),
      std::abs(Dot(n, n) - 1), std::abs(Dot(a, n)), std::abs(Dot(b, n)), std::abs(Dot(a, b)) };
    for (double d : defects)
    {
      worst = std::isfinite(d) ? std::max(worst, d) : std::numeric_limits<double>::infinity();
    }
    for (double v : { f.MinCurvature[p], f.MaxCurvature[p], f.Turbulence[p] })
    {
      worst = std::isfinite(v) ? worst : std::numeric_limits<double>::infinity();
    }
  }
  return worst;
}

/** Angle errors (degrees) of the minimum direction where the surface is anisotropic. */
std::vector<double> MinDirectionErrors(
  const AnalyticSurface& s, const CurvatureField& f, double minAnisotropy)
{
  std::vector<double> errors;
  for (Id p = 0; p < s.Soup.NumberOfPoints(); ++p)
  {
    if (s.Anisotropy[p] >= minAnisotropy)
    {
      errors.push_back(LineAngle(&f.MinDirection[3 * p], &s.MinDirection[3 * p]) * 180 / TestPi);
    }
  }
  return errors;
}

CurvatureField Frame(const PolygonSoup& soup, Estimator method, int iterations = 3)
{
  CurvatureFrameOptions options;
  options.Method = method;
  options.SmoothingIterations = iterations;
  return ComputeCurvatureFrame(soup, options);
}

/** What each estimator must reach on an analytic surface (degrees of the min direction). */
struct EstimatorBounds
{
  double TensorMedian;
  double TensorP90;
  double CovarianceMedian;
};

/**
 * Both estimators on `s` (Sec. 5 and Rusinkiewicz's tensor): valid frames, the min direction
 * within `bounds` where the anisotropy is at least `minAnisotropy`, and the tensor nearer
 * the exact directions than the paper's covariance. Returns the tensor's frame.
 */
CurvatureField CheckEstimators(
  const std::string& name, const AnalyticSurface& s, double minAnisotropy, EstimatorBounds bounds)
{
  const CurvatureField tensor = Frame(s.Soup, Estimator::CurvatureTensor);
  const CurvatureField covariance = Frame(s.Soup, Estimator::NormalCovariance);
  check(FrameDefect(tensor) < 1e-9, name + " tensor frame valid", FrameDefect(tensor));
  check(FrameDefect(covariance) < 1e-9, name + " covariance frame valid", FrameDefect(covariance));
  const auto et = MinDirectionErrors(s, tensor, minAnisotropy);
  const auto ec = MinDirectionErrors(s, covariance, minAnisotropy);
  check(Quantile(et, 0.5) < bounds.TensorMedian, name + " tensor median error", Quantile(et, 0.5));
  check(Quantile(et, 0.9) < bounds.TensorP90, name + " tensor p90 error", Quantile(et, 0.9));
  check(Quantile(ec, 0.5) < bounds.CovarianceMedian, name + " covariance median error",
    Quantile(ec, 0.5));
  check(Quantile(et, 0.5) < Quantile(ec, 0.5), "tensor beats covariance on the " + name);
  return tensor;
}

void TestTorus()
{
  const double R = 2.0, r = 0.7;
  const AnalyticSurface torus = MakeTorus(R, r, 85, 30);
  const CurvatureField tensor = CheckEstimators("torus", torus, 0.0, { 1.0, 2.0, 10.0 });
  // Principal values: cos t / (R + r cos t) along the parallel, 1 / r along the meridian.
  std::vector<double> minErr, maxErr;
  for (Id p = 0; p < torus.Soup.NumberOfPoints(); ++p)
  {
    const double *x = &torus.Soup.Points[3 * p], *n = &torus.Normal[3 * p];
    const double cosT = (n[0] * x[0] + n[1] * x[1]) / std::hypot(x[0], x[1]);
    minErr.push_back(std::abs(tensor.MinCurvature[p] - cosT / (R + r * cosT)));
    maxErr.push_back(std::abs(tensor.MaxCurvature[p] - 1.0 / r));
  }
  check(Quantile(minErr, 0.9) < 0.05, "torus MinCurvature", Quantile(minErr, 0.9));
  check(Quantile(maxErr, 0.9) < 0.05, "torus MaxCurvature", Quantile(maxErr, 0.9));
  check(tensor.FlatOrUmbilic.Count == 0 && tensor.Twirls.Count == 0, "torus has no hubs");
}

void TestEllipsoid()
{
  const AnalyticSurface ell = MakeIcoEllipsoid(2.0, 1.4, 1.0, 4);
  const CurvatureField tensor = CheckEstimators("ellipsoid", ell, 0.2, { 1.0, 3.0, 10.0 });
  // The four umbilics are found, and every hub sits near one (Sec. 5 twirls).
  Id hubs = 0;
  for (Id p = 0; p < ell.Soup.NumberOfPoints(); ++p)
  {
    if (tensor.Singular[p])
    {
      check(ell.Anisotropy[p] < 0.3, "ellipsoid hub away from an umbilic", ell.Anisotropy[p]);
      ++hubs;
    }
  }
  check(hubs >= 4, "ellipsoid: hubs at the four umbilics", hubs);
}

void TestSmoothingAndOrientation()
{
  // On a jittered mesh the raw covariance field is noisy; Sec. 5 smoothing must reduce it.
  const AnalyticSurface torus = MakeTorus(2.0, 0.7, 85, 30, 0.3, true);
  const auto raw = MinDirectionErrors(torus, Frame(torus.Soup, Estimator::NormalCovariance, 0), 0);
  const auto smooth =
    MinDirectionErrors(torus, Frame(torus.Soup, Estimator::NormalCovariance, 5), 0);
  check(Quantile(smooth, 0.5) < 0.7 * Quantile(raw, 0.5), "smoothing reduces the error",
    Quantile(smooth, 0.5));
  // Minimum means smaller |k|: reversing every face must not swap the two fields.
  PolygonSoup flipped = torus.Soup;
  for (Id f = 0; f < flipped.NumberOfFaces(); ++f)
  {
    std::reverse(flipped.Connectivity.begin() + flipped.Offsets[f],
      flipped.Connectivity.begin() + flipped.Offsets[f + 1]);
  }
  const CurvatureField a = Frame(torus.Soup, Estimator::CurvatureTensor);
  const CurvatureField b = Frame(flipped, Estimator::CurvatureTensor);
  double worst = 0.0;
  for (Id p = 0; p < torus.Soup.NumberOfPoints(); ++p)
  {
    worst = std::max(worst, LineAngle(&a.MinDirection[3 * p], &b.MinDirection[3 * p]));
    worst = std::max(worst, std::abs(a.MinCurvature[p] + b.MinCurvature[p]));
  }
  check(worst < 1e-6, "orientation-independent minimum direction", worst);
}

void TestParallelMatchesSerial()
{
  const AnalyticSurface ell = MakeIcoEllipsoid(2.0, 1.4, 1.0, 3);
  CurvatureFrameOptions options;
  const CurvatureField serial = ComputeCurvatureFrame(ell.Soup, options);
  options.For = [](Id n, const std::function<void(Id, Id)>& body)
  {
    for (Id begin = 0; begin < n; begin += 97) // uneven chunks, reversed order
    {
      const Id b = n - std::min<Id>(n, begin + 97), e = n - begin;
      body(b, e);
    }
  };
  const CurvatureField chunked = ComputeCurvatureFrame(ell.Soup, options);
  check(serial.MinDirection == chunked.MinDirection && serial.Singular == chunked.Singular &&
      serial.Turbulence == chunked.Turbulence,
    "partitioned loops give identical results");
}

void TestSharpFeaturesAndFlat()
{
  const int n = 6;
  const PolygonSoup cube = MakeCube(n);
  for (Estimator method : { Estimator::NormalCovariance, Estimator::CurvatureTensor })
  {
    const CurvatureField f = Frame(cube, method);
    check(FrameDefect(f) < 1e-9, "cube frame valid", FrameDefect(f));
    // Points on a cube edge, not at a corner: the minimum direction runs along the edge.
    for (Id p = 0; p < cube.NumberOfPoints(); ++p)
    {
      const double* x = &cube.Points[3 * p];
      int onFaces = 0, freeAxis = -1;
      for (int k = 0; k < 3; ++k)
      {
        const bool bound = std::abs(x[k]) < 1e-12 || std::abs(x[k] - 1) < 1e-12;
        onFaces += bound;
        freeAxis = bound ? freeAxis : k;
      }
      if (onFaces == 2 && x[freeAxis] > 1.5 / n && x[freeAxis] < 1 - 1.5 / n)
      {
        check(std::abs(f.MinDirection[3 * p + freeAxis]) > 0.999, "cube edge direction",
          f.MinDirection[3 * p + freeAxis]);
      }
      // Two grid steps from every edge all the faces that enter the estimate are coplanar.
      bool inner = onFaces == 1;
      for (int k = 0; k < 3; ++k)
      {
        inner = inner && (x[k] == 0 || x[k] == 1 || (x[k] > 1.5 / n && x[k] < 1 - 1.5 / n));
      }
      if (inner)
      {
        check(f.Singular[p] & SingularFlat, "cube face interior is flat", p);
      }
    }
    const PolygonSoup grid = MakeFlatGrid(8);
    const CurvatureField g = Frame(grid, method);
    check(FrameDefect(g) < 1e-9, "flat grid frame valid", FrameDefect(g));
    check(
      g.FlatOrUmbilic.Count == grid.NumberOfPoints(), "flat grid all flat", g.FlatOrUmbilic.Count);
    for (Id p = 0; p < grid.NumberOfPoints(); ++p)
    {
      check(std::abs(g.Normals[3 * p + 2]) > 1 - 1e-12, "flat grid normal");
      check(std::abs(g.MinCurvature[p]) < 1e-9 && std::abs(g.MaxCurvature[p]) < 1e-9,
        "flat grid zero curvature");
    }
  }
}

void TestBoundary()
{
  const AnalyticSurface cyl = MakeOpenCylinder(1.0, 3.0, 48, 30);
  const CurvatureField f = Frame(cyl.Soup, Estimator::CurvatureTensor);
  check(FrameDefect(f) < 1e-9, "cylinder frame valid", FrameDefect(f));
  const auto e = MinDirectionErrors(cyl, f, 0.0); // boundary rows included
  check(Quantile(e, 1.0) < 3.0, "cylinder worst error incl. boundary < 3 deg", Quantile(e, 1.0));
  check(f.Twirls.Count == 0 && f.FlatOrUmbilic.Count == 0, "cylinder has no hubs");
}

void TestBadInput()
{
  PolygonSoup soup = MakeTorus(2.0, 0.7, 20, 10).Soup;
  const Id firstNew = soup.NumberOfPoints();
  soup.AddPoint(5, 5, 5); // isolated
  const Id nanPoint = soup.AddPoint(std::nan(""), 0, 0);
  const Id degenerateFace = soup.NumberOfFaces();
  soup.AddFace(std::vector<Id>{ 0, 1, 1 });        // zero area
  soup.AddFace(std::vector<Id>{ 2, 3 });           // fewer than 3 points
  soup.AddFace(std::vector<Id>{ 4, 5, nanPoint }); // touches the NaN point
  soup.AddPoint(6, 6, 6);                          // a second isolated point
  for (Estimator method : { Estimator::NormalCovariance, Estimator::CurvatureTensor })
  {
    const CurvatureField f = Frame(soup, method);
    check(FrameDefect(f) < 1e-9, "bad input: frame finite and valid", FrameDefect(f));
    check(f.Isolated.Count == 2 && f.Isolated.FirstId == firstNew, "isolated count and id");
    check(f.NonFinitePoints.Count == 1 && f.NonFinitePoints.FirstId == nanPoint, "NaN point");
    check(f.DegenerateFaces.Count == 3 && f.DegenerateFaces.FirstId == degenerateFace,
      "degenerate faces", f.DegenerateFaces.Count);
    check(f.InvalidPoints.Count == 3, "invalid points", f.InvalidPoints.Count);
    check(f.Singular[nanPoint] & SingularInvalid, "NaN point marked invalid");
  }
}

void TestNonManifold()
{
  // A fin (a third face on an edge of the torus) and a bow tie (two faces meeting at one
  // new point only, out of the surface): finite, valid frames everywhere.
  PolygonSoup soup = MakeTorus(2.0, 0.7, 20, 10).Soup;
  const Id tip = soup.AddPoint(2.7, 0.0, 1.5);
  soup.AddFace(std::vector<Id>{ 0, 1, tip });
  const Id c = soup.AddPoint(0, 0, 3), a0 = soup.AddPoint(1, 0, 3.5), a1 = soup.AddPoint(1, 1, 3.5),
           b0 = soup.AddPoint(-1, 0, 2.5), b1 = soup.AddPoint(-1, -1, 2.5);
  soup.AddFace(std::vector<Id>{ c, a0, a1 });
  soup.AddFace(std::vector<Id>{ c, b0, b1 });
  for (Estimator method : { Estimator::NormalCovariance, Estimator::CurvatureTensor })
  {
    const CurvatureField f = Frame(soup, method);
    check(FrameDefect(f) < 1e-9, "non-manifold: frame valid", FrameDefect(f));
    check(f.InvalidPoints.Count == 0, "non-manifold points are usable", f.InvalidPoints.Count);
  }
}

void TestAdjacency()
{
  const PolygonSoup soup = MakeCube(2);
  const VertexFaces vf = BuildVertexFaces(soup);
  const VertexNeighbors vn = BuildVertexNeighbors(soup);
  // Brute force: scan all faces for every point.
  for (Id p = 0; p < soup.NumberOfPoints(); ++p)
  {
    std::vector<Id> faces, neighbors;
    for (Id f = 0; f < soup.NumberOfFaces(); ++f)
    {
      const Id b = soup.Offsets[f], n = soup.Offsets[f + 1] - b;
      for (Id i = 0; i < n; ++i)
      {
        if (soup.Connectivity[b + i] == p)
        {
          faces.push_back(f);
          neighbors.push_back(soup.Connectivity[b + (i + 1) % n]);
          neighbors.push_back(soup.Connectivity[b + (i + n - 1) % n]);
        }
      }
    }
    std::sort(neighbors.begin(), neighbors.end());
    neighbors.erase(std::unique(neighbors.begin(), neighbors.end()), neighbors.end());
    check(std::vector<Id>(vf.Faces.begin() + vf.Offsets[p], vf.Faces.begin() + vf.Offsets[p + 1]) ==
        faces,
      "vertex faces match brute force");
    check(std::vector<Id>(vn.Neighbors.begin() + vn.Offsets[p],
            vn.Neighbors.begin() + vn.Offsets[p + 1]) == neighbors,
      "vertex neighbours match brute force");
  }
}

/** Neighbours on bad input (repeated points, out-of-range ids, a point listed twice, a
 * one-point face) against the side-bucketing oracle: every side (a, b) with a != b and both
 * ids valid makes a and b neighbours. */
void TestAdjacencyOnBadInput()
{
  PolygonSoup soup;
  for (int i = 0; i < 8; ++i)
  {
    soup.AddPoint(i, i % 3, 0.5 * i);
  }
  soup.AddFace(std::vector<Id>{ 0, 1, 2 });
  soup.AddFace(std::vector<Id>{ 2, 1, 3 });
  soup.AddFace(std::vector<Id>{ 3, 3, 4 });
  soup.AddFace(std::vector<Id>{ 4, 5, 99 });
  soup.AddFace(std::vector<Id>{ 5 });
  soup.AddFace(std::vector<Id>{ 0, 2, 0, 6 });
  soup.AddFace(std::vector<Id>{ 6, -3, 7, 5 });
  const Id np = soup.NumberOfPoints();
  std::vector<std::vector<Id>> oracle(np);
  for (Id f = 0; f < soup.NumberOfFaces(); ++f)
  {
    const Id b = soup.Offsets[f], n = soup.Offsets[f + 1] - b;
    for (Id i = 0; i < n; ++i)
    {
      const Id x = soup.Connectivity[b + i], y = soup.Connectivity[b + (i + 1) % n];
      if (x != y && x >= 0 && x < np && y >= 0 && y < np)
      {
        oracle[x].push_back(y);
        oracle[y].push_back(x);
      }
    }
  }
  const VertexNeighbors vn = BuildVertexNeighbors(soup);
  check(static_cast<Id>(vn.Offsets.size()) == np + 1, "one neighbour row per point");
  for (Id p = 0; p < np && static_cast<Id>(vn.Offsets.size()) == np + 1; ++p)
  {
    std::vector<Id>& want = oracle[p];
    std::sort(want.begin(), want.end());
    want.erase(std::unique(want.begin(), want.end()), want.end());
    check(std::vector<Id>(
            vn.Neighbors.begin() + vn.Offsets[p], vn.Neighbors.begin() + vn.Offsets[p + 1]) == want,
      "neighbours on bad input match the side oracle", p);
  }
}
CurvatureField OptimalFrame(const PolygonSoup& soup, Estimator method, double alignment)
{
  CurvatureFrameOptions options;
  options.Method = method;
  options.FieldSmoothing = CurvatureFrameOptions::Smoothing::GloballyOptimal;
  options.CrossField.FieldAlignment = alignment;
  return ComputeCurvatureFrame(soup, options);
}

/** V - E + F of a soup, counted from scratch: used points, unique sides, faces. */
long long EulerCharacteristicOracle(const PolygonSoup& soup)
{
  std::set<Id> points(soup.Connectivity.begin(), soup.Connectivity.end());
  std::set<std::pair<Id, Id>> sides;
  for (Id f = 0; f < soup.NumberOfFaces(); ++f)
  {
    const Id b = soup.Offsets[f], n = soup.Offsets[f + 1] - b;
    for (Id i = 0; i < n; ++i)
    {
      const Id u = soup.Connectivity[b + i], v = soup.Connectivity[b + (i + 1) % n];
      sides.insert({ std::min(u, v), std::max(u, v) });
    }
  }
  return static_cast<long long>(points.size()) - static_cast<long long>(sides.size()) +
    soup.NumberOfFaces();
}

/**
 * FieldSmoothing GloballyOptimal (issue 12): a valid frame on every test mesh, estimator and
 * alignment; Poincare-Hopf exactly (closed meshes: the face indices sum to 4 chi, chi
 * counted independently; bounded ones: with the boundary loops' indices, 4 sum (2 - 2g));
 * Singular marks exactly the corners of the faces of non-zero index.
 */
void TestGloballyOptimalIndices()
{
  std::vector<TestMesh> meshes = ValidTestMeshes();
  meshes.push_back({ "analytic torus", MakeTorus(2.0, 0.7, 42, 15).Soup, { 1 }, { 0 } });
  meshes.push_back({ "ellipsoid", MakeIcoEllipsoid(2.0, 1.4, 1.0, 3).Soup, { 0 }, { 0 } });
  for (const TestMesh& m : meshes)
  {
    long long capped = 0;
    bool closed = true;
    for (size_t c = 0; c < m.Genus.size(); ++c)
    {
      capped += 4 * (2 - 2 * m.Genus[c]);
      closed = closed && m.BoundaryLoops[c] == 0;
    }
    for (Estimator method : { Estimator::CurvatureTensor, Estimator::NormalCovariance })
    {
      for (double alignment : { 0.0, 0.3, 1.0 })
      {
        const CurvatureField f = OptimalFrame(m.Soup, method, alignment);
        check(FrameDefect(f) < 1e-9, "optimal frame valid", FrameDefect(f));
        check(f.SingularityIndex.size() == static_cast<size_t>(m.Soup.NumberOfFaces()),
          "one index per face");
        long long sum = 0;
        std::vector<std::uint8_t> corner(m.Soup.NumberOfPoints(), 0);
        for (Id face = 0; face < m.Soup.NumberOfFaces(); ++face)
        {
          sum += f.SingularityIndex[face];
          for (Id k = m.Soup.Offsets[face]; k < m.Soup.Offsets[face + 1]; ++k)
          {
            corner[m.Soup.Connectivity[k]] |= f.SingularityIndex[face] != 0 ? 1 : 0;
          }
        }
        check(sum == f.IndexSum, "IndexSum is the sum of the face indices", double(sum));
        check(sum + f.BoundaryIndexSum == capped, "Poincare-Hopf with the boundary loops",
          double(sum + f.BoundaryIndexSum - capped));
        if (closed)
        {
          check(sum == 4 * EulerCharacteristicOracle(m.Soup), "Poincare-Hopf: 4 chi", double(sum));
        }
        bool marks = true;
        for (Id p = 0; p < m.Soup.NumberOfPoints(); ++p)
        {
          marks = marks && ((f.Singular[p] & SingularIndex) != 0) == (corner[p] != 0);
          marks = marks && !(f.Singular[p] & (SingularTwirl | SingularFlat));
        }
        check(marks, "Singular marks the corners of singular faces only");
        if (!marks || sum + f.BoundaryIndexSum != capped)
        {
          std::printf("  on %s, alignment %g\n", m.Name.c_str(), alignment);
        }
      }
    }
  }
  // Laplacian smoothing writes no index.
  check(
    Frame(MakeTorus(2.0, 0.7, 42, 15).Soup, Estimator::CurvatureTensor).SingularityIndex.empty(),
    "Laplacian: no SingularityIndex");
}

/** GloballyOptimal on the analytic torus R = 2, r = 0.7: the field follows the exact
 * principal directions (parallels and meridians), and the torus needs no singularity
 * (chi = 0: the smooth field has none), with the curvature values along the new lines. */
void TestGloballyOptimalTorus()
{
  const AnalyticSurface torus = MakeTorus(2.0, 0.7, 85, 30);
  const CurvatureField f = OptimalFrame(torus.Soup, Estimator::CurvatureTensor, 0.3);
  const std::vector<double> e = MinDirectionErrors(torus, f, 0.2);
  check(Quantile(e, 0.5) < 1.0, "optimal torus median error < 1 deg", Quantile(e, 0.5));
  check(Quantile(e, 0.9) < 2.0, "optimal torus p90 error < 2 deg", Quantile(e, 0.9));
  check(f.IndexSingular.Count == 0, "optimal torus: no singular point", f.IndexSingular.Count);
  double worst = 0.0;
  for (Id p = 0; p < torus.Soup.NumberOfPoints(); ++p)
  {
    // k along a parallel at distance rho from the axis: cos(v) / rho; along a meridian 1/r.
    const double* x = &torus.Soup.Points[3 * p];
    const double rho = std::sqrt(x[0] * x[0] + x[1] * x[1]);
    const double cosV = (rho - 2.0) / 0.7;
    worst = std::max(worst, std::abs(std::abs(f.MaxCurvature[p]) - 1.0 / 0.7) * 0.7);
    worst = std::max(worst, std::abs(std::abs(f.MinCurvature[p]) - std::abs(cosV / rho)) * 0.7);
  }
  check(worst < 0.1, "optimal torus curvature values", worst);
}
/** Issue 12, bad input: a component without anisotropy anywhere (the unit sphere) gets the
 * smoothest field, a note, and every point flat, so that its direction weights are all hubs
 * (HubWeight); an anisotropic component (the torus) keeps its weights. */
void TestGloballyOptimalIsotropic()
{
  const PolygonSoup sphere = MakeIcoEllipsoid(1.0, 1.0, 1.0, 3).Soup;
  const CurvatureField f = OptimalFrame(sphere, Estimator::CurvatureTensor, 0.3);
  Id flat = 0;
  for (std::uint8_t s : f.Singular)
  {
    flat += (s & SingularFlat) ? 1 : 0;
  }
  check(f.FieldSummary.Computed && f.FieldSummary.Components.size() == 1 &&
      f.FieldSummary.Components[0].Mode == "isotropic",
    "sphere: the cross field reports an isotropic component");
  check(flat == sphere.NumberOfPoints(), "sphere: every point flat", flat);
  bool noted = false;
  for (const std::string& n : f.FieldNotes)
  {
    noted = noted || n.find("1 components without anisotropy (first: component 0)") == 0;
  }
  check(noted, "sphere: the note gives the count and the first component");
  EdgeWeightOptions w;
  w.HubWeight = 0.0;
  const EdgeWeights sides = ComputeEdgeWeights(sphere, f.MinDirection, f.Singular, w);
  check(std::all_of(sides.Weights.begin(), sides.Weights.end(), [](double x) { return x == 0.0; }),
    "sphere: every side a hub (HubWeight)");
  const CurvatureField t =
    OptimalFrame(MakeTorus(2.0, 0.7, 42, 15).Soup, Estimator::CurvatureTensor, 0.3);
  Id torusFlat = 0;
  for (std::uint8_t s : t.Singular)
  {
    torusFlat += (s & SingularFlat) ? 1 : 0;
  }
  check(t.FieldSummary.Components[0].Mode == "aligned" && torusFlat == 0,
    "torus: aligned, no point flat", torusFlat);
}
/** Every output array of two frames, bit for bit. */
bool SameFrame(const CurvatureField& a, const CurvatureField& b)
{
  return a.MinDirection == b.MinDirection && a.MaxDirection == b.MaxDirection &&
    a.Normals == b.Normals && a.MinCurvature == b.MinCurvature &&
    a.MaxCurvature == b.MaxCurvature && a.Turbulence == b.Turbulence && a.Singular == b.Singular &&
    a.SingularityIndex == b.SingularityIndex && a.IndexSum == b.IndexSum &&
    a.BoundaryIndexSum == b.BoundaryIndexSum && a.FieldNotes == b.FieldNotes;
}

/** GloballyOptimal with the caller's half-edge mesh (the chain passes its prepared one, so
 * the mesh is not built twice): the same frame as without it; a mesh of another soup is not
 * used (the frame is still the soup's own). */
void TestGloballyOptimalGivenMesh()
{
  std::vector<TestMesh> meshes = ValidTestMeshes();
  const PolygonSoup other = MakeTorus(2.0, 0.7, 42, 15).Soup;
  const SurfaceMesh otherMesh = BuildSurfaceMesh(other);
  for (const TestMesh& m : meshes)
  {
    CurvatureFrameOptions options;
    options.FieldSmoothing = CurvatureFrameOptions::Smoothing::GloballyOptimal;
    const CurvatureField alone = ComputeCurvatureFrame(m.Soup, options);
    const PreparedSurface prepared = PrepareSurface(m.Soup, PrepareOptions());
    check(SameFrame(alone, ComputeCurvatureFrame(m.Soup, options, &prepared.Mesh)),
      ("prepared mesh gives the same frame: " + m.Name).c_str());
    check(SameFrame(alone, ComputeCurvatureFrame(m.Soup, options, &otherMesh)),
      ("a mesh of another soup is not used: " + m.Name).c_str());
  }
}
} // namespace

int main()
{
  TestTorus();
  TestEllipsoid();
  TestSmoothingAndOrientation();
  TestParallelMatchesSerial();
  TestSharpFeaturesAndFlat();
  TestBoundary();
  TestBadInput();
  TestNonManifold();
  TestAdjacency();
  TestAdjacencyOnBadInput();
  TestGloballyOptimalIndices();
  TestGloballyOptimalTorus();
  TestGloballyOptimalIsotropic();
  TestGloballyOptimalGivenMesh();
  return check.Result("TestCurvatureFrame");
}
