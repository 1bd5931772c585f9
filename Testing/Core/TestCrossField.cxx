// SPDX-License-Identifier: BSD-3-Clause
// CrossField (Knoppel et al. 2013, beyond paper Sec. 5): Poincare-Hopf on every test mesh
// and option value, an independent face-plane index oracle, the discrete Gauss-Bonnet of
// the connection, the analytic torus and ellipsoid (singularities at the umbilics, min
// direction accuracy against today's frame), outputs unit / tangent / orthogonal / finite,
// determinism across thread counts, the iterative solver against the direct one, and bad
// input (zero-area faces, isolated points, flat and isotropic components, invalid ones).
#include "CrossField.h"
#include "CurvatureTestMeshes.h"
#include "GeneratedMeshes.h"
#include "TestChecker.h"
#include "TestMeshes.h"
#include "TestThreads.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

using namespace curvaturecycles;
using namespace curvaturecycles::testing;
using Solver = CrossFieldOptions::SolverType;

namespace
{
constexpr double Deg = 180.0 / TestPi;

struct Run
{
  SurfaceMesh Mesh;
  CurvatureField Curvature;
  CrossField Field;
};

/** The field the way the pipeline will compute it: raw tensor, then the cross field. */
Run Compute(const PolygonSoup& soup, const CrossFieldOptions& options)
{
  Run r;
  r.Mesh = BuildSurfaceMesh(soup);
  CurvatureFrameOptions frame;
  frame.SmoothingIterations = 0;
  r.Curvature = ComputeCurvatureFrame(soup, frame);
  r.Field = ComputeCrossField(r.Mesh, r.Curvature, options);
  return r;
}

/** Poincare-Hopf from the face indices alone, against topology known independently:
 * real + virtual faces sum to 4 (2 - 2g); on closed components the real faces to 4 chi. */
void CheckPoincareHopf(
  Checker& check, const Run& r, const std::vector<int>& genus, const std::string& name)
{
  const SurfaceMesh& m = r.Mesh;
  std::vector<int> real(m.Components.size(), 0), virt(m.Components.size(), 0);
  for (Id f = 0; f < m.NumberOfFaces(); ++f)
  {
    (m.IsVirtualFace(f) ? virt : real)[m.FaceComponent[f]] += r.Field.FaceIndex[f];
  }
  for (size_t c = 0; c < m.Components.size(); ++c)
  {
    const ComponentInfo& ci = m.Components[c];
    const CrossFieldComponent& cc = r.Field.Components[c];
    const std::string what = name + " component " + std::to_string(c);
    if (!ci.Valid())
    {
      check(cc.Mode == CrossFieldMode::Skipped && real[c] == 0 && virt[c] == 0,
        what + ": invalid component skipped without indices");
      continue;
    }
    const int g = c < genus.size() ? genus[c] : static_cast<int>(ci.Genus);
    check(real[c] + virt[c] == 4 * (2 - 2 * g),
      what + ": indices sum to 4 (2 - 2g) = " + std::to_string(4 * (2 - 2 * g)) + ", got " +
        std::to_string(real[c]) + " + " + std::to_string(virt[c]));
    if (ci.BoundaryLoops == 0)
    {
      check(real[c] == 4 * static_cast<int>(ci.EulerCharacteristic), what + ": sum is 4 chi");
    }
    check(cc.IndexSum == real[c] && cc.BoundaryIndexSum == virt[c] &&
        cc.ExpectedIndexSum == 4 * (2 - 2 * g),
      what + ": component sums reported");
  }
}

/** Unit, tangent to the tensor's normal, orthogonal, finite; weights in [0, 1]. */
void CheckOutputs(Checker& check, const Run& r, const std::string& name)
{
  const CrossField& x = r.Field;
  int bad = 0;
  for (Id p = 0; p < r.Mesh.NumberOfPoints; ++p)
  {
    const Eigen::Vector3d a(&x.MinDirection[3 * p]), b(&x.MaxDirection[3 * p]);
    const Eigen::Vector3d n(&r.Curvature.Normals[3 * p]);
    const bool ok = a.allFinite() && b.allFinite() && std::abs(a.norm() - 1) < 1e-9 &&
      std::abs(b.norm() - 1) < 1e-9 && std::abs(a.dot(b)) < 1e-9 &&
      (r.Mesh.VertexComponent[p] == NoId ||
        (std::abs(a.dot(n)) < 1e-9 && std::abs(b.dot(n)) < 1e-9)) &&
      std::isfinite(x.FieldStrength[p]) && x.FieldStrength[p] >= 0 && x.AlignmentWeight[p] >= 0 &&
      x.AlignmentWeight[p] <= 1;
    bad += ok ? 0 : 1;
  }
  check(bad == 0, name + ": " + std::to_string(bad) + " points with a bad frame");
}

/** The option values every topological check runs with. */
std::vector<CrossFieldOptions> OptionGrid()
{
  std::vector<CrossFieldOptions> grid;
  for (double a : { 0.0, 0.05, 0.3, 0.9, 1.0 })
  {
    for (Solver s : { Solver::Cholesky, Solver::ConjugateGradient, Solver::Multigrid })
    {
      CrossFieldOptions o;
      o.FieldAlignment = a;
      o.Solver = s;
      grid.push_back(o);
    }
  }
  CrossFieldOptions o;
  o.IsotropyTolerance = 0.0;
  grid.push_back(o);
  o.IsotropyTolerance = 0.5;
  o.FlatTolerance = 1e-2;
  grid.push_back(o);
  o = CrossFieldOptions();
  o.FlatTolerance = 0.0;
  o.MaxPowerIterations = 1;
  o.FieldAlignment = 0.0;
  grid.push_back(o);
  o.MaxPowerIterations = 1000;
  o.PowerTolerance = 1e-12;
  o.SolverTolerance = 1e-3;
  grid.push_back(o);
  return grid;
}

struct NamedSoup
{
  std::string Name;
  PolygonSoup Soup;
  std::vector<int> Genus; ///< per component; empty: trust SurfaceMesh
};

std::vector<NamedSoup> AllMeshes()
{
  std::vector<NamedSoup> all;
  for (TestMesh& t : ValidTestMeshes())
  {
    all.push_back({ t.Name, t.Soup, t.Genus });
  }
  all.push_back({ "analytic torus", MakeTorus(2.0, 0.7, 42, 15).Soup, { 1 } });
  all.push_back({ "jittered torus", MakeTorus(2.0, 0.7, 42, 15, 0.3, true).Soup, { 1 } });
  all.push_back({ "ico ellipsoid", MakeIcoEllipsoid(2.0, 1.4, 1.0, 3).Soup, { 0 } });
  all.push_back({ "lat-long ellipsoid", MakeEllipsoid(2.0, 1.4, 1.0, 40, 20).Soup, { 0 } });
  all.push_back({ "icosphere", MakeIcoEllipsoid(1.0, 1.0, 1.0, 2).Soup, { 0 } });
  all.push_back({ "open cylinder", MakeOpenCylinder(1.0, 2.0, 24, 8).Soup, { 0 } });
  all.push_back({ "cube", MakeCube(4), { 0 } });
  all.push_back({ "flat grid", MakeFlatGrid(6), { 0 } });
  all.push_back({ "torus + Moebius band",
    Concatenate({ MakeTorus(2.0, 0.5, 24, 10).Soup, MoebiusBand(12) }), { 1, 0 } });
  all.push_back({ "Klein bottle", KleinBottle(8, 6), {} });
  return all;
}

void TestPoincareHopfEverywhere(Checker& check)
{
  int runs = 0;
  for (const NamedSoup& s : AllMeshes())
  {
    const std::vector<CrossFieldOptions> grid = OptionGrid();
    for (size_t i = 0; i < grid.size(); ++i)
    {
      const Run r = Compute(s.Soup, grid[i]);
      const std::string name = s.Name + " (options " + std::to_string(i) + ")";
      CheckPoincareHopf(check, r, s.Genus, name);
      CheckOutputs(check, r, name);
      ++runs;
    }
  }
  std::printf("Poincare-Hopf and outputs checked on %d runs\n", runs);
}

/** Wrap to (-pi, pi]. */
double WrapPi(double x)
{
  return x - 2 * TestPi * std::ceil((x - TestPi) / (2 * TestPi));
}

/**
 * Independent index of a real face: the 4-angles of the output min lines projected into
 * the face's plane, summed around it with each jump wrapped to (-pi, pi]. Returns false
 * when a jump is within 0.15 pi of the wrap (the two discretisations could round apart).
 */
bool FacePlaneIndex(const Run& r, Id f, int& index)
{
  const SurfaceMesh& m = r.Mesh;
  const Id b = m.FaceOffsets[f], e = m.FaceOffsets[f + 1];
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (Id h = b; h < e; ++h)
  {
    n += Eigen::Vector3d(&m.Points[3 * m.Origin(h)])
           .cross(Eigen::Vector3d(&m.Points[3 * m.Target(h)]));
  }
  n.normalize();
  const Eigen::Vector3d e1 =
    (Eigen::Vector3d(&m.Points[3 * m.Target(b)]) - Eigen::Vector3d(&m.Points[3 * m.Origin(b)]))
      .normalized();
  const Eigen::Vector3d e2 = n.cross(e1);
  double total = 0.0;
  bool clear = true;
  for (Id h = b; h < e; ++h)
  {
    const Eigen::Vector3d d0(&r.Field.MinDirection[3 * m.Origin(h)]);
    const Eigen::Vector3d d1(&r.Field.MinDirection[3 * m.Target(h)]);
    const double a0 = std::atan2(d0.dot(e2), d0.dot(e1)), a1 = std::atan2(d1.dot(e2), d1.dot(e1));
    const double jump = WrapPi(4 * (a1 - a0));
    clear = clear && std::abs(jump) < 0.85 * TestPi;
    total += jump;
  }
  index = static_cast<int>(std::lround(total / (2 * TestPi)));
  return clear;
}

void TestIndexOracle(Checker& check)
{
  const std::vector<std::pair<std::string, PolygonSoup>> meshes = {
    { "torus", MakeTorus(2.0, 0.7, 85, 30).Soup },
    { "jittered torus", MakeTorus(2.0, 0.7, 85, 30, 0.3, true).Soup },
    { "ico ellipsoid", MakeIcoEllipsoid(2.0, 1.4, 1.0, 4).Soup },
    { "lat-long ellipsoid", MakeEllipsoid(2.0, 1.4, 1.0, 140, 70).Soup },
  };
  Id singularCompared = 0;
  for (const auto& [name, soup] : meshes)
  {
    for (double a : { 0.0, 0.3, 1.0 })
    {
      CrossFieldOptions o;
      o.FieldAlignment = a;
      const Run r = Compute(soup, o);
      Id compared = 0, disagree = 0, singular = 0;
      for (Id f = 0; f < r.Mesh.NumberOfRealFaces; ++f)
      {
        int oracle = 0;
        if (FacePlaneIndex(r, f, oracle))
        {
          ++compared;
          disagree += oracle == r.Field.FaceIndex[f] ? 0 : 1;
          singular += oracle != 0 ? 1 : 0;
        }
      }
      const std::string what = name + " a=" + std::to_string(a);
      check(disagree == 0,
        what + ": " + std::to_string(disagree) +
          " faces whose index differs from the face-plane oracle");
      check(
        compared >= 0.99 * r.Mesh.NumberOfRealFaces, what + ": oracle decided on 99% of the faces");
      singularCompared += singular;
      std::printf("%s: oracle agrees on %d of %d faces (%d singular)\n", what.c_str(), compared,
        r.Mesh.NumberOfRealFaces, singular);
    }
  }
  check(singularCompared >= 20, "the oracle checked singular faces too");
}

/** Holonomy of the connection around face f: its corners' frame-angle turns minus the
 * polygon's flat angle sum. */
double FaceHolonomy(const SurfaceMesh& m, const CrossFieldFrames& fr, Id f)
{
  double k = -(m.FaceOffsets[f + 1] - m.FaceOffsets[f] - 2) * TestPi;
  for (Id h = m.FaceOffsets[f]; h < m.FaceOffsets[f + 1]; ++h)
  {
    k += fr.FrameAngle[m.RotateCcw(h)] - fr.FrameAngle[h] + 2 * TestPi * fr.FrameWraps[h];
  }
  return k;
}

/** The connection's curvature: on the unit sphere each face's holonomy is close to its
 * area (K = 1), on a plane exactly 0 away from the boundary. */
void TestHolonomyIsCurvature(Checker& check)
{
  const AnalyticSurface sphere = MakeIcoEllipsoid(1.0, 1.0, 1.0, 3);
  const SurfaceMesh m = BuildSurfaceMesh(sphere.Soup);
  const CrossFieldFrames fr = ComputeCrossFieldFrames(m, sphere.Normal, ParallelFor());
  double deviation = 0.0, area = 0.0;
  for (Id f = 0; f < m.NumberOfRealFaces; ++f)
  {
    const Eigen::Vector3d a(&m.Points[3 * m.FaceVertices[m.FaceOffsets[f]]]);
    const Eigen::Vector3d b(&m.Points[3 * m.FaceVertices[m.FaceOffsets[f] + 1]]);
    const Eigen::Vector3d c(&m.Points[3 * m.FaceVertices[m.FaceOffsets[f] + 2]]);
    const double af = 0.5 * (b - a).cross(c - a).norm();
    deviation += std::abs(FaceHolonomy(m, fr, f) - af);
    area += af;
  }
  std::printf("sphere: face holonomy vs area, mean relative deviation %.4f\n", deviation / area);
  check(deviation < 0.05 * area, "sphere: face holonomy is the face's curvature integral");
  const PolygonSoup grid = MakeFlatGrid(6);
  const SurfaceMesh g = BuildSurfaceMesh(grid);
  std::vector<double> up(3 * static_cast<size_t>(g.NumberOfPoints), 0.0);
  for (Id p = 0; p < g.NumberOfPoints; ++p)
  {
    up[3 * p + 2] = 1.0;
  }
  const CrossFieldFrames gf = ComputeCrossFieldFrames(g, up, ParallelFor());
  double worst = 0.0;
  for (Id f = 0; f < g.NumberOfRealFaces; ++f)
  {
    worst = std::max(worst, std::abs(FaceHolonomy(g, gf, f)));
  }
  check(worst < 1e-12, "plane: the connection is flat");
}

/** The connection: one wrapping corner per vertex, increasing frame angles, and the
 * holonomy of the faces summing to 2 pi chi (discrete Gauss-Bonnet). */
void TestConnection(Checker& check)
{
  TestHolonomyIsCurvature(check);
  for (const NamedSoup& s : AllMeshes())
  {
    const SurfaceMesh m = BuildSurfaceMesh(s.Soup);
    const CurvatureField curv = ComputeCurvatureFrame(s.Soup, CurvatureFrameOptions());
    const CrossFieldFrames fr = ComputeCrossFieldFrames(m, curv.Normals, ThreadedFor(2));
    std::vector<int> wraps(m.NumberOfPoints, 0);
    for (Id h = 0; h < m.NumberOfHalfEdges(); ++h)
    {
      wraps[m.Origin(h)] += fr.FrameWraps[h];
    }
    std::vector<double> holonomy(m.Components.size(), 0.0);
    for (Id f = 0; f < m.NumberOfFaces(); ++f)
    {
      if (!m.Components[m.FaceComponent[f]].Valid())
      {
        continue;
      }
      holonomy[m.FaceComponent[f]] += FaceHolonomy(m, fr, f);
    }
    for (size_t c = 0; c < m.Components.size(); ++c)
    {
      const ComponentInfo& ci = m.Components[c];
      if (ci.Valid())
      {
        const double chi = static_cast<double>(ci.EulerCharacteristic + ci.BoundaryLoops);
        check(std::abs(holonomy[c] - 2 * TestPi * chi) < 1e-8,
          s.Name + ": face holonomies sum to 2 pi chi of the capped surface");
      }
    }
    bool oneWrap = true;
    for (Id v = 0; v < m.NumberOfPoints; ++v)
    {
      const Id c = m.VertexComponent[v];
      oneWrap = oneWrap && (c == NoId || !m.Components[c].Valid() || wraps[v] == 1);
    }
    check(oneWrap, s.Name + ": every vertex frame wraps at exactly one corner");
  }
}

/** Centroid of a face. */
Eigen::Vector3d FaceCenter(const SurfaceMesh& m, Id f)
{
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (Id h = m.FaceOffsets[f]; h < m.FaceOffsets[f + 1]; ++h)
  {
    c += Eigen::Vector3d(&m.Points[3 * m.Origin(h)]);
  }
  return c / (m.FaceOffsets[f + 1] - m.FaceOffsets[f]);
}

double MeanEdgeLength(const SurfaceMesh& m)
{
  double sum = 0.0;
  for (Id e = 0; e < m.NumberOfEdges(); ++e)
  {
    sum += m.EdgeLength(e);
  }
  return sum / std::max<Id>(1, m.NumberOfEdges());
}

/** The ellipsoid (2, 1.4, 1) has 4 umbilics in the xz-plane; the aligned cross field must
 * put exactly two quarter-turn singularities near each (an umbilic of the curvature lines
 * has index 1/2), nothing elsewhere. */
void CheckEllipsoidSingularities(Checker& check, const Run& r, const std::string& name)
{
  const double a = 2.0, b = 1.4, c = 1.0;
  const double ux = a * std::sqrt((a * a - b * b) / (a * a - c * c));
  const double uz = c * std::sqrt((b * b - c * c) / (a * a - c * c));
  const double radius = 3.0 * MeanEdgeLength(r.Mesh);
  int perUmbilic[4] = { 0, 0, 0, 0 }, far = 0, negative = 0;
  for (Id f = 0; f < r.Mesh.NumberOfRealFaces; ++f)
  {
    const int index = r.Field.FaceIndex[f];
    if (index == 0)
    {
      continue;
    }
    negative += index < 0 ? 1 : 0;
    const Eigen::Vector3d x = FaceCenter(r.Mesh, f);
    int nearest = -1;
    for (int k = 0; k < 4; ++k)
    {
      const Eigen::Vector3d u((k & 1) ? ux : -ux, 0.0, (k & 2) ? uz : -uz);
      nearest = (x - u).norm() < radius ? k : nearest;
    }
    (nearest < 0 ? far : perUmbilic[nearest]) += nearest < 0 ? 1 : index;
  }
  check(r.Field.Components[0].SingularFaces == 8 && negative == 0 && far == 0,
    name + ": 8 singular faces of index +1, all within 3 edges of an umbilic (got " +
      std::to_string(r.Field.Components[0].SingularFaces) + ", " + std::to_string(far) + " far)");
  for (int k = 0; k < 4; ++k)
  {
    check(perUmbilic[k] == 2, name + ": each umbilic carries +2 quarter turns");
  }
}

void TestTorusAndEllipsoid(Checker& check)
{
  CrossFieldOptions smoothest;
  smoothest.FieldAlignment = 0.0;
  smoothest.MaxPowerIterations = 1000;
  // Thin torus: the smoothest cross field has no singularity. On the fat one (r = 0.7) the
  // relaxed (non-unit) energy is lower with +-1 pairs where the parallels curve most.
  const Run thin = Compute(MakeTorus(2.0, 0.3, 85, 20).Soup, smoothest);
  check(thin.Field.Components[0].Converged && thin.Field.Components[0].SingularFaces == 0,
    "thin torus: the smoothest field converges and has no singularity");
  const Run fat = Compute(MakeTorus(2.0, 0.7, 85, 30).Soup, smoothest);
  int notUnit = 0;
  for (Id f = 0; f < fat.Mesh.NumberOfRealFaces; ++f)
  {
    notUnit += std::abs(fat.Field.FaceIndex[f]) > 1 ? 1 : 0;
  }
  std::printf("fat torus, smoothest field: %d singular faces, eigenvalue %.4f\n",
    fat.Field.Components[0].SingularFaces, fat.Field.Components[0].Eigenvalue);
  check(notUnit == 0 && fat.Field.Components[0].IndexSum == 0, "fat torus: +-1 pairs only");
  for (double a : { CrossFieldOptions().FieldAlignment, 1.0 })
  {
    CrossFieldOptions o;
    o.FieldAlignment = a;
    for (const AnalyticSurface& t :
      { MakeTorus(2.0, 0.7, 85, 30), MakeTorus(2.0, 0.7, 85, 30, 0.3, true) })
    {
      const Run r = Compute(t.Soup, o);
      check(r.Field.Components[0].Mode == CrossFieldMode::Aligned &&
          r.Field.Components[0].SingularFaces == 0,
        "aligned torus field has no singularity (a = " + std::to_string(a) + ")");
    }
  }
  const Run ico = Compute(MakeIcoEllipsoid(2.0, 1.4, 1.0, 4).Soup, CrossFieldOptions());
  CheckEllipsoidSingularities(check, ico, "ico ellipsoid");
  const Run latlong = Compute(MakeEllipsoid(2.0, 1.4, 1.0, 140, 70).Soup, CrossFieldOptions());
  CheckEllipsoidSingularities(check, latlong, "lat-long ellipsoid");
  const Run sphere = Compute(MakeIcoEllipsoid(1.0, 1.0, 1.0, 3).Soup, CrossFieldOptions());
  int positive = 0;
  for (int index : sphere.Field.FaceIndex)
  {
    positive += index > 0 ? 1 : 0;
  }
  check(sphere.Field.Components[0].Mode == CrossFieldMode::Isotropic &&
      sphere.Field.Diagnostics.IsotropicComponents.Count == 1 &&
      sphere.Field.Components[0].SingularFaces == 8 && positive == 8,
    "sphere: isotropic, smoothest field with 8 quarter-turn singularities (a cube's corners)");
}

/** Median and 90th percentile of the min direction error (degrees) over the points of
 * exact anisotropy (|k_max| - |k_min|) / |k_max| >= 0.2, as BenchCurvatureAccuracy. */
std::pair<double, double> Errors(const AnalyticSurface& s, const std::vector<double>& dirs)
{
  std::vector<double> e;
  for (Id p = 0; p < s.Soup.NumberOfPoints(); ++p)
  {
    if (s.Anisotropy[p] >= 0.2)
    {
      e.push_back(LineAngle(&dirs[3 * p], &s.MinDirection[3 * p]) * Deg);
    }
  }
  return { Quantile(e, 0.5), Quantile(e, 0.9) };
}

void TestAccuracy(Checker& check)
{
  struct Case
  {
    std::string Name;
    AnalyticSurface Surface;
    double MedianFactor, P90Factor; ///< allowed ratio to today's smoothed frame
  };
  // Measured (Testing/Benchmarks/README.md, "Cross field"): better than today on the tori;
  // on the ellipsoids the anisotropy weighting smooths more near the umbilics.
  const std::vector<Case> cases = {
    { "torus", MakeTorus(2.0, 0.7, 85, 30), 1.0, 1.0 },
    { "jittered torus", MakeTorus(2.0, 0.7, 85, 30, 0.3, true), 1.0, 1.0 },
    { "ico ellipsoid", MakeIcoEllipsoid(2.0, 1.4, 1.0, 4), 1.25, 4.5 },
    { "lat-long ellipsoid", MakeEllipsoid(2.0, 1.4, 1.0, 140, 70), 1.1, 1.5 },
  };
  for (const Case& c : cases)
  {
    const Run r = Compute(c.Surface.Soup, CrossFieldOptions());
    const CurvatureField today = ComputeCurvatureFrame(c.Surface.Soup, CurvatureFrameOptions());
    const auto field = Errors(c.Surface, r.Field.MinDirection);
    const auto base = Errors(c.Surface, today.MinDirection);
    std::printf("%s: field median %.4f p90 %.4f, today %.4f %.4f degrees\n", c.Name.c_str(),
      field.first, field.second, base.first, base.second);
    check(field.first <= c.MedianFactor * base.first && field.second <= c.P90Factor * base.second,
      c.Name + ": min direction error within the measured bound of today's");
    // FieldAlignment 1 reproduces the tensor's own min direction wherever it decides.
    CrossFieldOptions exact;
    exact.FieldAlignment = 1.0;
    const Run one = Compute(c.Surface.Soup, exact);
    double worst = 0.0;
    for (Id p = 0; p < c.Surface.Soup.NumberOfPoints(); ++p)
    {
      if (one.Field.AlignmentWeight[p] > 0.05)
      {
        worst = std::max(
          worst, LineAngle(&one.Field.MinDirection[3 * p], &one.Curvature.MinDirection[3 * p]));
      }
    }
    // 1e-5 degrees: the acos in LineAngle cannot resolve less than ~1e-8 radians.
    check(worst * Deg < 1e-5, c.Name + ": FieldAlignment 1 is the tensor's own direction");
  }
}

/** Noise robustness: on an ellipsoid with 10% normal noise, the default field has fewer
 * singularities than today's 3-pass Laplacian field (its indices counted the same way: at
 * FieldAlignment 1 the cross field reproduces a given field) and a smaller error. */
void TestNoise(Checker& check)
{
  const AnalyticSurface noisy = Noisy(MakeIcoEllipsoid(2.0, 1.4, 1.0, 4), 0.1);
  const Run r = Compute(noisy.Soup, CrossFieldOptions());
  const CurvatureField today = ComputeCurvatureFrame(noisy.Soup, CurvatureFrameOptions());
  CrossFieldOptions reproduce;
  reproduce.FieldAlignment = 1.0;
  const CrossField todayField = ComputeCrossField(r.Mesh, today, reproduce);
  const auto field = Errors(noisy, r.Field.MinDirection);
  const auto base = Errors(noisy, today.MinDirection);
  std::printf("noisy ellipsoid: %d singular faces (today %d), error median %.3f p90 %.3f "
              "(today %.3f %.3f)\n",
    r.Field.Components[0].SingularFaces, todayField.Components[0].SingularFaces, field.first,
    field.second, base.first, base.second);
  check(r.Field.Components[0].SingularFaces < todayField.Components[0].SingularFaces,
    "noisy ellipsoid: fewer singularities than today's field");
  check(field.first < base.first, "noisy ellipsoid: smaller median error than today's field");
}

/** The generated shapes of Testing/Meshes (closed, bounded, nested components): Poincare-
 * Hopf for three alignments; the noisy pretzels twirl no more than the clean ones; the
 * catalog ellipsoid's singularities sit at its marked umbilics. */
void TestGeneratedShapes(Checker& check)
{
  const char* names[] = { "pretzel2-3k", "pretzel3-3k", "trefoil", "torus-bumps", "animal",
    "pretzel2-bounded", "trefoil-bounded", "torus-in-sphere", "multi-tuning" };
  for (const char* name : names)
  {
    const GeneratedMesh g = MakeGeneratedMesh(*FindMeshCase(name));
    for (double a : { 0.0, CrossFieldOptions().FieldAlignment, 1.0 })
    {
      CrossFieldOptions o;
      o.FieldAlignment = a;
      const Run r = Compute(g.Soup, o);
      CheckPoincareHopf(check, r, g.Genus, std::string(name) + " a=" + std::to_string(a));
      CheckOutputs(check, r, name);
    }
  }
  for (const char* name : { "pretzel2-3k", "pretzel3-3k", "pretzel2-12k" })
  {
    const Run clean = Compute(MakeGeneratedMesh(*FindMeshCase(name)).Soup, CrossFieldOptions());
    const Run noisy = Compute(
      MakeGeneratedMesh(*FindMeshCase(std::string(name) + "-noise")).Soup, CrossFieldOptions());
    const Id a = clean.Field.Components[0].SingularFaces,
             b = noisy.Field.Components[0].SingularFaces;
    std::printf("%s: %d singular faces clean, %d with 10%% noise\n", name, a, b);
    check(b <= a + 4, std::string(name) + ": noise adds at most 4 singular faces");
  }
  const GeneratedMesh e = MakeGeneratedMesh(*FindMeshCase("ellipsoid"));
  const Run r = Compute(e.Soup, CrossFieldOptions());
  const double radius = 3.0 * MeanEdgeLength(r.Mesh);
  int far = 0, total = 0;
  for (Id f = 0; f < r.Mesh.NumberOfRealFaces; ++f)
  {
    if (r.Field.FaceIndex[f] == 0)
    {
      continue;
    }
    total += r.Field.FaceIndex[f];
    double nearest = 1e30;
    for (size_t k = 0; k + 2 < e.MarkedPoints.size(); k += 3)
    {
      nearest =
        std::min(nearest, (FaceCenter(r.Mesh, f) - Eigen::Vector3d(&e.MarkedPoints[k])).norm());
    }
    far += nearest > radius ? 1 : 0;
  }
  check(e.MarkedPoints.size() == 12 && far == 0 && total == 8,
    "catalog ellipsoid: every singularity within 3 edges of a marked umbilic");
}

bool SameField(const CrossField& a, const CrossField& b)
{
  return a.MinDirection == b.MinDirection && a.MaxDirection == b.MaxDirection &&
    a.FaceIndex == b.FaceIndex && a.FieldStrength == b.FieldStrength;
}

void TestDeterminismAndSolvers(Checker& check)
{
  const std::vector<std::pair<std::string, PolygonSoup>> meshes = {
    { "torus", MakeTorus(2.0, 0.7, 85, 30).Soup },
    { "ico ellipsoid", MakeIcoEllipsoid(2.0, 1.4, 1.0, 3).Soup },
    { "genus-3 plate", GenusPlate(3, true, 7) },
    { "multi-component", ValidTestMeshes()[9].Soup },
  };
  for (const auto& [name, soup] : meshes)
  {
    for (double a : { 0.0, CrossFieldOptions().FieldAlignment })
    {
      CrossFieldOptions o;
      o.FieldAlignment = a;
      const Run serial = Compute(soup, o);
      check(SameField(serial.Field, Compute(soup, o).Field), name + ": same result twice");
      for (int threads : { 2, 3 })
      {
        CrossFieldOptions t = o;
        t.For = ThreadedFor(threads);
        check(SameField(serial.Field, Compute(soup, t).Field),
          name + ": same result on " + std::to_string(threads) + " threads");
      }
    }
  }
  // The iterative solver against the direct one, on generic geometry: the symmetric box
  // plates have edges whose jump is exactly half a turn, where a last-digit difference
  // moves a singularity to the neighbouring face (both satisfy Poincare-Hopf).
  for (const AnalyticSurface& s : { MakeTorus(2.0, 0.7, 85, 30, 0.3, true),
         MakeIcoEllipsoid(2.0, 1.4, 1.0, 3), Noisy(MakeIcoEllipsoid(2.0, 1.4, 1.0, 4), 0.1) })
  {
    for (Solver iterative : { Solver::ConjugateGradient, Solver::Multigrid })
    {
      CrossFieldOptions cg, ldlt;
      cg.Solver = iterative;
      ldlt.Solver = Solver::Cholesky;
      const Run a = Compute(s.Soup, cg), b = Compute(s.Soup, ldlt);
      double worst = 0.0;
      for (Id p = 0; p < a.Mesh.NumberOfPoints; ++p)
      {
        worst =
          std::max(worst, LineAngle(&a.Field.MinDirection[3 * p], &b.Field.MinDirection[3 * p]));
      }
      check(a.Field.FaceIndex == b.Field.FaceIndex && worst * Deg < 0.01,
        std::string(iterative == Solver::Multigrid ? "multigrid" : "Jacobi") +
          " conjugate gradient and Cholesky agree (indices, directions within 0.01 deg) on " +
          std::to_string(a.Mesh.NumberOfRealFaces) + " faces");
    }
  }
}

void TestZeroAreaAndIsolated(Checker& check)
{
  PolygonSoup soup = MakeTorus(2.0, 0.7, 24, 10).Soup;
  // Point 1 onto point 0: the two triangles on their edge get zero area.
  for (int k = 0; k < 3; ++k)
  {
    soup.Points[3 + k] = soup.Points[k];
  }
  const Id firstIsolated = soup.AddPoint(5, 5, 5);
  soup.AddPoint(6, 5, 5);
  soup.AddPoint(7, 5, 5);
  const Run r = Compute(soup, CrossFieldOptions());
  CheckPoincareHopf(check, r, { 1 }, "torus with zero-area faces");
  CheckOutputs(check, r, "torus with zero-area faces");
  const CrossFieldDiagnostics& d = r.Field.Diagnostics;
  check(d.ZeroAreaFaces.Count == 2 && d.ZeroAreaFaces.FirstId >= 0, "2 zero-area faces counted");
  check(d.IsolatedPoints.Count == 3 && d.IsolatedPoints.FirstId == firstIsolated,
    "3 isolated points counted, first id reported");
  check(!d.Describe().empty(), "diagnostics describe the problems");
}

void TestFlatAndInvalid(Checker& check)
{
  const Run flat = Compute(MakeFlatGrid(8), CrossFieldOptions());
  check(flat.Field.Components[0].Mode == CrossFieldMode::Isotropic &&
      flat.Field.Diagnostics.FlatPoints.Count == flat.Mesh.NumberOfPoints &&
      flat.Field.Diagnostics.IsotropicComponents.Count == 1,
    "flat grid: every point flat, the component gets the smoothest field");
  CheckOutputs(check, flat, "flat grid");
  const Run mixed = Compute(
    Concatenate({ MakeTorus(2.0, 0.5, 24, 10).Soup, MoebiusBand(12) }), CrossFieldOptions());
  check(mixed.Field.Diagnostics.SkippedComponents.Count == 1 &&
      mixed.Field.Diagnostics.SkippedComponents.FirstId == 1 &&
      mixed.Field.Components[0].Mode == CrossFieldMode::Aligned,
    "torus + Moebius band: the band is skipped, the torus aligned");
  CheckOutputs(check, mixed, "torus + Moebius band");
  PolygonSoup broken = MakeTorus(2.0, 0.5, 24, 10).Soup;
  broken.Points[7] = std::nan("");
  const Run nonFinite = Compute(broken, CrossFieldOptions());
  check(nonFinite.Field.Components[0].Mode == CrossFieldMode::Skipped,
    "a non-finite point skips its component");
  CheckOutputs(check, nonFinite, "torus with a NaN point");
  const SurfaceMesh m = BuildSurfaceMesh(MakeTorus(2.0, 0.5, 24, 10).Soup);
  const CrossField wrong = ComputeCrossField(m, CurvatureField(), CrossFieldOptions());
  check(!wrong.Diagnostics.Problem.empty() &&
      wrong.MinDirection.size() == 3 * static_cast<size_t>(m.NumberOfPoints) &&
      std::all_of(wrong.FaceIndex.begin(), wrong.FaceIndex.end(), [](int i) { return i == 0; }),
    "a curvature field of the wrong size is a reported problem, not a crash");
  const CrossField empty =
    ComputeCrossField(BuildSurfaceMesh(PolygonSoup()), CurvatureField(), CrossFieldOptions());
  check(empty.MinDirection.empty() && empty.Components.empty(), "empty mesh: empty field");
}

void TestBadInput(Checker& check)
{
  TestZeroAreaAndIsolated(check);
  TestFlatAndInvalid(check);
}

} // namespace

int main()
{
  Checker check;
  TestConnection(check);
  TestPoincareHopfEverywhere(check);
  TestIndexOracle(check);
  TestTorusAndEllipsoid(check);
  TestAccuracy(check);
  TestNoise(check);
  TestGeneratedShapes(check);
  TestDeterminismAndSolvers(check);
  TestBadInput(check);
  return check.Result("TestCrossField");
}
