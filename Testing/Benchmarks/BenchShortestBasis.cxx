// SPDX-License-Identifier: BSD-3-Clause
// The shortest homology basis (ShortestBasis.h, issue 11) against the paper's tree-cotree
// cycles (Sec. 3) on the bundled meshes (Testing/Data) and the generated benchmark meshes
// (BenchMeshes.h): total lengths and their ratio per spanning tree, roots and searches,
// time of the exact and of the certified mode on 1 and 2 threads, the certified bound and
// the true error of each tolerance, the three root strategies side by side, and the basis
// in the weighted metric of the min-curvature weights against the paper's weighted cycles.
//
// Usage:
//   BenchShortestBasis                  bundled meshes, then genus4, genus100, genus1000
//   BenchShortestBasis --smoke          tiny genus-2 mesh and torus.off: proven optimal, not
//                                       longer than the paper's cycles, identical on 1 and 2
//                                       threads, certified runs within their bound (the CTest
//                                       run; no time asserted)
//   BenchShortestBasis --set tuning     the tuning cases of Testing/Meshes (held-out: the
//                                       held-out cases, for the final figures only)
//   options: --mesh NAME   a bundled file (torus.off, ...), a BenchMeshes.h name or a case of
//                          Testing/Meshes (make-test-mesh --list); repeatable
//            --data DIR    bundled meshes (default: the source tree's Testing/Data)
//            --tolerance EPS  certified runs (repeatable; default 0.01 0.02 0.05 0.1 0.2)
//            --no-strategies  skip the cut-graph root strategies (slow on large meshes)
//            --all-strategies the cut-graph strategies on genus100, genus1000 and meshes
//                          over 600k faces too (minutes each)
//            --no-weights  skip the weighted metric (min-curvature weights, as --weights min)
//            --repeat N    best of N runs per timing (default 1)
//            --root-sets   only the vertex counts of the cut graphs that would root the
//                          searches (tree-cotree, loop, central loop), no search
//            --one-thread  skip the 2-thread runs (and their determinism check): "-" in
//                          the 2-thread columns; for the largest meshes on a loaded machine
#include "BenchCommon.h"
#include "BenchMeshes.h"

#include "CurvatureFrame.h"
#include "EdgeWeighting.h"
#include "FundamentalCycles.h"
#include "GeneratedMeshes.h"
#include "ShortestBasis.h"
#include "SurfaceMesh.h"

#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include "vtkOFFReader.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#ifndef CURVATURECYCLES_DATA_DIR
#define CURVATURECYCLES_DATA_DIR ""
#endif

using namespace curvaturecycles;
using namespace curvaturecycles::bench;

namespace
{

bool EndsWith(const std::string& s, const std::string& tail)
{
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/** A bundled file through the VTK readers (the project's OFF reader), polygons as a soup. */
bool ReadSoup(const std::string& path, PolygonSoup& soup)
{
  vtkSmartPointer<vtkPolyData> data;
  auto run = [&](auto reader)
  {
    reader->SetFileName(path.c_str());
    reader->Update();
    data = reader->GetOutput();
  };
  if (EndsWith(path, ".off"))
  {
    run(vtkSmartPointer<vtkOFFReader>::New());
  }
  else if (EndsWith(path, ".obj"))
  {
    run(vtkSmartPointer<vtkOBJReader>::New());
  }
  else if (EndsWith(path, ".ply"))
  {
    run(vtkSmartPointer<vtkPLYReader>::New());
  }
  else if (EndsWith(path, ".stl"))
  {
    run(vtkSmartPointer<vtkSTLReader>::New());
  }
  else if (EndsWith(path, ".vtp"))
  {
    run(vtkSmartPointer<vtkXMLPolyDataReader>::New());
  }
  if (!data || data->GetNumberOfPoints() == 0)
  {
    return false;
  }
  for (vtkIdType p = 0; p < data->GetNumberOfPoints(); ++p)
  {
    const double* x = data->GetPoint(p);
    soup.AddPoint(x[0], x[1], x[2]);
  }
  vtkNew<vtkIdList> ids;
  vtkCellArray* polys = data->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(ids);)
  {
    std::vector<Id> face(ids->GetNumberOfIds());
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      face[k] = static_cast<Id>(ids->GetId(k));
    }
    soup.AddFace(face);
  }
  return soup.NumberOfFaces() > 0;
}

