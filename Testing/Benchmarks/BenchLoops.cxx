// SPDX-License-Identifier: BSD-3-Clause
// Issue 13: handle / tunnel classification, small-handle removal and cutting to disks.
//  1. On a benchmark mesh (BenchMeshes.h, default genus4, ~500k faces): the cycle stage
//     (Sec. 3, min-curvature weights, the defaults) and what classifying its cycles adds:
//     the context (one pass for the signed volume), the push-offs and linking numbers
//     (ClassifyLoops, and its parts timed on their own: near triangles, push-offs, linking
//     numbers, the rest by difference; shares of the cycle stage by wall and by CPU); the
//     self-intersection search (CheckEmbedding) on its own; each filter (vtkHandleTunnelLoops
//     on given cycles and computing the basis, vtkRemoveSmallHandles, vtkCutToDisk) through
//     VTK as a user runs it, 2 threads.
//  2. Seam lengths of one disk per component on the test meshes (TestMeshes.h and the
//     generated surfaces of Testing/Meshes, tuning and held-out sets): the tree-cotree cut
//     graph, ours (the shortest basis joined by shortest paths), ours along the tree-cotree
//     cycles, and libigl's cut_to_disk as its documentation describes it (Gu et al.'s
//     triangle deletion: a breadth-first dual tree from a seed face, the remaining edges
//     pruned of dangling branches), implemented here.
//  3. The command line as a whole process on the mesh written as OFF: plain, and with
//     --loops handle-tunnel, --remove-handles, --cut (wall time, peak RSS by wait4).
//
// Usage: BenchLoops [--mesh NAME] [--repeat N] [--cli PATH|none] [--workdir DIR]
//                   [--no-seams] [--classification] [--smoke]
//        BenchLoops --digest|--digest-no-typed [MAXFACES]
//        BenchLoops [--mesh NAME] --profile N
// --classification: part 1's cycle stage and classification rows only (for profiling).
// --smoke (the CTest run): the tiny mesh, asserts labels on every cycle, the checks passed,
// one disk per component for every cut graph; no time is asserted.
// --profile N: the cycle stage once, then only N x (LinkingContext + ClassifyLoops), for
// a profiler (valgrind --tool=callgrind, perf record); prints the mean time of one.
// --digest (for changes that must keep every result): one line of fingerprints per surface
// (test meshes, the loop tests' space surfaces and their reverses, catalog cases up to
// MAXFACES faces, default 12000): diff the output of two builds. --digest-no-typed leaves
// out ComputeHandleTunnelLoops (the slow part).
#include "BenchCommon.h"
#include "BenchMeshes.h"

#include "ArrayNames.h"
#include "CandidateStreams.h"
#include "FundamentalCycles.h"
#include "GeneratedMeshes.h"
#include "HandleTunnel.h"
#include "Linking.h"
#include "LoopTestMeshes.h"
#include "MeshFiles.h"
#include "ShortestBasis.h"
#include "Surgery.h"
#include "TestChecker.h"
#include "TestMeshes.h"
#include "vtkCutToDisk.h"
#include "vtkFundamentalCycles.h"
#include "vtkHandleTunnelLoops.h"
#include "vtkRemoveSmallHandles.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>

#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#ifndef CURVATURECYCLES_CLI_PATH
#define CURVATURECYCLES_CLI_PATH ""
#endif

using namespace curvaturecycles;

namespace
{

using bench::Best;
using bench::Timing;

vtkSmartPointer<vtkPolyData> ToPolyData(const PolygonSoup& soup)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(soup.NumberOfPoints());
  for (Id v = 0; v < soup.NumberOfPoints(); ++v)
  {
    points->SetPoint(v, &soup.Points[3 * static_cast<size_t>(v)]);
  }
  vtkNew<vtkCellArray> polys;
  for (Id f = 0; f < soup.NumberOfFaces(); ++f)
  {
    polys->InsertNextCell(soup.Offsets[f + 1] - soup.Offsets[f]);
    for (Id c = soup.Offsets[f]; c < soup.Offsets[f + 1]; ++c)
    {
      polys->InsertCellPoint(soup.Connectivity[c]);
    }
  }
  pd->SetPoints(points);
  pd->SetPolys(polys);
  return pd;
}

