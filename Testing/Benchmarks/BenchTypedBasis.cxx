// SPDX-License-Identifier: BSD-3-Clause
// Issue 13: the g handle + g tunnel loops of ComputeHandleTunnelLoops (Surgery.h) per
// component: whether they come from the classified stream (FromStream) or the fallback (the
// shortest basis filtered by type, then the cover search), the stream's size and searches,
// the loops' lengths and the time of the computation (the LinkingContext excluded).
//
// Usage: BenchTypedBasis [--budget N] [--unreduced] [--fallback] [--no-net] [--net-settles N]
//                        [--threads 1|all]
//                        [--write-genus4 FILE] MESH.off|genus4 ...
// --budget N: HandleTunnelLoopsOptions::MaximumCandidates (default: the option's default);
// --net-settles N: HandleTunnelLoopsOptions::NetSettledVertices;
// --unreduced: every candidate of every root (ReducePerRoot false);
// --fallback: the fallback's loops (budget 1, so the stream is always over it, no net);
// --no-net: NetStream false;
// --smoke (the CTest run): the tiny benchmark mesh, reduced against unreduced, no time asserted.
#include "BenchCommon.h"
#include "BenchMeshes.h"

#include "HandleTunnel.h"
#include "Linking.h"
#include "MeshFileParsing.h"
#include "MeshFiles.h"
#include "Surgery.h"
#include "TestChecker.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>

using namespace curvaturecycles;