/** One timed run of ComputeShortestBasis (Euclidean metric). */
struct Run
{
  ShortestBasisResult Result;
  double Ms = 0.0, CpuMs = 0.0, Total = 0.0;
  Id Roots = 0, Searches = 0, RootSet = 0, Passes = 0, Tightened = 0, Rejected = 0;
  long long Settled = 0, SweepSettled = 0;
};

Run Solve(const SurfaceMesh& mesh, ShortestBasisOptions o, int threads, int repeat,
  const std::vector<double>& weights = {})
{
  vtkSMPTools::Initialize(threads);
  o.For = threads > 1 ? ParallelFor(SMPFor) : ParallelFor();
  Run best;
  for (int r = 0; r < std::max(1, repeat); ++r)
  {
    Run run;
    const double c0 = ProcessCpuMs();
    const auto t0 = std::chrono::steady_clock::now();
    run.Result = ComputeShortestBasis(mesh, weights, o);
    run.Ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    run.CpuMs = ProcessCpuMs() - c0;
    if (r == 0 || run.Ms < best.Ms)
    {
      best = std::move(run);
    }
  }
  for (double w : best.Result.WeightedLength)
  {
    best.Total += w;
  }
  for (const ShortestBasisComponent& c : best.Result.Components)
  {
    best.Roots += c.Roots;
    best.Searches += c.Searches;
    best.RootSet += c.RootSetVertices;
    best.Settled += c.SettledVertices;
    best.SweepSettled += c.SweepSettledVertices;
    best.Passes += c.Passes;
    best.Tightened += c.Tightened;
    best.Rejected += c.TighteningRejected;
  }
  return best;
}

bool SameCycles(const ShortestBasisResult& a, const ShortestBasisResult& b)
{
  bool same = a.Cycles.size() == b.Cycles.size();
  for (size_t i = 0; same && i < a.Cycles.size(); ++i)
  {
    same = a.Cycles[i].Edges == b.Cycles[i].Edges && a.Cycles[i].Vertices == b.Cycles[i].Vertices;
  }
  return same;
}

/** Total Euclidean length of the paper's cycles (Sec. 3, the CLI defaults) with one tree. */
double PaperTotal(const SurfaceMesh& mesh, TreeKind tree)
{
  FundamentalCycleOptions o;
  o.Tree = tree;
  o.Length = CycleLength::Geometric;
  std::vector<double> lengths;
  if (tree == TreeKind::MinimumSpanning)
  {
    for (Id e = 0; e < mesh.NumberOfEdges(); ++e)
    {
      lengths.push_back(mesh.EdgeLength(e)); // --weights length, the default
    }
  }
  double total = 0.0;
  for (const Cycle& c : ComputeFundamentalCycles(mesh, lengths, o).Cycles)
  {
    total += c.Length;
  }
  return total;
}

/** The shortest basis in the weighted metric against the paper's --weights min cycles. */
struct WeightedReport
{
  double Paper = 0.0;     ///< the paper's cycles (mst on the weights), in the metric
  double Shortest = 0.0;  ///< exact shortest basis, in the metric
  double Euclidean = 0.0; ///< its Euclidean length
  Run Exact;
};

WeightedReport MeasureWeighted(const PolygonSoup& soup, const SurfaceMesh& mesh)
{
  WeightedReport r;
  const std::vector<double> w = MinCurvatureWeights(soup, mesh);
  ShortestBasisOptions o;
  const std::vector<double> cost = ComputeBasisMetric(mesh, w, o.WeightEpsilon).Cost;
  FundamentalCycleOptions fo;
  fo.Length = CycleLength::Geometric;
  for (const Cycle& c : ComputeFundamentalCycles(mesh, w, fo).Cycles)
  {
    for (Id e : c.Edges)
    {
      r.Paper += cost[e];
    }
  }
  o.Tolerance = 0.0;
  r.Exact = Solve(mesh, o, 2, 1, w);
  r.Shortest = r.Exact.Total;
  for (const Cycle& c : r.Exact.Result.Cycles)
  {
    r.Euclidean += c.Length;
  }
  return r;
}