testing::Checker Check; // the tests' one checker (Testing/Core/TestChecker.h)

/** FNV-1a over bytes: the digest mode's fingerprints. */
struct Fingerprint
{
  std::uint64_t H = 1469598103934665603ull;
  void Bytes(const void* p, size_t n)
  {
    const auto* b = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i)
    {
      this->H = (this->H ^ b[i]) * 1099511628211ull;
    }
  }
  template<typename T>
  void Add(const T& x)
  {
    this->Bytes(&x, sizeof(T));
  }
  void Add(const std::string& x)
  {
    this->Add(x.size());
    this->Bytes(x.data(), x.size());
  }
  template<typename T>
  void Add(const std::vector<T>& v)
  {
    this->Add(v.size());
    for (const T& x : v)
    {
      this->Add(x);
    }
  }
  void Add(const Vec3& v) { this->Bytes(v.data(), 3 * sizeof(double)); }
  void Add(const LoopClassification& l)
  {
    this->Add(l.Types);
    this->Add(l.Problems);
    this->Add(l.LinkingMatrix);
    this->Add(l.ComponentProblems);
    this->Add(l.MaximumRoundingError);
    this->Add(l.SegmentPairs);
  }
};

/** A table row; with a reference, the shares of its wall and of its CPU time. */
void Row(const char* what, const Timing& t, const Timing* reference = nullptr)
{
  const auto share = [](double x, double of)
  { return std::to_string(static_cast<int>(100.0 * x / of + 0.5)) + "%"; };
  std::printf("| %s | %.1f | %.1f | %s | %s |\n", what, t.Wall, t.Cpu,
    reference ? share(t.Wall, reference->Wall).c_str() : "",
    reference ? share(t.Cpu, reference->Cpu).c_str() : "");
}

/** The parts of ClassifyLoops(ctx, cycles, cycles) on a one-component mesh, each called as
 * ClassifyComponent and ComputeReferenceLinking call it: the near triangles (of the cycles
 * and the reference cycles not among them: here the cycles), the push-offs, the linking
 * numbers. */
struct ClassificationParts
{
  Timing Near, Push, Linking;
};
ClassificationParts TimeClassificationParts(
  int repeat, const LinkingContext& ctx, const std::vector<Cycle>& cycles)
{
  std::vector<const Cycle*> list;
  for (const Cycle& c : cycles)
  {
    list.push_back(&c);
  }
  ClassificationParts parts;
  NearbyTriangles nearby;
  parts.Near = Best(repeat, [&] { nearby = ctx.TrianglesNear(list); });
  std::vector<PushedCycle> pushed;
  std::vector<std::string> why;
  parts.Push = Best(repeat,
    [&]
    {
      pushed.clear();
      why.clear();
      ctx.PushOffAll(list, pushed, why, &nearby);
    });
  std::vector<std::vector<Vec3>> inner, outer;
  double offset = 1e300;
  for (const PushedCycle& p : pushed)
  {
    inner.push_back(p.Inner);
    outer.push_back(p.Outer);
    for (double d : p.Offset)
    {
      offset = std::min(offset, d);
    }
  }
  parts.Linking =
    Best(repeat, [&] { ComputeLinkingNumbers(inner, outer, 0.25 * offset, ctx.Options()); });
  return parts;
}

