// SPDX-License-Identifier: BSD-3-Clause
// The globally smooth cross field (Filters/Core/CrossField.h, issue 12): accuracy of its
// minimum direction on the analytic surfaces of BenchCurvatureAccuracy against today's
// 3-pass Laplacian frame, singularities by index on clean and noisy surfaces (today's field
// counted the same way), and the time of the field on the ~500k-face benchmark mesh.
//
// Usage:
//   BenchCrossField                 accuracy and noise tables, then the timing
//   BenchCrossField --accuracy      the analytic tables only
//   BenchCrossField --meshes [SET]  the generated shapes of Testing/Meshes (SET: tuning, the
//                                   default, or held-out), clean and with 10% normal noise,
//                                   against the exact directions of their implicit surfaces
//   BenchCrossField --timing [MESH] the timing only: MESH is a mesh of BenchMeshes.h (default
//                                   genus4), a Testing/Meshes case (bracket-486k, or
//                                   CASE:FACES such as pretzel3-50k:500000) or a FILE.off
//   BenchCrossField --cholesky      the timing also with the direct solver (slow)
//   BenchCrossField --jacobi        the timing also with the Jacobi-preconditioned CG
//   BenchCrossField --alignment A   the timing at FieldAlignment A (0: the smoothest field,
//                                   one Cholesky factor and inverse power iteration)
//   BenchCrossField --write MESH FILE.off  writes a timing MESH (as above) as an OFF file,
//                                   e.g. genus4 for the command-line benchmark
//   BenchCrossField --tolerances [MESH]  the field's quality and cost against SolverTolerance:
//                                   CG iterations, CPU, singular faces, Poincare-Hopf sum,
//                                   the anisotropy-weighted angle to the raw tensor, and the
//                                   angle to the field solved to 1e-9
//   BenchCrossField --smoke         CTest: a tiny mesh, Poincare-Hopf and identical results
//                                   on 1 and 2 threads; no time asserted
// The loops are partitioned by vtkSMPTools, as the VTK filters will do.
#include "BenchCommon.h"
#include "BenchMeshes.h"
#include "CrossField.h"
#include "CurvatureTestMeshes.h"
#include "GeneratedMeshes.h"
#include "MeshFileParsing.h"
#include "MeshFiles.h"
#include "ShapeLibrary.h" // the implicit functions behind the catalog (exact frames)

#include <vtkSMPTools.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

using namespace curvaturecycles;
using namespace curvaturecycles::testing;