namespace
{

bool LoadMesh(const std::string& name, PolygonSoup& soup)
{
  if (name == "genus4" || name == "tiny")
  {
    soup = bench::MakeBenchMesh(name).Soup;
    return true;
  }
  std::ifstream in(name, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  ParseError error;
  return in && ParseOff(text.str(), soup, error);
}

struct Run
{
  HandleTunnelLoopsResult Result;
  double WallMs = 0.0, CpuMs = 0.0;
};

Run Compute(const LinkingContext& context, const HandleTunnelLoopsOptions& options)
{
  Run r;
  const double cpu0 = bench::ProcessCpuMs();
  const auto t0 = std::chrono::steady_clock::now();
  r.Result = ComputeHandleTunnelLoops(context, options);
  r.WallMs =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  r.CpuMs = bench::ProcessCpuMs() - cpu0;
  return r;
}

/** One table row per component with loops. */
void Print(const std::string& name, const SurfaceMesh& mesh, const Run& run)
{
  const HandleTunnelLoopsResult& r = run.Result;
  for (size_t c = 0; c < mesh.Components.size(); ++c)
  {
    double handles = 0.0, tunnels = 0.0;
    int nh = 0, nt = 0;
    std::ostringstream lengths;
    for (size_t k = 0; k < r.Loops.size(); ++k)
    {
      if (r.Loops[k].Component != static_cast<Id>(c))
      {
        continue;
      }
      const bool handle = r.Types[k] == LoopType::Handle;
      (handle ? handles : tunnels) += r.Loops[k].Length;
      ++(handle ? nh : nt);
      lengths << (lengths.tellp() > 0 ? " " : "") << (handle ? "h" : "t") << std::fixed;
      lengths.precision(4);
      lengths << r.Loops[k].Length;
    }
    if (nh + nt == 0)
    {
      continue;
    }
    const HandleTunnelStreamStats& s = r.Streams[c];
    std::printf(
      "| %s | %zu | %lld | %d | %lld | %zu | %.4g | %d | %lld | %s | %d+%d | %.6f | %.6f | "
      "%.6f | %.0f | %.0f |\n",
      name.c_str(), c, static_cast<long long>(mesh.Components[c].Genus), r.FromStream[c],
      static_cast<long long>(s.Roots), s.Candidates, s.Bound, s.Collects, s.Settled,
      s.OverBudget ? "yes" : "no", nh, nt, handles, tunnels, handles + tunnels, run.WallMs,
      run.CpuMs);
    const HandleTunnelStreamStats& n = r.NetStreams[c];
    std::printf("|   loops: %s; net stream: %lld roots, %lld settled, total %.6f; fallback total "
                "%.6f |\n",
      lengths.str().c_str(), static_cast<long long>(n.Roots), n.Settled, n.Total,
      r.FallbackTotal[c]);
  }
}

/** Reduced and unreduced streams give the same loops (the smoke run's check). */
bool SameLoops(const HandleTunnelLoopsResult& a, const HandleTunnelLoopsResult& b)
{
  if (a.Loops.size() != b.Loops.size() || a.FromStream != b.FromStream || a.Types != b.Types)
  {
    return false;
  }
  for (size_t k = 0; k < a.Loops.size(); ++k)
  {
    if (a.Loops[k].Edges != b.Loops[k].Edges)
    {
      return false;
    }
  }
  return true;
}

} // namespace

int main(int argc, char* argv[])
{
  std::vector<std::string> meshes;
  HandleTunnelLoopsOptions options;
  int budget = -1, netSettles = -1;
  bool unreduced = false, fallback = false, smoke = false, noNet = false;
  std::string threads = "all", writeGenus4;
  bench::CommandLine cl(
    "BenchTypedBasis [--budget N] [--unreduced] [--fallback] [--no-net] [--net-settles N] "
    "[--threads 1|all] [--write-genus4 FILE] [--smoke] MESH.off|genus4 ...");
  cl.Int("--budget", budget);
  cl.Int("--net-settles", netSettles);
  cl.Flag("--unreduced", unreduced);
  cl.Flag("--fallback", fallback);
  cl.Flag("--no-net", noNet);
  cl.Flag("--smoke", smoke);
  cl.Text("--threads", threads);
  cl.Text("--write-genus4", writeGenus4);
  cl.Operands(meshes);
  if (!cl.Parse(argc, argv))
  {
    return 2;
  }
  if (!writeGenus4.empty())
  {
    return testing::WriteOffFile(bench::MakeBenchMesh("genus4").Soup, writeGenus4) ? 0 : 1;
  }
  if (budget >= 0)
  {
    options.MaximumCandidates = static_cast<size_t>(budget);
  }
  if (fallback)
  {
    options.MaximumCandidates = 1;
    options.NetStream = false;
  }
  options.ReducePerRoot = !unreduced;
  options.NetStream = !noNet;
  if (netSettles >= 0)
  {
    options.NetSettledVertices = static_cast<size_t>(netSettles);
  }
  testing::Checker check;
  if (smoke)
  {
    meshes = { "tiny" };
  }
  std::printf("| mesh | component | genus | FromStream | roots | candidates | bound | collects | "
              "settled | over budget | loops | handles | tunnels | total | wall ms | CPU ms |\n"
              "|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---|---:|---:|---:|---:|---:|\n");
  for (const std::string& name : meshes)
  {
    PolygonSoup soup;
    if (!LoadMesh(name, soup))
    {
      std::fprintf(stderr, "BenchTypedBasis: cannot read %s\n", name.c_str());
      return 1;
    }
    const SurfaceMesh mesh = BuildSurfaceMesh(soup);
    LinkingOptions lo;
    if (threads != "1")
    {
      lo.For = bench::SMPFor;
    }
    const LinkingContext context(mesh, lo);
    const Run run = Compute(context, options);
    Print(name, mesh, run);
    if (smoke)
    {
      HandleTunnelLoopsOptions other = options;
      other.ReducePerRoot = !options.ReducePerRoot;
      const Run unreducedRun = Compute(context, other);
      check(SameLoops(run.Result, unreducedRun.Result) && run.Result.FromStream[0] == 1,
        "tiny: the reduced stream gives the unreduced stream's loops");
      check(run.Result.Streams[0].Candidates <=
          2 * static_cast<size_t>(mesh.Components[0].Genus * run.Result.Streams[0].Roots),
        "tiny: at most 2g candidates per root");
    }
  }
  return check.Result("BenchTypedBasis");
}