/** Part 1 on one mesh. */
void BenchmarkClassification(
  const std::string& name, int repeat, bool smoke, bool filters, int profile = 0)
{
  const bench::BenchMesh bm = bench::MakeBenchMesh(name);
  const SurfaceMesh mesh = BuildSurfaceMesh(bm.Soup);
  const std::vector<double> weights = bench::MinCurvatureWeights(bm.Soup, mesh);
  FundamentalCycleOptions co;
  co.For = bench::SMPFor;
  CycleSet set;
  const Timing cycles = Best(repeat, [&] { set = ComputeFundamentalCycles(mesh, weights, co); });
  size_t edges = 0;
  for (const Cycle& c : set.Cycles)
  {
    edges += c.Edges.size();
  }
  LinkingOptions lo;
  lo.CheckEmbedding = false;
  lo.For = bench::SMPFor;
  if (profile > 0)
  {
    // Nothing but the classification, for a profiler: context + ClassifyLoops, N times.
    const double c0 = bench::ProcessCpuMs();
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < profile; ++k)
    {
      const LinkingContext ctx(mesh, lo);
      ClassifyLoops(ctx, set.Cycles, set.Cycles);
    }
    const double wall =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%s: %d x (context + ClassifyLoops): %.2f ms wall, %.2f ms CPU each\n",
      name.c_str(), profile, wall / profile, (bench::ProcessCpuMs() - c0) / profile);
    return;
  }
  const Timing context = Best(repeat, [&] { LinkingContext ctx(mesh, lo); });
  const LinkingContext ctx(mesh, lo);
  LoopClassification labels;
  const Timing classify =
    Best(repeat, [&] { labels = ClassifyLoops(ctx, set.Cycles, set.Cycles); });
  LinkingOptions checked = lo;
  checked.CheckEmbedding = true;
  bool embedded = false;
  const Timing embedding = Best(repeat,
    [&]
    {
      LinkingContext full(mesh, checked);
      embedded = full.Embedding(0).Embedded;
    });
  int counts[5] = { 0, 0, 0, 0, 0 };
  for (LoopType t : labels.Types)
  {
    ++counts[static_cast<int>(t) + 1];
  }
  Check(counts[0] == 0 && labels.ComponentProblems[0].empty(),
    name + ": every cycle labelled (" + labels.ComponentProblems[0] + ")");
  Check(embedded, name + ": the benchmark surface is embedded");
  Check(bm.Soup.NumberOfFaces() == 0 || mesh.Components.size() == 1,
    name + ": one component (the parts below are timed as for one)");
  const ClassificationParts parts = TimeClassificationParts(repeat, ctx, set.Cycles);
  const Timing rest{ classify.Wall - parts.Near.Wall - parts.Push.Wall - parts.Linking.Wall,
    classify.Cpu - parts.Near.Cpu - parts.Push.Cpu - parts.Linking.Cpu };
  const Timing sum{ context.Wall + classify.Wall, context.Cpu + classify.Cpu };
  Fingerprint labelPrint;
  labelPrint.Add(labels);
  std::printf("\n%s: %d faces, genus %d, %zu cycles of %zu edges (min weights): %d handle, %d "
              "tunnel, %d mixed; %lld Gauss terms, rounding error %.1e\n",
    name.c_str(), mesh.NumberOfRealFaces, bm.Genus, set.Cycles.size(), edges, counts[1], counts[2],
    counts[3], static_cast<long long>(labels.SegmentPairs), labels.MaximumRoundingError);
  std::printf("fingerprint of ClassifyLoops(ctx, cycles, cycles) (types, matrix, problems, "
              "rounding error, Gauss terms): %016llx\n\n",
    static_cast<unsigned long long>(labelPrint.H));
  std::printf("| stage | wall ms | CPU ms | of the cycle stage (wall) | (CPU) |\n"
              "|---|---:|---:|---:|---:|\n");
  Row("cycle stage (Sec. 3, min weights)", cycles);
  Row("classification: context (LinkingContext: signed volume, one pass)", context, &cycles);
  Row("classification: ClassifyLoops (near triangles, push-offs, linking numbers, checks)",
    classify, &cycles);
  Row("  of it: near triangles (TrianglesNear)", parts.Near, &cycles);
  Row("  of it: push-offs (PushOffAll)", parts.Push, &cycles);
  Row("  of it: linking numbers (ComputeLinkingNumbers)", parts.Linking, &cycles);
  Row("  of it: checks and the rest (ClassifyLoops minus the three above)", rest, &cycles);
  Row("classification, total (context + ClassifyLoops)", sum, &cycles);
  Row("self-intersection search (CheckEmbedding), alone", embedding, &cycles);
  if (smoke || !filters)
  {
    return;
  }
  // The filters as a user runs them (defaults: CheckEmbedding on).
  vtkSmartPointer<vtkPolyData> surface = ToPolyData(bm.Soup);
  vtkNew<vtkFundamentalCycles> fundamental;
  fundamental->SetInputData(surface);
  fundamental->Update();
  const Timing labelled = Best(repeat,
    [&]
    {
      vtkNew<vtkHandleTunnelLoops> f;
      f->SetInputData(0, surface);
      f->SetInputData(1, fundamental->GetOutput(0));
      f->Update();
    });
  Row("vtkHandleTunnelLoops, the cycles of vtkFundamentalCycles", labelled, &cycles);
  const Timing basis = Best(repeat,
    [&]
    {
      vtkNew<vtkHandleTunnelLoops> f;
      f->SetInputData(surface);
      f->Update();
    });
  Row("vtkHandleTunnelLoops, g + g basis (shortest basis by type)", basis, &cycles);
  const Timing removal = Best(repeat,
    [&]
    {
      vtkNew<vtkRemoveSmallHandles> f;
      f->SetInputData(surface);
      f->SetMaximumLoopLength(5.0); // in cells: nothing that short, the search still runs
      f->Update();
    });
  Row("vtkRemoveSmallHandles, MaximumLoopLength 5 (nothing to cut)", removal, &cycles);
  for (int mode : { vtkCutToDisk::SHORTEST_BASIS, vtkCutToDisk::TREE_COTREE })
  {
    double seam = 0.0;
    const Timing cut = Best(repeat,
      [&]
      {
        vtkNew<vtkCutToDisk> f;
        f->SetInputData(surface);
        f->SetSeamCycles(mode);
        f->Update();
        vtkDataArray* a = vtkDataArray::SafeDownCast(
          f->GetOutput(0)->GetFieldData()->GetAbstractArray(ArrayNames::SeamLength));
        seam = a ? a->GetTuple1(0) : -1;
      });
    Row(mode == vtkCutToDisk::SHORTEST_BASIS ? "vtkCutToDisk, shortest basis seams"
                                             : "vtkCutToDisk, tree-cotree seams",
      cut, &cycles);
    std::printf("|   seam length %.1f | | | | |\n", seam);
  }
}