namespace
{
constexpr double Deg = 180.0 / TestPi;

struct Errors
{
  double Median, P90;
};

/** Min-direction error (degrees) over the points of exact anisotropy >= 0.2. */
Errors Measure(const AnalyticSurface& s, const std::vector<double>& dirs)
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

struct Case
{
  std::string Label;
  AnalyticSurface Surface;
};

std::vector<Case> Cases()
{
  std::vector<Case> cases;
  const int torusSizes[3][2] = { { 42, 15 }, { 85, 30 }, { 170, 60 } };
  for (const auto& nm : torusSizes)
  {
    cases.push_back({ "torus, grid", MakeTorus(2.0, 0.7, nm[0], nm[1]) });
  }
  for (const auto& nm : torusSizes)
  {
    cases.push_back({ "torus, jittered 0.3", MakeTorus(2.0, 0.7, nm[0], nm[1], 0.3, true) });
  }
  for (int level = 3; level <= 5; ++level)
  {
    cases.push_back({ "ellipsoid, icosphere", MakeIcoEllipsoid(2.0, 1.4, 1.0, level) });
  }
  cases.push_back({ "ellipsoid, lat-long 140 x 70", MakeEllipsoid(2.0, 1.4, 1.0, 140, 70) });
  cases.push_back({ "torus 85 x 30, noise 10%", Noisy(MakeTorus(2.0, 0.7, 85, 30), 0.1) });
  cases.push_back(
    { "ellipsoid level 4, noise 10%", Noisy(MakeIcoEllipsoid(2.0, 1.4, 1.0, 4), 0.1) });
  cases.push_back(
    { "ellipsoid level 5, noise 10%", Noisy(MakeIcoEllipsoid(2.0, 1.4, 1.0, 5), 0.1) });
  return cases;
}

/** One table row per surface and field: today's frame, then the cross field at each
 * FieldAlignment; singular faces counted by index for both (at FieldAlignment 1 the cross
 * field reproduces a given field, so today's field gets the same count). */
void AccuracyTable()
{
  const std::vector<double> alignments = { 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0 };
  std::printf("Minimum-direction error in degrees over the points of exact anisotropy >= 0.2; "
              "singular = real faces of non-zero index.\n\n");
  std::printf(
    "| surface | faces | field | median | p90 | singular |\n|---|---:|---|---:|---:|---:|\n");
  for (const Case& c : Cases())
  {
    const SurfaceMesh mesh = BuildSurfaceMesh(c.Surface.Soup);
    CurvatureFrameOptions raw;
    raw.SmoothingIterations = 0;
    const CurvatureField tensor = ComputeCurvatureFrame(c.Surface.Soup, raw);
    const CurvatureField today = ComputeCurvatureFrame(c.Surface.Soup, CurvatureFrameOptions());
    CrossFieldOptions reproduce;
    reproduce.FieldAlignment = 1.0;
    const CrossField todayField = ComputeCrossField(mesh, today, reproduce);
    const Errors t = Measure(c.Surface, today.MinDirection);
    std::printf("| %s | %d | today (3 Laplacian passes) | %.3f | %.3f | %d |\n", c.Label.c_str(),
      mesh.NumberOfRealFaces, t.Median, t.P90, todayField.Components[0].SingularFaces);
    for (double a : alignments)
    {
      CrossFieldOptions o;
      o.FieldAlignment = a;
      const CrossField x = ComputeCrossField(mesh, tensor, o);
      const Errors e = Measure(c.Surface, x.MinDirection);
      std::printf("| %s | %d | cross field, alignment %.2f%s | %.3f | %.3f | %d |\n",
        c.Label.c_str(), mesh.NumberOfRealFaces, a,
        a == CrossFieldOptions().FieldAlignment ? " (default)" : "", e.Median, e.P90,
        x.Components[0].SingularFaces);
    }
  }
}

/** Exact minimum direction and anisotropy (|k_max| - |k_min|) / |k_max| of the level set
 * of f through x, from the shape operator P H P / |grad f| (central differences, step h). */
void ExactFrame(const std::function<double(const Eigen::Vector3d&)>& f, const Eigen::Vector3d& x,
  double h, Eigen::Vector3d& minDir, double& anisotropy)
{
  Eigen::Vector3d g;
  Eigen::Matrix3d hess;
  const double f0 = f(x);
  for (int i = 0; i < 3; ++i)
  {
    const Eigen::Vector3d ei = h * Eigen::Vector3d::Unit(i);
    const double fp = f(x + ei), fm = f(x - ei);
    g[i] = (fp - fm) / (2 * h);
    hess(i, i) = (fp - 2 * f0 + fm) / (h * h);
    for (int j = 0; j < i; ++j)
    {
      const Eigen::Vector3d ej = h * Eigen::Vector3d::Unit(j);
      hess(i, j) = hess(j, i) =
        (f(x + ei + ej) - f(x + ei - ej) - f(x - ei + ej) + f(x - ei - ej)) / (4 * h * h);
    }
  }
  const Eigen::Vector3d n = g.normalized();
  const Eigen::Matrix3d proj = Eigen::Matrix3d::Identity() - n * n.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(proj * hess * proj / g.norm());
  int t[2], k = 0;
  for (int i = 0; i < 3 && k < 2; ++i)
  {
    if (std::abs(eig.eigenvectors().col(i).dot(n)) < 0.5)
    {
      t[k++] = i;
    }
  }
  const double k0 = std::abs(eig.eigenvalues()[t[0]]), k1 = std::abs(eig.eigenvalues()[t[1]]);
  minDir = eig.eigenvectors().col(k0 <= k1 ? t[0] : t[1]);
  anisotropy = std::max(k0, k1) > 0 ? std::abs(k1 - k0) / std::max(k0, k1) : 0.0;
}

/** The implicit shape of a catalog case, by the name's prefix. */
bool ShapeOf(const std::string& name, ImplicitShape& shape)
{
  const std::vector<std::pair<std::string, ImplicitShape (*)()>> shapes = { { "pretzel2-uneven",
                                                                              Pretzel2Uneven },
    { "pretzel3-bent", Pretzel3Bent }, { "pretzel2", Pretzel2 }, { "pretzel3", Pretzel3 },
    { "two-trefoils", TwoTrefoils }, { "trefoil", Trefoil }, { "torus-bumps", TorusBumps },
    { "animal", Animal }, { "eight", Eight }, { "elephant", Elephant } };
  for (const auto& [prefix, make] : shapes)
  {
    if (name.rfind(prefix, 0) == 0)
    {
      shape = make();
      return true;
    }
  }
  if (name == "ellipsoid")
  {
    shape = Ellipsoid(2.0, 1.4, 1.0);
    return true;
  }
  return false;
}

/** The clean mesh of a case as an AnalyticSurface: exact frames at its points. */
AnalyticSurface ExactSurface(const GeneratedMesh& g, const ImplicitShape& shape)
{
  AnalyticSurface s;
  s.Soup = g.Soup;
  const Eigen::Vector3d extent = shape.Surface.Upper - shape.Surface.Lower;
  const double h = 1e-4 * extent.norm();
  for (Id p = 0; p < g.Soup.NumberOfPoints(); ++p)
  {
    Eigen::Vector3d d;
    double a = 0.0;
    ExactFrame(shape.Surface.Value, Eigen::Vector3d(&g.Soup.Points[3 * p]), h, d, a);
    s.MinDirection.insert(s.MinDirection.end(), { d[0], d[1], d[2] });
    s.Anisotropy.push_back(a);
  }
  s.Normal.assign(s.MinDirection.size(), 0.0);
  return s;
}

/** One row per field on one mesh (its points carry the exact frames of `exact`). */
void MeshRows(const std::string& label, const PolygonSoup& soup, const AnalyticSurface& exact)
{
  const SurfaceMesh mesh = BuildSurfaceMesh(soup);
  CurvatureFrameOptions raw;
  raw.SmoothingIterations = 0;
  const CurvatureField tensor = ComputeCurvatureFrame(soup, raw);
  const CurvatureField today = ComputeCurvatureFrame(soup, CurvatureFrameOptions());
  CrossFieldOptions reproduce;
  reproduce.FieldAlignment = 1.0;
  Id needed = 0, todaySingular = 0;
  const CrossField todayField = ComputeCrossField(mesh, today, reproduce);
  for (const CrossFieldComponent& c : todayField.Components)
  {
    needed += std::abs(c.ExpectedIndexSum);
    todaySingular += c.SingularFaces;
  }
  const Errors t = Measure(exact, today.MinDirection);
  std::printf("| %s | %d | %d | today | %.2f | %.2f | %d |\n", label.c_str(),
    mesh.NumberOfRealFaces, needed, t.Median, t.P90, todaySingular);
  for (double a : { 0.05, 0.1, 0.2, 0.3, 0.5, 1.0 })
  {
    CrossFieldOptions o;
    o.FieldAlignment = a;
    const CrossField x = ComputeCrossField(mesh, tensor, o);
    Id singular = 0;
    for (const CrossFieldComponent& c : x.Components)
    {
      singular += c.SingularFaces;
    }
    const Errors e = Measure(exact, x.MinDirection);
    std::printf("| %s | %d | %d | %.2f%s | %.2f | %.2f | %d |\n", label.c_str(),
      mesh.NumberOfRealFaces, needed, a,
      a == CrossFieldOptions().FieldAlignment ? " (default)" : "", e.Median, e.P90, singular);
  }
}

/** Generated shapes of one set, clean and with 10% normal noise (same connectivity: the
 * noise moves the clean mesh's points), against the exact frames at the clean points. */
void MeshTable(MeshSet set)
{
  std::printf("\n%s shapes of Testing/Meshes: min-direction error (degrees) against the exact "
              "frame of the implicit surface at the clean mesh's points of exact anisotropy "
              ">= 0.2; needed = |sum of indices| (quarter turns) Poincare-Hopf imposes; "
              "singular = real faces of non-zero index.\n\n"
              "| mesh | faces | needed | field (alignment) | median | p90 | singular |\n"
              "|---|---:|---:|---|---:|---:|---:|\n",
    MeshSetName(set));
  for (const MeshCase& c : MeshCatalog())
  {
    ImplicitShape shape;
    const bool noisyTwin = c.Name.size() > 6 && c.Name.compare(c.Name.size() - 6, 6, "-noise") == 0;
    if (c.Set != set || noisyTwin || c.Name.find("bounded") != std::string::npos ||
      !ShapeOf(c.Name, shape))
    {
      continue;
    }
    MeshRequest clean;
    clean.Noise = 0.0;
    const GeneratedMesh g = MakeGeneratedMesh(c, clean);
    const AnalyticSurface exact = ExactSurface(g, shape);
    MeshRows(c.Name, g.Soup, exact);
    MeshRequest noisy;
    noisy.Noise = 0.1;
    MeshRows(c.Name + ", noise 10%", MakeGeneratedMesh(c, noisy).Soup, exact);
  }
}

/** FNV-1a of the field's bytes (min directions, face indices): equal fingerprints on 1 and
 * 2 threads, and before and after a change that must not move a bit. */
unsigned long long Fingerprint(const CrossField& x)
{
  unsigned long long h = 1469598103934665603ull;
  auto add = [&h](const void* data, size_t bytes)
  {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < bytes; ++i)
    {
      h = (h ^ p[i]) * 1099511628211ull;
    }
  };
  add(x.MinDirection.data(), x.MinDirection.size() * sizeof(double));
  add(x.FaceIndex.data(), x.FaceIndex.size() * sizeof(int));
  return h;
}

