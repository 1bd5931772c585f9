// SPDX-License-Identifier: BSD-3-Clause
// Timing of the whole pipeline, stage by stage (issue 5): connectivity (Sec. 3.1), curvature
// frame and smoothing, min and max edge weights (Sec. 5), the cycle stage (Sec. 3) and its
// parts (spanning tree, cograph bridges, LCA lengths, selection by both methods, extraction
// and tightening), pairing and merge (Sec. 4), on meshes made by code (BenchMeshes.h), on one
// thread and on all cores (vtkSMPTools partitions the Sec. 5 loops; Sec. 3 and 4 are
// serial). Peak memory from /proc/self/status VmHWM, reset per mesh, and of the command-line
// tool on the 2M-face mesh (getrusage of the child).
//
// Usage:
//   BenchPipeline                      all meshes (genus4 genus3 genus100 genus1000) and the
//                                      command-line memory run; prints Markdown tables
//   BenchPipeline --smoke              tiny genus-2 mesh: asserts 2g cycles, identical
//                                      selections, full-rank intersections, identical results
//                                      on 1 and all threads (the CTest run; no time asserted)
//   options: --mesh NAME (repeatable), --repeat N (best of N, default 3 for genus4, else 1),
//            --paper-iterations K (the reference selection runs in full up to genus K,
//            above that K of its 2g+1 iterations are timed and scaled; default 100),
//            --cli PATH (default: the build's curvature-cycles; "none" skips it),
//            --workdir DIR (default /tmp/curvaturecycles-bench, for the mesh file)
#include "BenchCommon.h"
#include "BenchMeshes.h"
#include "MeshFiles.h"

#include "Cograph.h"
#include "ContourCrossing.h"
#include "CurvatureFrame.h"
#include "CyclePairing.h"
#include "CycleTightening.h"
#include "EdgeWeighting.h"
#include "FundamentalCycles.h"
#include "GeneratorSelection.h"
#include "Intersection.h"
#include "SpanningTree.h"
#include "SurfaceMesh.h"
#include "TreeLca.h"

#include <vtkSMPTools.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <thread>
#include <vector>

#ifndef CURVATURECYCLES_CLI_PATH
#define CURVATURECYCLES_CLI_PATH ""
#endif

using namespace curvaturecycles;
using namespace curvaturecycles::bench;