/** One line of the digest: one fingerprint per result, in a fixed order. */
void DigestSurface(const std::string& name, const PolygonSoup& soup, bool typed)
{
  const SurfaceMesh mesh = BuildSurfaceMesh(soup);
  const CycleSet fundamental = ComputeFundamentalCycles(mesh, {}, FundamentalCycleOptions());
  const std::vector<Cycle>& cycles = fundamental.Cycles;
  std::vector<const Cycle*> list;
  for (const Cycle& c : cycles)
  {
    list.push_back(&c);
  }
  std::printf("%s: %d faces", name.c_str(), mesh.NumberOfRealFaces);
  for (bool checked : { true, false })
  {
    LinkingOptions lo;
    lo.CheckEmbedding = checked;
    lo.For = bench::SMPFor;
    const LinkingContext ctx(mesh, lo);
    Fingerprint context, own, self, pushNear, pushAll, loops;
    for (size_t c = 0; c < mesh.Components.size(); ++c)
    {
      context.Add(ctx.Problem(static_cast<Id>(c)));
      context.Add(ctx.OutwardSign(static_cast<Id>(c)));
    }
    own.Add(ClassifyLoops(ctx, cycles));
    self.Add(ClassifyLoops(ctx, cycles, cycles));
    const NearbyTriangles near = ctx.TrianglesNear(list);
    for (const NearbyTriangles* index : { &near, static_cast<const NearbyTriangles*>(nullptr) })
    {
      std::vector<PushedCycle> pushed;
      std::vector<std::string> why;
      const std::vector<unsigned char> ok = ctx.PushOffAll(list, pushed, why, index);
      Fingerprint& f = index ? pushNear : pushAll;
      f.Add(ok);
      f.Add(why);
      for (const PushedCycle& p : pushed)
      {
        f.Add(p.Inner);
        f.Add(p.Outer);
        f.Add(p.Offset);
      }
    }
    std::printf(" | %s: context %016llx own %016llx self %016llx push %016llx/%016llx near %zu",
      checked ? "checked" : "trusted", static_cast<unsigned long long>(context.H),
      static_cast<unsigned long long>(own.H), static_cast<unsigned long long>(self.H),
      static_cast<unsigned long long>(pushNear.H), static_cast<unsigned long long>(pushAll.H),
      near.Triangles.Vertices.size());
    if (typed && checked)
    {
      const HandleTunnelLoopsResult r = ComputeHandleTunnelLoops(ctx);
      loops.Add(r.Types);
      loops.Add(r.Problems);
      loops.Add(r.FromStream);
      for (const Cycle& c : r.Loops)
      {
        loops.Add(c.Vertices);
        loops.Add(c.Edges);
      }
      std::printf(" typed %016llx", static_cast<unsigned long long>(loops.H));
    }
  }
  std::printf("\n");
  std::fflush(stdout);
}