struct Timing
{
  double Wall = 1e30, Cpu = 1e30;
};

/** Calls of ComputeCrossField: the first (cold: its arrays are fresh pages) and the best
 * of `runs` (wall and process CPU milliseconds). */
void TimeField(const SurfaceMesh& mesh, const CurvatureField& tensor, const CrossFieldOptions& o,
  int runs, CrossField& out, Timing& cold, Timing& best)
{
  for (int r = 0; r < runs; ++r)
  {
    const double c0 = bench::ProcessCpuMs();
    const auto t0 = std::chrono::steady_clock::now();
    out = CrossField();
    out = ComputeCrossField(mesh, tensor, o);
    const double wall =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = bench::ProcessCpuMs() - c0;
    if (r == 0)
    {
      cold = { wall, cpu };
    }
    best.Wall = std::min(best.Wall, wall);
    best.Cpu = std::min(best.Cpu, cpu);
  }
}

/** The timing mesh: a FILE.off, a Testing/Meshes case (CASE or CASE:FACES, e.g.
 * bracket-486k, pretzel3-50k:500000) or a mesh of BenchMeshes.h (genus4, the default). */
bench::BenchMesh TimingMesh(const std::string& name)
{
  bench::BenchMesh b;
  b.Name = name;
  if (name.size() > 4 && name.compare(name.size() - 4, 4, ".off") == 0)
  {
    std::ifstream in(name, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ParseError error;
    if (!in || !ParseOff(text, b.Soup, error))
    {
      std::fprintf(stderr, "BenchCrossField: cannot read %s\n", name.c_str());
      std::exit(1);
    }
    b.Genus = -1; // not known: the table prints the mesh's own
    return b;
  }
  const size_t colon = name.find(':');
  if (const MeshCase* c = FindMeshCase(name.substr(0, colon)))
  {
    MeshRequest request;
    request.Faces = colon == std::string::npos ? 0 : std::atol(name.c_str() + colon + 1);
    GeneratedMesh g = MakeGeneratedMesh(*c, request);
    b.Soup = std::move(g.Soup);
    b.Genus = g.Genus.empty() ? -1 : g.Genus[0];
    return b;
  }
  return bench::MakeBenchMesh(name);
}

/** ComputeCrossField's inputs for a timing mesh: its half-edge mesh and raw (unsmoothed) tensor. */
struct FieldInputs
{
  bench::BenchMesh Bench;
  SurfaceMesh Mesh;
  CurvatureField Tensor;
};

FieldInputs PrepareFieldInputs(const std::string& name)
{
  FieldInputs in;
  in.Bench = TimingMesh(name);
  in.Mesh = BuildSurfaceMesh(in.Bench.Soup);
  CurvatureFrameOptions raw;
  raw.SmoothingIterations = 0;
  raw.For = bench::SMPFor;
  in.Tensor = ComputeCurvatureFrame(in.Bench.Soup, raw);
  return in;
}

std::string SolverName(CrossFieldOptions::SolverType s)
{
  switch (s)
  {
    case CrossFieldOptions::SolverType::Cholesky:
      return "Cholesky";
    case CrossFieldOptions::SolverType::ConjugateGradient:
      return "Jacobi CG";
    default:
      return "multigrid CG";
  }
}

void TimingTable(const std::string& name, bool cholesky, double alignment, bool jacobi)
{
  const FieldInputs in = PrepareFieldInputs(name);
  const bench::BenchMesh& b = in.Bench;
  const SurfaceMesh& mesh = in.Mesh;
  const CurvatureField& tensor = in.Tensor;
  std::printf("\n%s: %d faces, %d points, genus %d; ComputeCrossField at FieldAlignment %.2f "
              "(after BuildSurfaceMesh and the raw CurvatureFrame), first run and best of 3:\n\n"
              "| solver | threads | first wall ms | first CPU ms | best wall ms | best CPU ms | "
              "iterations | singular | index sum | fingerprint |\n"
              "|---|---:|---:|---:|---:|---:|---:|---:|---:|---|\n",
    name.c_str(), b.Soup.NumberOfFaces(), b.Soup.NumberOfPoints(), b.Genus, alignment);
  std::vector<CrossFieldOptions::SolverType> solvers = { CrossFieldOptions::SolverType::Multigrid };
  if (jacobi)
  {
    solvers.push_back(CrossFieldOptions::SolverType::ConjugateGradient);
  }
  if (cholesky)
  {
    solvers.push_back(CrossFieldOptions::SolverType::Cholesky);
  }
  for (const auto solver : solvers)
  {
    for (int threads : { 1, 2 })
    {
      vtkSMPTools::Initialize(threads);
      CrossFieldOptions o;
      o.Solver = solver;
      o.For = bench::SMPFor;
      o.FieldAlignment = alignment;
      CrossField x;
      Timing cold, best;
      const bool slow = solver != solvers[0] || !(alignment > 0);
      TimeField(mesh, tensor, o, slow ? 1 : 3, x, cold, best);
      int indexSum = 0;
      for (const CrossFieldComponent& c : x.Components)
      {
        indexSum += c.IndexSum + c.BoundaryIndexSum;
      }
      std::printf("| %s | %d | %.0f | %.0f | %.0f | %.0f | %d | %d | %d | %016llx |\n",
        SolverName(solver).c_str(), threads, cold.Wall, cold.Cpu, best.Wall, best.Cpu,
        alignment > 0 ? x.Diagnostics.SolverIterations : x.Components[0].PowerIterations,
        x.Components[0].SingularFaces, indexSum, Fingerprint(x));
      std::printf("|   stages of the last run (CPU ms): ");
      for (const StageTime& t : x.Diagnostics.Times)
      {
        std::printf("%s %.0f; ", t.Name.c_str(), 1e3 * t.CpuSeconds);
      }
      std::printf("|\n");
    }
  }
}

/** Mean of the angle (degrees) between the lines of a and b at the points of the mesh,
 * weighted by `weight` (all 1 when empty); and the largest. */
void LineDeviation(const std::vector<double>& a, const std::vector<double>& b,
  const std::vector<double>& weight, double& mean, double& worst)
{
  double sum = 0.0, total = 0.0;
  worst = 0.0;
  for (size_t p = 0; 3 * p < a.size(); ++p)
  {
    const double wp = weight.empty() ? 1.0 : weight[p];
    const double angle = LineAngle(&a[3 * p], &b[3 * p]) * Deg;
    sum += wp * angle;
    total += wp;
    worst = wp > 0 ? std::max(worst, angle) : worst;
  }
  mean = total > 0 ? sum / total : 0.0;
}

/** SolverTolerance against the field's quality: the default 1e-5 and looser ones. */
void ToleranceTable(const std::string& name, double alignment)
{
  const FieldInputs in = PrepareFieldInputs(name);
  const bench::BenchMesh& b = in.Bench;
  const SurfaceMesh& mesh = in.Mesh;
  const CurvatureField& tensor = in.Tensor;
  CrossFieldOptions o;
  o.For = bench::SMPFor;
  o.FieldAlignment = alignment;
  o.SolverTolerance = 1e-9;
  const CrossField reference = ComputeCrossField(mesh, tensor, o);
  std::printf("\n%s: %d faces; SolverTolerance against quality (alignment %.2f): angle to the "
              "raw tensor weighted by the alignment weight, angle to the field solved to 1e-9 "
              "(mean and largest, degrees), best CPU of 3 (2 threads)\n\n"
              "| tolerance | CG iterations | relative residual | CPU ms | singular | index sum | "
              "to tensor, mean | to 1e-9, mean | to 1e-9, largest |\n"
              "|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n",
    name.c_str(), b.Soup.NumberOfFaces(), alignment);
  for (double tol : { 1e-9, 1e-6, 1e-5, 3e-5, 1e-4, 3e-4, 1e-3 })
  {
    o.SolverTolerance = tol;
    CrossField x;
    Timing cold, best;
    TimeField(mesh, tensor, o, 3, x, cold, best);
    int indexSum = 0, singular = 0;
    for (const CrossFieldComponent& c : x.Components)
    {
      indexSum += c.IndexSum + c.BoundaryIndexSum;
      singular += c.SingularFaces;
    }
    double toTensor = 0, worstTensor = 0, toReference = 0, worstReference = 0;
    LineDeviation(x.MinDirection, tensor.MinDirection, x.AlignmentWeight, toTensor, worstTensor);
    LineDeviation(x.MinDirection, reference.MinDirection, {}, toReference, worstReference);
    std::printf("| %.0e%s | %d | %.2e | %.0f | %d | %d | %.3f | %.5f | %.3f |\n", tol,
      tol == CrossFieldOptions().SolverTolerance ? " (default)" : "",
      x.Diagnostics.SolverIterations, x.Diagnostics.SolverResidual, best.Cpu, singular, indexSum,
      toTensor, toReference, worstReference);
  }
}

/** CTest: Poincare-Hopf on the tiny mesh and identical fields on 1 and 2 threads. */
int Smoke()
{
  const bench::BenchMesh b = bench::MakeBenchMesh("tiny");
  const SurfaceMesh mesh = BuildSurfaceMesh(b.Soup);
  CurvatureFrameOptions raw;
  raw.SmoothingIterations = 0;
  const CurvatureField tensor = ComputeCurvatureFrame(b.Soup, raw);
  CrossFieldOptions o;
  o.For = bench::SMPFor;
  vtkSMPTools::Initialize(1);
  const CrossField one = ComputeCrossField(mesh, tensor, o);
  vtkSMPTools::Initialize(2);
  const CrossField two = ComputeCrossField(mesh, tensor, o);
  const CrossFieldComponent& c = one.Components[0];
  const bool ok = c.IndexSum + c.BoundaryIndexSum == 4 * (2 - 2 * b.Genus) &&
    one.MinDirection == two.MinDirection && one.FaceIndex == two.FaceIndex;
  std::printf("tiny: index sum %d (expected %d), %d singular faces, threads agree: %s\n",
    c.IndexSum, 4 * (2 - 2 * b.Genus), c.SingularFaces,
    one.FaceIndex == two.FaceIndex ? "yes" : "no");
  return ok ? 0 : 1;
}
} // namespace