struct MeshReport
{
  std::string Name;
  Id Faces = 0;
  Id Genus = 0;
  double Paper[3] = { 0, 0, 0 };
  Run Exact[2];
  std::vector<std::pair<double, Run[2]>> Certified;
  std::vector<Run> Strategies; ///< TreeCotree-, Loop-, CentralLoopCutGraph (1 thread)
  bool HasWeighted = false;
  WeightedReport Weighted;
  bool Deterministic = true;
  bool TwoThreads = true; ///< false with --one-thread: no 2-thread runs
  std::string Problems;
};

const char* StrategyName(int s)
{
  return s == 0 ? "tree-cotree cut graph"
    : s == 1    ? "loop cut graph"
    : s == 2    ? "basis cycles (default)"
                : "central loop cut graph";
}

MeshReport Measure(const std::string& name, const PolygonSoup& soup,
  const std::vector<double>& tolerances, bool strategies, bool weighted, int repeat, int threads)
{
  MeshReport r;
  r.Name = name;
  r.Faces = soup.NumberOfFaces();
  const SurfaceMesh mesh = BuildSurfaceMesh(soup);
  for (const ComponentInfo& c : mesh.Components)
  {
    r.Genus += c.Valid() ? c.Genus : 0;
  }
  const TreeKind trees[3] = { TreeKind::MinimumSpanning, TreeKind::BreadthFirst,
    TreeKind::ShortestPath };
  for (int t = 0; t < 3; ++t)
  {
    r.Paper[t] = PaperTotal(mesh, trees[t]);
  }
  std::fprintf(stderr, "[bench] %s: %d faces, genus %d\n", name.c_str(), r.Faces, r.Genus);
  ShortestBasisOptions exactOptions;
  exactOptions.Tolerance = 0.0;
  for (int ti = 0; ti < threads; ++ti)
  {
    r.Exact[ti] = Solve(mesh, exactOptions, ti + 1, repeat);
  }
  r.TwoThreads = threads > 1;
  r.Deterministic = !r.TwoThreads || SameCycles(r.Exact[0].Result, r.Exact[1].Result);
  for (double eps : tolerances)
  {
    r.Certified.emplace_back();
    r.Certified.back().first = eps;
    for (int ti = 0; ti < threads; ++ti)
    {
      ShortestBasisOptions o;
      o.Tolerance = eps;
      r.Certified.back().second[ti] = Solve(mesh, o, ti + 1, repeat);
    }
    r.Deterministic = r.Deterministic &&
      (!r.TwoThreads ||
        SameCycles(r.Certified.back().second[0].Result, r.Certified.back().second[1].Result));
  }
  if (weighted)
  {
    r.HasWeighted = true;
    r.Weighted = MeasureWeighted(soup, mesh);
  }
  for (ShortestBasisRoots s : { ShortestBasisRoots::TreeCotreeCutGraph,
         ShortestBasisRoots::LoopCutGraph, ShortestBasisRoots::CentralLoopCutGraph })
  {
    if (!strategies)
    {
      break;
    }
    ShortestBasisOptions o = exactOptions;
    o.Roots = s;
    r.Strategies.push_back(Solve(mesh, o, 1, repeat));
  }
  // Checks: proven optimal, all strategies agree, nothing beats it, certified within bound.
  const double exact = r.Exact[0].Total;
  auto problem = [&](bool ok, const std::string& what)
  {
    if (!ok)
    {
      r.Problems += what + "; ";
    }
  };
  problem(r.Exact[0].Result.Error.empty(), "error: " + r.Exact[0].Result.Error);
  problem(r.Exact[0].Result.BasisOptimal, "exact run not proven optimal");
  problem(r.Deterministic, "1 and 2 threads differ");
  problem(!r.HasWeighted ||
      (r.Weighted.Exact.Result.BasisOptimal &&
        r.Weighted.Shortest <= r.Weighted.Paper * (1 + 1e-9)),
    "weighted: not optimal or longer than the paper's");
  for (int t = 0; t < 3; ++t)
  {
    problem(exact <= r.Paper[t] * (1 + 1e-9), "a tree-cotree basis is shorter");
  }
  for (const Run& s : r.Strategies)
  {
    problem(std::abs(s.Total - exact) <= 1e-9 * exact, "root strategies disagree");
  }
  for (const auto& [eps, runs] : r.Certified)
  {
    problem(runs[0].Total >= exact * (1 - 1e-9) &&
        runs[0].Total <= runs[0].Result.BasisBound * exact * (1 + 1e-9) &&
        runs[0].Result.BasisBound <= 1 + 2 * eps + 1e-9,
      "certified run outside its bound");
  }
  return r;
}