/**
 * --digest: fingerprints of everything the classification computes (context problems and
 * orientation, ClassifyLoops against the reference basis and against the cycles themselves,
 * every push-off's bits with the near set and with all triangles, the typed loops of
 * ComputeHandleTunnelLoops), with and without the embedding check, on the test meshes, the
 * loop tests' space surfaces (each also reversed) and the catalog cases up to maxFaces.
 * Two builds agree iff their outputs are the same text (the near-set size is printed too).
 */
void Digest(Id maxFaces, bool typed)
{
  for (const testing::TestMesh& t : testing::ValidTestMeshes())
  {
    DigestSurface(t.Name, t.Soup, typed);
  }
  std::vector<testing::SpaceSurface> space = { testing::TorusWithCurves(16, 10),
    testing::TorusWithCurves(20, 6, 2.0, 0.5), testing::TrefoilWithCurves(60, 6, 0.35),
    testing::TrefoilWithCurves(90, 8, 0.35), testing::TrefoilWithCurves(120, 8, 0.35),
    testing::TrefoilWithCurves(180, 10, 0.35) };
  const char* names[] = { "torus 16x10", "thin torus 20x6", "trefoil 60x6", "trefoil 90x8",
    "trefoil 120x8", "trefoil 180x10" };
  for (size_t k = 0; k < space.size(); ++k)
  {
    space[k].Name = names[k];
  }
  for (int g : { 2, 3 })
  {
    for (unsigned seed = 0; seed < 9; ++seed)
    {
      space.push_back(testing::PlateWithCurves(g, true, seed));
      space.back().Name += " seed " + std::to_string(seed);
    }
  }
  testing::SpaceSurface inSphere = testing::TorusWithCurves(16, 10);
  inSphere.Name = "torus in a sphere";
  inSphere.Soup = testing::Concatenate({ inSphere.Soup, testing::UvSphere(4.0) });
  space.push_back(inSphere);
  for (const testing::SpaceSurface& sp : space)
  {
    DigestSurface(sp.Name, sp.Soup, typed);
    DigestSurface(sp.Name + " reversed", testing::Reversed(sp.Soup), typed);
  }
  for (const testing::MeshCase& c : testing::MeshCatalog())
  {
    if (c.Defaults.Faces <= maxFaces)
    {
      DigestSurface(c.Name, testing::MakeGeneratedMesh(c).Soup, typed);
    }
  }
}