namespace
{

/** CPU ms of the last Ms() call on this thread: on a shared machine the wall time of a serial
 * stage is its CPU time plus the time other processes held the core. */
thread_local double LastCpuMs = 0.0;

template<typename F>
double Ms(F&& f)
{
  const double c0 = ProcessCpuMs();
  const auto t0 = std::chrono::steady_clock::now();
  f();
  const double wall =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  LastCpuMs = ProcessCpuMs() - c0;
  return wall;
}

/** Peak resident memory of this process in MiB (VmHWM). */
double PeakMiB()
{
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
  {
    if (line.rfind("VmHWM:", 0) == 0)
    {
      return std::atof(line.c_str() + 6) / 1024.0;
    }
  }
  return -1.0;
}

/** Resets VmHWM to the current RSS (Linux >= 4.0), so each mesh gets its own peak. */
void ResetPeak()
{
  std::ofstream("/proc/self/clear_refs") << "5";
}

/** Stage name -> best (minimum) milliseconds, in first-seen order. */
struct Times
{
  std::vector<std::string> Order;
  std::map<std::string, double> Best;
  std::map<std::string, double> BestCpu; ///< CPU ms of the same stage (all threads)
  void Add(const std::string& name, double ms, double cpu)
  {
    auto it = this->Best.find(name);
    if (it == this->Best.end())
    {
      this->Order.push_back(name);
      this->Best[name] = ms;
      this->BestCpu[name] = cpu;
    }
    else
    {
      it->second = std::min(it->second, ms);
      this->BestCpu[name] = std::min(this->BestCpu[name], cpu);
    }
  }
  template<typename F>
  void Time(const std::string& name, F&& f)
  {
    const double ms = Ms(f);
    this->Add(name, ms, LastCpuMs);
  }
  double Cpu(const std::string& name) const
  {
    auto it = this->BestCpu.find(name);
    return it == this->BestCpu.end() ? -1.0 : it->second;
  }
  double Get(const std::string& name) const
  {
    auto it = this->Best.find(name);
    return it == this->Best.end() ? -1.0 : it->second;
  }
};

struct PipelineOutput
{
  std::vector<double> WeightsMin, WeightsMax;
  std::vector<Cycle> CyclesMin, CyclesMax;
  std::vector<Id> GeneratorsMin;
  CycleMerge Merge;
};

bool SameCycles(const std::vector<Cycle>& a, const std::vector<Cycle>& b)
{
  if (a.size() != b.size())
  {
    return false;
  }
  for (size_t i = 0; i < a.size(); ++i)
  {
    if (a[i].Vertices != b[i].Vertices || a[i].Edges != b[i].Edges)
    {
      return false;
    }
  }
  return true;
}

bool SameOutput(const PipelineOutput& a, const PipelineOutput& b)
{
  bool same = a.WeightsMin == b.WeightsMin && a.WeightsMax == b.WeightsMax &&
    SameCycles(a.CyclesMin, b.CyclesMin) && SameCycles(a.CyclesMax, b.CyclesMax) &&
    a.Merge.Cycles.size() == b.Merge.Cycles.size() && a.Merge.Matrix == b.Merge.Matrix;
  for (size_t i = 0; same && i < a.Merge.Cycles.size(); ++i)
  {
    same = a.Merge.Cycles[i].SourceSet == b.Merge.Cycles[i].SourceSet &&
      a.Merge.Cycles[i].SourceCycle == b.Merge.Cycles[i].SourceCycle;
  }
  return same;
}

FundamentalCycleOptions CycleOptions()
{
  FundamentalCycleOptions o; // the defaults, as vtkFundamentalCycles and the CLI take them
  o.For = SMPFor;            // extraction and tightening, as vtkFundamentalCycles runs them
  return o;
}

/** The whole pipeline excluding I/O, as the VTK filters chain it. */
void RunPipeline(const PolygonSoup& soup, Times& t, PipelineOutput& out)
{
  const double total = Ms(
    [&]
    {
      SurfaceMesh mesh;
      double ms = Ms([&] { mesh = BuildSurfaceMesh(soup); });
      t.Add("connectivity (BuildSurfaceMesh)", ms, LastCpuMs);
      CurvatureFrameOptions fo;
      fo.For = SMPFor;
      CurvatureField field;
      ms = Ms([&] { field = ComputeCurvatureFrame(soup, fo); });
      t.Add("curvature frame + smoothing (3 passes)", ms, LastCpuMs);
      EdgeWeightOptions wo;
      wo.For = SMPFor;
      ms = Ms(
        [&]
        {
          const EdgeWeights w = ComputeEdgeWeights(soup, field.MinDirection, field.Singular, wo);
          out.WeightsMin = EdgeWeightsFromSides(mesh, w.Weights);
        });
      t.Add("weights, min field", ms, LastCpuMs);
      ms = Ms(
        [&]
        {
          const EdgeWeights w = ComputeEdgeWeights(soup, field.MaxDirection, field.Singular, wo);
          out.WeightsMax = EdgeWeightsFromSides(mesh, w.Weights);
        });
      t.Add("weights, max field", ms, LastCpuMs);
      CycleSet setMin, setMax;
      ms = Ms([&] { setMin = ComputeFundamentalCycles(mesh, out.WeightsMin, CycleOptions()); });
      t.Add("cycle stage (Sec. 3), min weights", ms, LastCpuMs);
      ms = Ms([&] { setMax = ComputeFundamentalCycles(mesh, out.WeightsMax, CycleOptions()); });
      t.Add("cycle stage (Sec. 3), max weights", ms, LastCpuMs);
      out.CyclesMin = std::move(setMin.Cycles);
      out.CyclesMax = std::move(setMax.Cycles);
      out.GeneratorsMin = setMin.Generators;
      ms = Ms([&] { out.Merge = MergeCycleSets(mesh, out.CyclesMin, out.CyclesMax); });
      t.Add("merge (Sec. 4.2, pairs both sets)", ms, LastCpuMs);
    });
  t.Add("whole pipeline (excl. I/O)", total, LastCpuMs);
}

/** The paper's loop (GeneratorSelection.cxx) stopped after maxIterations bridge searches:
 * for extrapolating its cost where the full run would take minutes. Returns iterations. */
int BoundedRepeatedBridges(const Multigraph& g, const std::vector<double>& length,
  int maxIterations, std::vector<Id>& chosen)
{
  std::vector<unsigned char> active(g.Ends.size(), 0);
  std::vector<Id> present;
  for (Id e = 0; e < static_cast<Id>(g.Ends.size()); ++e)
  {
    if (g.Ends[e][0] != NoId)
    {
      present.push_back(e);
      active[e] = 1;
    }
  }
  int it = 0;
  for (; it < maxIterations; ++it)
  {
    const std::vector<unsigned char> bridge = FindBridges(g, active);
    Id best = NoId;
    for (Id e : present)
    {
      if (active[e] && !bridge[e] &&
        (best == NoId || length[e] < length[best] || (length[e] == length[best] && e < best)))
      {
        best = e;
      }
    }
    if (best == NoId)
    {
      ++it;
      break;
    }
    active[best] = 0;
    chosen.push_back(best);
  }
  return it;
}

struct Breakdown
{
  bool SelectionsIdentical = true;
  bool PaperExtrapolated = false;
  int PaperIterations = 0;
};

/** The parts of the cycle stage, called one by one through the public core API. */
void RunBreakdown(const PolygonSoup& soup, const std::vector<double>& weights, Times& t,
  bool runPaper, int genus, int paperLimit, Breakdown& info)
{
  const SurfaceMesh mesh = BuildSurfaceMesh(soup);
  RootedTree tree;
  t.Time("  spanning tree (MST)",
    [&] { tree = BuildSpanningTree(mesh, TreeKind::MinimumSpanning, weights); });
  Multigraph cograph;
  t.Time("  cograph + bridges",
    [&]
    {
      // As ClassifyEdges (FundamentalCycles.cxx): dangling edges, then bridges of the 2-core.
      cograph = BuildCograph(mesh, tree);
      const std::vector<unsigned char> dangling = FindDanglingEdges(cograph);
      std::vector<unsigned char> core(dangling.size());
      for (size_t e = 0; e < core.size(); ++e)
      {
        core[e] = dangling[e] ? 0 : 1;
      }
      const std::vector<unsigned char> bridges = FindBridges(cograph, core);
      (void)bridges;
    });
  std::vector<double> length;
  t.Time("  LCA cycle lengths", [&] { length = CandidateCycleLengths(mesh, tree, true); });
  std::vector<Id> generators;
  t.Time("  selection, matroid (default)",
    [&] { generators = SelectGeneratorsByMatroid(cograph, length); });
  if (runPaper)
  {
    if (genus <= paperLimit)
    {
      std::vector<Id> paper;
      t.Time("  selection, paper's repeated bridges",
        [&] { paper = SelectGeneratorsByRepeatedBridges(cograph, length); });
      info.SelectionsIdentical = paper == generators;
      info.PaperIterations = 2 * genus + 1;
    }
    else
    {
      // Bounded: the same loop, K of its 2g + 1 bridge searches, scaled linearly (each
      // iteration is one O(n) bridge search plus one O(n) scan, independent of the step).
      const int k = std::min(2 * genus + 1, std::max(1, paperLimit));
      std::vector<Id> partial;
      const double ms =
        Ms([&] { info.PaperIterations = BoundedRepeatedBridges(cograph, length, k, partial); });
      const double scale = (2.0 * genus + 1) / info.PaperIterations;
      t.Add("  selection, paper's repeated bridges", ms * scale, LastCpuMs * scale);
      info.PaperExtrapolated = true;
      // Its picks so far are the matroid's shortest ones (the greedy order is the same).
      std::vector<Id> byLength = generators;
      std::sort(byLength.begin(), byLength.end(),
        [&](Id a, Id b) { return length[a] < length[b] || (length[a] == length[b] && a < b); });
      byLength.resize(std::min(byLength.size(), partial.size()));
      info.SelectionsIdentical = byLength == partial;
    }
  }
  t.Time("  extraction + tightening",
    [&]
    {
      for (Id e : generators)
      {
        Cycle c = TreeCycle(mesh, tree, e);
        TightenCycle(mesh, c, true);
      }
    });
  CurvatureFrameOptions raw;
  raw.For = SMPFor;
  raw.SmoothingIterations = 0;
  t.Time("curvature frame, raw (0 passes)", [&] { ComputeCurvatureFrame(soup, raw); });
}

/** Sec. 4.1 on one set: push-off intersection matrix and the pairing. */
double RunPairing(const SurfaceMesh& mesh, const std::vector<Cycle>& cycles, CyclePairing& p)
{
  return Ms(
    [&]
    {
      const std::vector<int> m = IntersectionMatrix(mesh, cycles);
      p = PairCycles(m, static_cast<Id>(cycles.size()));
    });
}

struct MeshReport
{
  std::string Name;
  int Genus = 0;
  Id Faces = 0, Points = 0;
  Times T[2]; // 1 thread, all threads
  double PeakMiB = 0.0;
  bool Deterministic = true;
  double ColdWholeMs = 0.0; ///< the first 1-thread run of the whole pipeline
  bool Merged = false;
  bool Correct = true;
  std::string Problems;
  Breakdown Info;
};

void Check(MeshReport& r, bool ok, const std::string& what)
{
  if (!ok)
  {
    r.Correct = false;
    r.Problems += what + "; ";
  }
}

MeshReport BenchmarkMesh(const std::string& name, int repeat, int paperLimit, bool smoke)
{
  ResetPeak();
  MeshReport r;
  r.Name = name;
  double genMs = 0.0;
  BenchMesh bm;
  genMs = Ms([&] { bm = MakeBenchMesh(name); });
  r.Genus = bm.Genus;
  r.Faces = bm.Soup.NumberOfFaces();
  r.Points = bm.Soup.NumberOfPoints();
  std::fprintf(stderr, "[bench] %s: %d faces, %d points, genus %d (generated in %.0f ms)\n",
    name.c_str(), r.Faces, r.Points, r.Genus, genMs);
  {
    const SurfaceMesh mesh = BuildSurfaceMesh(bm.Soup);
    Check(r,
      mesh.Components.size() == 1 && mesh.Components[0].Valid() &&
        mesh.Components[0].Genus == r.Genus,
      "mesh is not one valid genus-" + std::to_string(r.Genus) + " component");
  }
  const int threads[2] = { 1, static_cast<int>(std::max(1u, std::thread::hardware_concurrency())) };
  PipelineOutput reference;
  for (int ti = 0; ti < 2; ++ti)
  {
    vtkSMPTools::Initialize(threads[ti]);
    for (int rep = 0; rep < repeat; ++rep)
    {
      PipelineOutput out;
      RunPipeline(bm.Soup, r.T[ti], out);
      if (ti == 0 && rep == 0)
      {
        // The very first run pays for first-touching fresh memory (page faults, expensive in
        // this VM); later runs reuse freed heap. Reported apart, the table keeps the best.
        r.ColdWholeMs = r.T[0].Get("whole pipeline (excl. I/O)");
        reference = std::move(out);
        Check(r,
          static_cast<int>(reference.CyclesMin.size()) == 2 * r.Genus &&
            static_cast<int>(reference.CyclesMax.size()) == 2 * r.Genus,
          "not 2g cycles");
        r.Merged = reference.Merge.Merged; // Sec. 4.2 may fall back to one set: not an error
      }
      else if (!SameOutput(reference, out))
      {
        r.Deterministic = false;
      }
    }
    Breakdown info;
    RunBreakdown(bm.Soup, reference.WeightsMin, r.T[ti], ti == 0, r.Genus, paperLimit, info);
    if (ti == 0)
    {
      r.Info = info;
      Check(r, info.SelectionsIdentical, "paper and matroid selections differ");
    }
    const SurfaceMesh mesh = BuildSurfaceMesh(bm.Soup);
    CyclePairing p;
    const double pairingMs = RunPairing(mesh, reference.CyclesMin, p);
    r.T[ti].Add("pairing (Sec. 4.1, min set)", pairingMs, LastCpuMs);
    if (ti == 0)
    {
      Check(r, p.PerfectMatching, "min set has no perfect pairing");
      const std::vector<int> m = IntersectionMatrix(mesh, reference.CyclesMin);
      Check(r, RankMod2(m, static_cast<int>(reference.CyclesMin.size())) == 2 * r.Genus,
        "intersection matrix not of full rank");
      if (smoke)
      {
        // The matrix against the pairwise push-off count (an independent evaluation).
        const std::vector<Cycle>& c = reference.CyclesMin;
        bool same = true;
        for (size_t i = 0; i < c.size(); ++i)
        {
          for (size_t j = 0; j < c.size(); ++j)
          {
            same = same && (i == j || m[i * c.size() + j] == SignedIntersection(mesh, c[i], c[j]));
          }
        }
        Check(r, same, "IntersectionMatrix differs from SignedIntersection");
      }
    }
  }
  vtkSMPTools::Initialize(threads[1]);
  r.PeakMiB = PeakMiB();
  if (smoke)
  {
    Check(r, r.Deterministic, "results differ between runs or thread counts");
  }
  return r;
}

void PrintTables(const std::vector<MeshReport>& reports, int threads)
{
  std::printf("\nms per stage, best of the runs; each cell: wall 1 thread / wall %d threads "
              "(CPU ms of the 1-thread run)\n\n",
    threads);
  std::printf("| stage |");
  for (const MeshReport& r : reports)
  {
    std::printf(" %s (%d faces) |", r.Name.c_str(), r.Faces);
  }
  std::printf("\n|---|");
  for (size_t i = 0; i < reports.size(); ++i)
  {
    std::printf("---:|");
  }
  std::printf("\n");
  std::vector<std::string> order;
  for (const MeshReport& r : reports)
  {
    for (const std::string& s : r.T[0].Order)
    {
      if (std::find(order.begin(), order.end(), s) == order.end())
      {
        order.push_back(s);
      }
    }
  }
  for (const std::string& s : order)
  {
    std::printf("| %s |", s.c_str());
    for (const MeshReport& r : reports)
    {
      const double a = r.T[0].Get(s), b = r.T[1].Get(s);
      if (s.find("paper") != std::string::npos)
      {
        std::printf(
          " %.0f (%.0f)%s |", a, r.T[0].Cpu(s), r.Info.PaperExtrapolated ? " extrapolated" : "");
      }
      else if (a < 0)
      {
        std::printf(" - |");
      }
      else
      {
        std::printf(" %.0f / %.0f (%.0f) |", a, b, r.T[0].Cpu(s));
      }
    }
    std::printf("\n");
  }
  std::printf("| whole pipeline, first run (cold heap, 1 thread) |");
  for (const MeshReport& r : reports)
  {
    std::printf(" %.0f |", r.ColdWholeMs);
  }
  std::printf("\n| peak memory (VmHWM, MiB) |");
  for (const MeshReport& r : reports)
  {
    std::printf(" %.0f |", r.PeakMiB);
  }
  std::printf("\n| deterministic (runs, threads) |");
  for (const MeshReport& r : reports)
  {
    std::printf(" %s |", r.Deterministic ? "yes" : "NO");
  }
  std::printf("\n| Sec. 4.2 merge found a mixed basis (else one set is returned) |");
  for (const MeshReport& r : reports)
  {
    std::printf(" %s |", r.Merged ? "yes" : "no (fallback)");
  }
  std::printf("\n| checks (2g cycles, full-rank intersections, identical selections) |");
  for (const MeshReport& r : reports)
  {
    std::printf(" %s |", r.Correct ? "pass" : ("FAIL: " + r.Problems).c_str());
  }
  std::printf("\n");
}

const MeshReport* Find(const std::vector<MeshReport>& reports, const std::string& name)
{
  for (const MeshReport& r : reports)
  {
    if (r.Name == name)
    {
      return &r;
    }
  }
  return nullptr;
}

void PrintGoals(const std::vector<MeshReport>& reports)
{
  std::printf("\nGoals (all-core figures)\n\n");
  if (const MeshReport* g4 = Find(reports, "genus4"))
  {
    const double whole = g4->T[1].Get("whole pipeline (excl. I/O)");
    const double cyc = g4->T[1].Get("cycle stage (Sec. 3), min weights");
    std::printf("- whole pipeline, genus4: %.0f ms (goal < 1000): %s\n", whole,
      whole < 1000 ? "met" : "NOT met");
    std::printf("- cycle stage alone, genus4: %.0f ms (goal < 250): %s\n", cyc,
      cyc < 250 ? "met" : "NOT met");
    const double raw = g4->T[0].Get("curvature frame + smoothing (3 passes)") +
      g4->T[0].Get("weights, min field") + g4->T[0].Get("weights, max field");
    const double par = g4->T[1].Get("curvature frame + smoothing (3 passes)") +
      g4->T[1].Get("weights, min field") + g4->T[1].Get("weights, max field");
    std::printf(
      "- multi-core, genus4 frame + smoothing + weights: %.0f -> %.0f ms, speed-up %.2f\n", raw,
      par, raw / par);
  }
  const MeshReport* g4 = Find(reports, "genus4");
  for (const char* name : { "genus100", "genus1000" })
  {
    const MeshReport* gh = Find(reports, name);
    if (g4 && gh)
    {
      // The selection is serial: the 1-thread and the all-core runs time the same code, so
      // the best of both (the least disturbed by other processes) is compared.
      auto best = [](const MeshReport* r)
      {
        return std::min(r->T[0].Get("  selection, matroid (default)"),
                 r->T[1].Get("  selection, matroid (default)")) /
          r->Faces;
      };
      const double a = best(g4), b = best(gh);
      const double pa = gh->T[0].Get("  selection, paper's repeated bridges");
      const double ma = gh->T[0].Get("  selection, matroid (default)");
      std::printf("- selection per face (best of the 1-thread and all-core runs), %s / genus4: "
                  "%.1f / %.1f ns = %.2fx (goal <= 1.5x at "
                  "genus 1000): %s; paper's reference %.0f ms%s = %.0fx the matroid\n",
        name, 1e6 * b, 1e6 * a, b / a, b / a <= 1.5 ? "within" : "NOT within", pa,
        gh->Info.PaperExtrapolated
          ? (" (" + std::to_string(gh->Info.PaperIterations) + " of " +
              std::to_string(2 * gh->Genus + 1) + " iterations timed, extrapolated)")
              .c_str()
          : "",
        pa / ma);
    }
  }
}

} // namespace