/** A 2-thread time in ms, "-" when the 2-thread runs were skipped (--one-thread). */
std::string Ms2(const MeshReport& r, const Run& run)
{
  return r.TwoThreads ? std::to_string(static_cast<long long>(run.Ms + 0.5)) : std::string("-");
}

void PrintTables(const std::vector<MeshReport>& reports)
{
  std::printf("\nExact shortest basis (Euclidean) against the paper's cycles (CLI defaults: "
              "geometric length, tightened; mst on edge lengths)\n\n");
  std::printf("| mesh | faces | genus | paper mst | paper bfs | paper spt | shortest | ratio "
              "mst / bfs / spt | exact ms, 1 thread (CPU) | exact ms, 2 threads | root set | "
              "roots | searches | settled (sweeps) | checks |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---|\n");
  for (const MeshReport& r : reports)
  {
    const Run& e = r.Exact[0];
    if (e.Total <= 0.0)
    {
      std::printf("| %s | %d | 0 | - | - | - | - | - | %.0f (%.0f) | %s | 0 | 0 | 0 | - | %s |\n",
        r.Name.c_str(), r.Faces, e.Ms, e.CpuMs, Ms2(r, r.Exact[1]).c_str(),
        r.Problems.empty() ? "pass" : ("FAIL: " + r.Problems).c_str());
      continue;
    }
    std::printf("| %s | %d | %d | %.4g | %.4g | %.4g | %.4g | %.2f / %.2f / %.2f | %.0f (%.0f) | "
                "%s | %d | %d | %d | %.2fM (%.2fM) | %s |\n",
      r.Name.c_str(), r.Faces, r.Genus, r.Paper[0], r.Paper[1], r.Paper[2], e.Total,
      r.Paper[0] / e.Total, r.Paper[1] / e.Total, r.Paper[2] / e.Total, e.Ms, e.CpuMs,
      Ms2(r, r.Exact[1]).c_str(), e.RootSet, e.Roots, e.Searches, e.Settled * 1e-6,
      e.SweepSettled * 1e-6, r.Problems.empty() ? "pass" : ("FAIL: " + r.Problems).c_str());
  }
  std::printf("\nCertified mode: tolerance eps, bound <= 1 + 2 eps\n\n");
  std::printf("| mesh | eps | ms, 1 thread (CPU) | ms, 2 threads | total / exact | certified "
              "bound | roots | searches | settled (sweeps) | tightening kept / rejected |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  for (const MeshReport& r : reports)
  {
    for (const auto& [eps, runs] : r.Certified)
    {
      if (r.Exact[0].Total <= 0.0)
      {
        continue;
      }
      std::printf(
        "| %s | %g | %.0f (%.0f) | %s | %.5f | %.4f | %d | %d | %.2fM (%.2fM) | %d / %d |\n",
        r.Name.c_str(), eps, runs[0].Ms, runs[0].CpuMs, Ms2(r, runs[1]).c_str(),
        runs[0].Total / r.Exact[0].Total, runs[0].Result.BasisBound, runs[0].Roots,
        runs[0].Searches, runs[0].Settled * 1e-6, runs[0].SweepSettled * 1e-6, runs[0].Tightened,
        runs[0].Rejected);
    }
  }
  std::printf("\nWeighted metric length x (0.1 + weight), min-curvature weights (--weights min), "
              "exact, 2 threads; tightening per cycle: kept (not longer) / rejected (longer)\n\n");
  std::printf(
    "| mesh | paper (mst on the weights) | shortest | ratio | its Euclidean length | ms | "
    "tightening kept / rejected (Euclidean exact; weighted) |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---|\n");
  for (const MeshReport& r : reports)
  {
    if (r.HasWeighted && r.Weighted.Shortest > 0.0)
    {
      const WeightedReport& w = r.Weighted;
      std::printf("| %s | %.4g | %.4g | %.2f | %.4g | %.0f | %d / %d; %d / %d |\n", r.Name.c_str(),
        w.Paper, w.Shortest, w.Paper / w.Shortest, w.Euclidean, w.Exact.Ms, r.Exact[0].Tightened,
        r.Exact[0].Rejected, w.Exact.Tightened, w.Exact.Rejected);
    }
  }
  std::printf("\nRoot strategies, exact, 1 thread\n\n");
  std::printf("| mesh | strategy | root set | roots | searches | settled | ms (CPU) |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|\n");
  for (const MeshReport& r : reports)
  {
    if (r.Strategies.empty())
    {
      continue;
    }
    const Run* runs[4] = { &r.Strategies[0], &r.Strategies[1], &r.Strategies[2], &r.Exact[0] };
    const int ids[4] = { 0, 1, 3, 2 };
    for (int k = 0; k < 4; ++k)
    {
      const Run& s = *runs[k];
      std::printf("| %s | %s | %d | %d | %d | %.2fM | %.0f (%.0f) |\n", r.Name.c_str(),
        StrategyName(ids[k]), s.RootSet, s.Roots, s.Searches, s.Settled * 1e-6, s.Ms, s.CpuMs);
    }
  }
}

/** --root-sets: per mesh, the vertices of each cut graph strategy's root set (no search). */
void PrintRootSets(const std::string& name, const PolygonSoup& soup)
{
  const SurfaceMesh mesh = BuildSurfaceMesh(soup);
  const std::vector<double> cost =
    ComputeBasisMetric(mesh, {}, ShortestBasisOptions().WeightEpsilon).Cost;
  const ShortestBasisSeed seed = BuildShortestBasisSeed(mesh, cost);
  std::printf("| %s | %d |", name.c_str(), soup.NumberOfFaces());
  for (ShortestBasisRoots s : { ShortestBasisRoots::TreeCotreeCutGraph,
         ShortestBasisRoots::LoopCutGraph, ShortestBasisRoots::CentralLoopCutGraph })
  {
    const CutGraphDecomposition cut = BuildCutGraphDecomposition(mesh, cost, seed, s);
    size_t vertices = 0;
    for (Id c = 0; c < static_cast<Id>(mesh.Components.size()); ++c)
    {
      if (mesh.Components[c].Valid() && seed.Annotation.Generators[c] > 0)
      {
        vertices += CutGraphVertices(mesh, cut.Tree, cut.Generators, c).size();
      }
    }
    std::printf(" %zu |", vertices);
  }
  std::printf("\n");
  std::fflush(stdout);
}

void PrintGoals(const std::vector<MeshReport>& reports)
{
  std::printf("\nGoals (issue 11)\n\n");
  double worst = 0.0;
  std::string worstName;
  for (const MeshReport& r : reports)
  {
    if (r.TwoThreads && r.Faces <= 25000 && r.Exact[1].Ms > worst)
    {
      worst = r.Exact[1].Ms;
      worstName = r.Name;
    }
  }
  if (!worstName.empty())
  {
    std::printf("- exact on the bundled meshes (<= 25k faces), slowest %s: %.0f ms on 2 threads "
                "(goal < 1000): %s\n",
      worstName.c_str(), worst, worst < 1000 ? "met" : "NOT met");
  }
  for (const MeshReport& r : reports)
  {
    if (r.Name != "genus4" || !r.TwoThreads)
    {
      continue;
    }
    std::printf("- exact on genus4 (%d faces): %.0f ms on 2 threads (goal < 5000): %s\n", r.Faces,
      r.Exact[1].Ms, r.Exact[1].Ms < 5000 ? "met" : "NOT met");
    for (const auto& [eps, runs] : r.Certified)
    {
      const double err = runs[1].Total / r.Exact[0].Total - 1.0;
      std::printf("- certified eps %g on genus4: %.0f ms on 2 threads, %.3f%% above exact, bound "
                  "%.4f (goal: within 1%% in < 1500 ms): %s\n",
        eps, runs[1].Ms, 100 * err, runs[1].Result.BasisBound,
        err <= 0.01 && runs[1].Ms < 1500 ? "met" : "not met");
    }
  }
}

} // namespace