/** libigl's cut_to_disk as documented: a breadth-first dual tree from a seed face per
 * component (triangle deletion), the edges it does not cross pruned. */
CutGraph LibiglStyleCutGraph(const SurfaceMesh& m)
{
  std::vector<Id> order;
  std::vector<unsigned char> seen(m.NumberOfRealFaces, 0);
  for (Id seed = 0; seed < m.NumberOfRealFaces; ++seed)
  {
    if (seen[seed] || !m.Components[m.FaceComponent[seed]].Valid())
    {
      continue;
    }
    std::vector<Id> queue{ seed };
    seen[seed] = 1;
    for (size_t k = 0; k < queue.size(); ++k)
    {
      const Id f = queue[k];
      for (Id h = m.FaceOffsets[f]; h < m.FaceOffsets[f + 1]; ++h)
      {
        const Id t = m.HalfEdgeTwin[h];
        const Id g = t == NoId ? NoId : m.HalfEdgeFace[t];
        if (g != NoId && !m.IsVirtualFace(g) && !seen[g])
        {
          seen[g] = 1;
          queue.push_back(g);
          order.push_back(m.HalfEdgeEdge[h]); // deleting g across this edge
        }
      }
    }
  }
  return CutGraphFromDualTree(m, order);
}

/** Part 2: seam lengths, one disk per component verified for every cut graph. */
void BenchmarkSeams(bool smoke)
{
  std::vector<std::pair<std::string, PolygonSoup>> meshes;
  for (const testing::TestMesh& t : testing::ValidTestMeshes())
  {
    meshes.emplace_back(t.Name, t.Soup);
  }
  const char* generated[] = { "pretzel2-3k", "pretzel3-12k", "trefoil", "torus-bumps", "animal",
    "torus-tiny-features", "torus-in-sphere", "pretzel2-bounded", "trefoil-bounded",
    "animal-bounded", "multi-tuning", "pretzel2-uneven-6k", "pretzel3-bent-6k", "eight", "elephant",
    "two-trefoils", "pretzel3-bent-bounded", "eight-bounded", "multi-heldout" };
  for (const char* name : generated)
  {
    if (!smoke || std::string(name) == "pretzel2-3k" || std::string(name) == "trefoil-bounded")
    {
      const testing::MeshCase* c = testing::FindMeshCase(name);
      meshes.emplace_back(
        std::string(name) + (c->Set == testing::MeshSet::HeldOut ? " (held-out)" : ""),
        testing::MakeGeneratedMesh(*c).Soup);
    }
  }
  std::printf("\n| mesh | faces | tree-cotree | ours: shortest basis | ours: tree-cotree cycles | "
              "libigl-style | ours / tree-cotree | ours / libigl |\n"
              "|---|---:|---:|---:|---:|---:|---:|---:|\n");
  double sums[4] = { 0, 0, 0, 0 };
  for (const auto& [name, soup] : meshes)
  {
    const SurfaceMesh m = BuildSurfaceMesh(soup);
    const CycleSet treeCotree = ComputeFundamentalCycles(m, {}, FundamentalCycleOptions());
    const ShortestBasisResult shortest = ComputeShortestBasis(m, {}, ShortestBasisOptions());
    const CutGraph graphs[4] = { CutGraphFromTreeCotree(m, treeCotree),
      CutGraphFromCycles(m, shortest.Cycles), CutGraphFromCycles(m, treeCotree.Cycles),
      LibiglStyleCutGraph(m) };
    for (int k = 0; k < 4; ++k)
    {
      Check(CutToDisk(soup, m, graphs[k]).Verified,
        name + ": one disk per component, cut graph " + std::to_string(k));
      sums[k] += graphs[k].SeamLength;
    }
    const auto ratio = [](double a, double b) { return b > 0 ? a / b : 1.0; };
    std::printf("| %s | %d | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |\n", name.c_str(),
      m.NumberOfRealFaces, graphs[0].SeamLength, graphs[1].SeamLength, graphs[2].SeamLength,
      graphs[3].SeamLength, ratio(graphs[1].SeamLength, graphs[0].SeamLength),
      ratio(graphs[1].SeamLength, graphs[3].SeamLength));
  }
  std::printf("| total | | %.1f | %.1f | %.1f | %.1f | %.2f | %.2f |\n", sums[0], sums[1], sums[2],
    sums[3], sums[1] / sums[0], sums[1] / sums[3]);
}