int main(int argc, char* argv[])
{
  bool accuracy = true, timing = true, cholesky = false, jacobi = false, tolerances = false;
  std::string mesh = "genus4";
  int shapes = -1; // -1: none, else the MeshSet
  double alignment = CrossFieldOptions().FieldAlignment;
  for (int i = 1; i < argc; ++i)
  {
    if (!std::strcmp(argv[i], "--smoke"))
    {
      return Smoke();
    }
    else if (!std::strcmp(argv[i], "--write") && i + 2 < argc)
    {
      return WriteOffFile(TimingMesh(argv[i + 1]).Soup, argv[i + 2]) ? 0 : 1;
    }
    else if (!std::strcmp(argv[i], "--accuracy"))
    {
      timing = false;
    }
    else if (!std::strcmp(argv[i], "--timing"))
    {
      accuracy = false;
      mesh = i + 1 < argc && argv[i + 1][0] != '-' ? argv[++i] : mesh;
    }
    else if (!std::strcmp(argv[i], "--meshes"))
    {
      accuracy = timing = false;
      const bool heldOut = i + 1 < argc && !std::strcmp(argv[i + 1], "held-out");
      i += i + 1 < argc && argv[i + 1][0] != '-' ? 1 : 0;
      shapes = static_cast<int>(heldOut ? MeshSet::HeldOut : MeshSet::Tuning);
    }
    else if (!std::strcmp(argv[i], "--alignment") && i + 1 < argc)
    {
      alignment = std::atof(argv[++i]);
    }
    else if (!std::strcmp(argv[i], "--cholesky"))
    {
      cholesky = true;
    }
    else if (!std::strcmp(argv[i], "--tolerances"))
    {
      accuracy = timing = false;
      tolerances = true;
      mesh = i + 1 < argc && argv[i + 1][0] != '-' ? argv[++i] : mesh;
    }
    else if (!std::strcmp(argv[i], "--jacobi"))
    {
      jacobi = true;
    }
  }
  if (accuracy)
  {
    AccuracyTable();
  }
  if (timing)
  {
    TimingTable(mesh, cholesky, alignment, jacobi);
  }
  if (tolerances)
  {
    vtkSMPTools::Initialize(2);
    ToleranceTable(mesh, alignment);
  }
  if (shapes >= 0)
  {
    MeshTable(static_cast<MeshSet>(shapes));
  }
  return 0;
}