int main(int argc, char* argv[])
{
  std::vector<std::string> meshes;
  int repeat = 0, paperLimit = 100;
  bool smoke = false;
  std::string cli = CURVATURECYCLES_CLI_PATH, workdir = "/tmp/curvaturecycles-bench";
  CommandLine args("BenchPipeline [--smoke] [--mesh NAME]... [--repeat N] "
                   "[--paper-iterations K] [--cli PATH|none] [--workdir DIR]");
  args.Flag("--smoke", smoke);
  args.Texts("--mesh", meshes);
  args.Int("--repeat", repeat);
  args.Int("--paper-iterations", paperLimit);
  args.Text("--cli", cli);
  args.Text("--workdir", workdir);
  if (!args.Parse(argc, argv))
  {
    return 2;
  }
  if (smoke)
  {
    const MeshReport r = BenchmarkMesh("tiny", 2, 1000, true);
    std::printf("smoke: genus %d, %d faces: %s %s\n", r.Genus, r.Faces, r.Correct ? "pass" : "FAIL",
      r.Problems.c_str());
    return r.Correct ? 0 : 1;
  }
  if (meshes.empty())
  {
    meshes = { "genus4", "genus3", "genus100", "genus1000" };
  }
  const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<MeshReport> reports;
  for (const std::string& name : meshes)
  {
    reports.push_back(
      BenchmarkMesh(name, repeat > 0 ? repeat : (name == "genus4" ? 3 : 1), paperLimit, false));
  }
  PrintTables(reports, threads);
  PrintGoals(reports);
  if (!cli.empty() && cli != "none" && Find(reports, "genus3"))
  {
    mkdir(workdir.c_str(), 0755);
    const std::string path = workdir + "/genus3.off";
    testing::WriteOffFile(MakeBenchMesh("genus3").Soup, path);
    double peak = 0.0, seconds = 0.0;
    const bool ok = RunCli(cli, { path, "-o", workdir + "/genus3-cycles.vtp" }, seconds, peak);
    std::printf("- curvature-cycles on %s (2M faces): %s, peak RSS %.0f MiB (goal < 1536): %s, "
                "%.1f s including reading the OFF file\n",
      path.c_str(), ok ? "ok" : "FAILED", peak, peak < 1536 ? "met" : "NOT met", seconds);
  }
  bool allOk = true;
  for (const MeshReport& r : reports)
  {
    allOk = allOk && r.Correct && r.Deterministic;
  }
  return allOk ? 0 : 1;
}