/**
 * Part 2b: how short the g + g basis of vtkHandleTunnelLoops is. Per closed component of
 * the generated shapes: the exact shortest basis (a lower bound for every basis, typed or
 * not) and the handle-and-tunnel basis the filter builds from it (the greedy by type over
 * the shortest cycles, the cover search for the types they lack).
 */
void BenchmarkBasisLengths()
{
  const char* shapes[] = { "pretzel2-3k", "pretzel3-12k", "trefoil", "torus-bumps", "animal",
    "torus-tiny-features", "torus-in-sphere", "multi-tuning", "pretzel2-uneven-6k",
    "pretzel3-bent-6k", "eight", "elephant", "two-trefoils", "multi-heldout" };
  std::printf("\n| mesh | component | genus | shortest basis | handle + tunnel basis | ratio | "
              "from the cover | complete |\n|---|---:|---:|---:|---:|---:|---:|---|\n");
  double sums[2] = { 0, 0 };
  for (const char* name : shapes)
  {
    const testing::MeshCase* mc = testing::FindMeshCase(name);
    const PolygonSoup soup = testing::MakeGeneratedMesh(*mc).Soup;
    const SurfaceMesh m = BuildSurfaceMesh(soup);
    const LinkingContext ctx(m, LinkingOptions());
    const std::vector<Cycle> reference = ReferenceBasis(m);
    const ShortestBasisResult shortest = ComputeShortestBasis(m, {}, ShortestBasisOptions());
    for (Id c = 0; c < static_cast<Id>(m.Components.size()); ++c)
    {
      if (!m.Components[c].Valid() || m.Components[c].Genus == 0 || !ctx.Classifiable(c))
      {
        continue;
      }
      const ReferenceLinking ref = ComputeReferenceLinking(ctx, c, reference);
      std::vector<Cycle> mine;
      double lower = 0.0;
      for (const Cycle& cy : shortest.Cycles)
      {
        if (cy.Component == c)
        {
          mine.push_back(cy);
          lower += cy.Length;
        }
      }
      const HandleTunnelBasis basis = ComputeHandleTunnelBasis(ref, testing::StreamOf(mine));
      double length = 0.0;
      for (const Cycle& l : basis.Loops)
      {
        length += l.Length;
      }
      Check(ref.Valid && basis.Complete, std::string(name) + ": g + g basis complete");
      Check(length >= lower * (1.0 - 1e-9),
        std::string(name) + ": no basis is shorter than the shortest basis");
      sums[0] += lower;
      sums[1] += length;
      std::printf("| %s%s | %lld | %lld | %.3f | %.3f | %.3f | %lld | %s |\n", name,
        mc->Set == testing::MeshSet::HeldOut ? " (held-out)" : "", static_cast<long long>(c),
        static_cast<long long>(m.Components[c].Genus), lower, length,
        lower > 0 ? length / lower : 1.0, static_cast<long long>(basis.CoverLoops),
        basis.Complete ? "yes" : "no");
    }
  }
  std::printf("| total | | | %.2f | %.2f | %.3f | | |\n", sums[0], sums[1], sums[1] / sums[0]);
}