int main(int argc, char* argv[])
{
  std::vector<std::string> meshes;
  std::vector<double> tolerances;
  std::string data = CURVATURECYCLES_DATA_DIR;
  int repeat = 1;
  bool smoke = false, strategies = true, weighted = true, allStrategies = false, rootSets = false;
  int threads = 2;
  CommandLine args("BenchShortestBasis [--smoke] [--mesh NAME]... [--set tuning|held-out] "
                   "[--data DIR] [--tolerance EPS]... [--no-strategies] [--all-strategies] "
                   "[--no-weights] [--repeat N] [--one-thread] [--root-sets]");
  args.Flag("--smoke", smoke);
  args.Texts("--mesh", meshes);
  args.Text("--data", data);
  args.Numbers("--tolerance", tolerances);
  args.With("--set",
    [&meshes](const std::string& set)
    {
      for (const testing::MeshCase& c : testing::MeshCatalog())
      {
        if ((set == "tuning") == (c.Set == testing::MeshSet::Tuning))
        {
          meshes.push_back(c.Name);
        }
      }
    });
  args.Flag("--no-strategies", strategies, false);
  args.Flag("--root-sets", rootSets);
  args.On("--one-thread", [&threads]() { threads = 1; });
  args.Flag("--all-strategies", allStrategies);
  args.Flag("--no-weights", weighted, false);
  args.Int("--repeat", repeat);
  if (!args.Parse(argc, argv))
  {
    return 2;
  }
  if (smoke)
  {
    meshes = { "tiny", "torus.off" };
    tolerances = { 0.05 };
  }
  if (meshes.empty())
  {
    meshes = { "torus.off", "eight.obj", "genus3.off", "bounded.ply", "multi.vtp", "quads.vtp",
      "genus4", "genus100", "genus1000" };
  }
  if (tolerances.empty())
  {
    tolerances = { 0.01, 0.02, 0.05, 0.1, 0.2 };
  }
  std::vector<MeshReport> reports;
  if (rootSets)
  {
    std::printf("| mesh | faces | tree-cotree cut graph | loop cut graph | central loop cut "
                "graph |\n|---|---:|---:|---:|---:|\n");
  }
  for (const std::string& name : meshes)
  {
    PolygonSoup soup;
    if (name.find('.') != std::string::npos)
    {
      if (!ReadSoup(data + "/" + name, soup))
      {
        std::fprintf(stderr, "cannot read %s/%s\n", data.c_str(), name.c_str());
        return 1;
      }
    }
    else if (const testing::MeshCase* c = testing::FindMeshCase(name))
    {
      soup = testing::MakeGeneratedMesh(*c).Soup;
    }
    else
    {
      soup = MakeBenchMesh(name).Soup;
      if (soup.NumberOfFaces() == 0)
      {
        std::fprintf(stderr, "unknown mesh %s\n", name.c_str());
        return 1;
      }
    }
    if (rootSets)
    {
      PrintRootSets(name, soup);
      continue;
    }
    // The cut-graph strategies take minutes on the largest meshes: bundled and genus4 only.
    const bool withStrategies = strategies &&
      (allStrategies ||
        (soup.NumberOfFaces() <= 600000 && name != "genus100" && name != "genus1000"));
    reports.push_back(Measure(name, soup, tolerances, withStrategies,
      weighted && soup.NumberOfFaces() <= 600000, repeat, threads));
    std::fflush(stdout);
  }
  if (rootSets)
  {
    return 0;
  }
  PrintTables(reports);
  PrintGoals(reports);
  bool ok = true;
  for (const MeshReport& r : reports)
  {
    ok = ok && r.Problems.empty();
  }
  return ok ? 0 : 1;
}