/** Part 3. */
void BenchmarkCli(const std::string& cli, const std::string& name, const std::string& dir)
{
  ::mkdir(dir.c_str(), 0755);
  const std::string input = dir + "/" + name + ".off", out = dir + "/cycles.vtp";
  testing::WriteOffFile(bench::MakeBenchMesh(name).Soup, input);
  const std::vector<std::pair<const char*, std::vector<std::string>>> runs = {
    { "plain", { input, "-o", out } },
    { "--loops handle-tunnel", { input, "-o", out, "--loops", "handle-tunnel" } },
    { "--remove-handles 5",
      { input, "-o", out, "--remove-handles", "5", "--repaired", dir + "/repaired.vtp" } },
    { "--cut disk.vtp", { input, "-o", out, "--cut", dir + "/disk.vtp" } },
  };
  std::printf(
    "\n| curvature-cycles %s.off | wall s | peak RSS MiB |\n|---|---:|---:|\n", name.c_str());
  for (const auto& [label, args] : runs)
  {
    double seconds = 0, peak = 0;
    const bool ok = bench::RunCli(cli, args, seconds, peak);
    Check(ok, std::string("curvature-cycles ") + label);
    std::printf("| %s | %.2f | %.0f |\n", label, seconds, peak);
  }
}

} // namespace

int main(int argc, char* argv[])
{
  std::string mesh = "genus4", cli = CURVATURECYCLES_CLI_PATH, dir = "/tmp/curvaturecycles-loops";
  int repeat = 3;
  bool smoke = false, seams = true, filters = true, digest = false, typed = true;
  Id digestFaces = 12000;
  int profile = 0;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--smoke")
    {
      smoke = true;
    }
    else if (a == "--no-seams")
    {
      seams = false;
    }
    else if (a == "--digest" || a == "--digest-no-typed")
    {
      digest = true;
      typed = a == "--digest";
      if (i + 1 < argc && argv[i + 1][0] != '-')
      {
        digestFaces = std::atoi(argv[++i]);
      }
    }
    else if (i + 1 < argc && a == "--profile")
    {
      profile = std::max(1, std::atoi(argv[++i]));
      seams = filters = false;
      cli = "none";
      repeat = 1;
    }
    else if (a == "--classification")
    {
      seams = filters = false;
      cli = "none";
    }
    else if (i + 1 < argc && a == "--mesh")
    {
      mesh = argv[++i];
    }
    else if (i + 1 < argc && a == "--repeat")
    {
      repeat = std::max(1, std::atoi(argv[++i]));
    }
    else if (i + 1 < argc && a == "--cli")
    {
      cli = argv[++i];
    }
    else if (i + 1 < argc && a == "--workdir")
    {
      dir = argv[++i];
    }
    else
    {
      std::fprintf(stderr,
        "usage: BenchLoops [--mesh NAME] [--repeat N] [--cli PATH|none] "
        "[--workdir DIR] [--no-seams] [--classification] [--smoke]\n"
        "       BenchLoops --digest|--digest-no-typed [MAXFACES]\n"
        "       BenchLoops [--mesh NAME] --profile N\n");
      return 2;
    }
  }
  if (smoke)
  {
    mesh = "tiny";
    repeat = 1;
  }
  if (digest)
  {
    Digest(digestFaces, typed);
    return 0;
  }
  std::printf("threads: %d\n", vtkSMPTools::GetEstimatedNumberOfThreads());
  BenchmarkClassification(mesh, repeat, smoke, filters, profile);
  if (seams)
  {
    BenchmarkSeams(smoke);
    if (!smoke)
    {
      BenchmarkBasisLengths();
    }
  }
  if (!smoke && cli != "none" && !cli.empty())
  {
    BenchmarkCli(cli, mesh, dir);
  }
  std::printf("\n");
  return Check.Result("BenchLoops checks");
}
