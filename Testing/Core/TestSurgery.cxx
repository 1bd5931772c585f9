// SPDX-License-Identifier: BSD-3-Clause
// Surgery (Surgery.h): cutting along loops and capping lowers the genus by one per loop and
// leaves everything away from the cut as it was; small-handle removal on a torus with a tiny
// handle and a tiny tunnel (genus 3 -> 1 with both kinds, 2 with one), the genus drop and
// manifoldness on every test mesh; cutting to disks on every test mesh (bounded,
// multi-component, spheres included), with the seams of three cut graphs compared. The
// per-root reduced candidate stream of the removal (ReducePerRoot, on 2 threads) against the
// unreduced one (serial): the same loops cut, lengths, types, rounds and output surface, on
// meshes with several small handles and tunnels, for each of the three kinds.
#include "GeneratedMeshes.h"
#include "HandleTunnel.h"
#include "LoopTestMeshes.h"
#include "ShortestBasis.h"
#include "Surgery.h"
#include "TestChecker.h"
#include "TestThreads.h"

#include <cmath>
#include <cstdio>

using namespace curvaturecycles;
using namespace curvaturecycles::testing;

namespace
{

/** Faces of the output that come from input faces have the input's points, mapped back. */
bool MapsBack(const PolygonSoup& in, const SurgeryResult& out)
{
  for (Id f = 0; f < out.Soup.NumberOfFaces(); ++f)
  {
    const Id src = out.FaceSource[f];
    if (src == NoId)
    {
      continue;
    }
    const Id n = out.Soup.Offsets[f + 1] - out.Soup.Offsets[f];
    if (n != in.Offsets[src + 1] - in.Offsets[src])
    {
      return false;
    }
    for (Id k = 0; k < n; ++k)
    {
      if (out.PointSource[out.Soup.Connectivity[out.Soup.Offsets[f] + k]] !=
        in.Connectivity[in.Offsets[src] + k])
      {
        return false;
      }
    }
  }
  return true;
}

/** Points of the output that keep their input id keep their coordinates, except `moved`. */
Id MovedPoints(const PolygonSoup& in, const SurgeryResult& out)
{
  Id moved = 0;
  for (Id v = 0; v < in.NumberOfPoints(); ++v)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (out.Soup.Points[3 * v + k] != in.Points[3 * v + k])
      {
        ++moved;
        break;
      }
    }
  }
  return moved;
}

Id Genus(const SurfaceMesh& m)
{
  Id g = 0;
  for (const ComponentInfo& c : m.Components)
  {
    g += c.Valid() ? c.Genus : 0;
  }
  return g;
}

bool AllValid(const SurfaceMesh& m)
{
  for (const ComponentInfo& c : m.Components)
  {
    if (!c.Valid())
    {
      return false;
    }
  }
  return m.Diagnostics.NonManifoldEdges == 0 && m.Diagnostics.NonManifoldVertices == 0;
}

void TestCutAndCap(Checker& check)
{
  const PolygonSoup soup = Torus(16, 10, true);
  const SurfaceMesh m = BuildSurfaceMesh(soup);
  const Cycle meridian = WalkThrough(m, GridLoop(16, 10, 3, 0, 0, 1));
  const Cycle parallel = WalkThrough(m, GridLoop(16, 10, 9, 4, 1, 0));
  for (const Cycle& loop : { meridian, parallel })
  {
    for (double separation : { 0.0, 0.25 })
    {
      SurgeryResult r;
      std::string problem;
      check(CutAndCap(soup, m, { loop }, separation, r, problem), "torus loop cut: " + problem);
      const SurfaceMesh out = BuildSurfaceMesh(r.Soup);
      check(out.Components.size() == 1 && AllValid(out) && out.Components[0].Genus == 0 &&
          out.Components[0].EulerCharacteristic == 2,
        "cutting a torus along one non-trivial loop and capping gives a sphere");
      check(MapsBack(soup, r), "faces away from the cut keep their points");
      check(r.Soup.NumberOfPoints() ==
          soup.NumberOfPoints() + static_cast<Id>(loop.Vertices.size()) + 2,
        "one copy per loop point and two cap centres");
      check(MovedPoints(soup, r) == (separation > 0 ? static_cast<Id>(loop.Vertices.size()) : 0),
        "only the loop's points move, and only with a separation");
    }
  }
  // Two disjoint parallels (independent? no: homologous, together they separate).
  SurgeryResult r;
  std::string problem;
  check(!CutAndCap(soup, m, { meridian, meridian }, 0.25, r, problem) &&
      problem.find("meets") != std::string::npos,
    "overlapping loops are refused: " + problem);
}

/** The generated torus with a tiny handle and a tiny tunnel (Testing/Meshes). */
void TestTinyFeatures(Checker& check)
{
  const GeneratedMesh g = MakeGeneratedMesh(*FindMeshCase("torus-tiny-features"));
  const SurfaceMesh m = BuildSurfaceMesh(g.Soup);
  check(Genus(m) == 3, "torus with tiny features has genus 3");
  // The tiny loops are about 0.78 long (the arch's meridian, a handle loop, and the hole's
  // rim, a tunnel loop), the big torus's 3.8 and 5.7. The arch also makes a small opening
  // over the tube: its rim, about 0.92, is a tunnel loop too. Below 0.92 one kind removes
  // one feature; at 1.5 "tunnels only" fills the opening under the arch as well.
  struct Case
  {
    LoopKinds Kinds;
    double Size;
    Id GenusAfter;
    const char* Name;
  };
  for (const Case& c : { Case{ LoopKinds::HandlesAndTunnels, 0.85, 1, "both, 0.85" },
         Case{ LoopKinds::Handles, 0.85, 2, "handles only, 0.85" },
         Case{ LoopKinds::Tunnels, 0.85, 2, "tunnels only, 0.85" },
         Case{ LoopKinds::HandlesAndTunnels, 1.5, 1, "both, 1.5" },
         Case{ LoopKinds::Handles, 1.5, 2, "handles only, 1.5" },
         Case{ LoopKinds::Tunnels, 1.5, 1, "tunnels only, 1.5" } })
  {
    HandleRemovalOptions o;
    o.MaximumLoopLength = c.Size;
    o.Kinds = c.Kinds;
    const HandleRemovalResult r = RemoveSmallHandles(g.Soup, o);
    const SurfaceMesh out = BuildSurfaceMesh(r.Surface.Soup);
    check(r.Verified && r.GenusBefore == 3 && r.GenusAfter == c.GenusAfter &&
        Genus(out) == c.GenusAfter && AllValid(out) && out.Components.size() == 1,
      std::string("tiny features, ") + c.Name + ": genus 3 -> " + std::to_string(r.GenusAfter) +
        ", manifold");
    check(
      static_cast<Id>(r.Removed.size()) == 3 - c.GenusAfter, std::string(c.Name) + ": loops cut");
    for (const RemovedLoop& l : r.Removed)
    {
      check(l.Length < 0.95,
        std::string(c.Name) + ": a removed loop is one of the tiny ones (" +
          std::to_string(l.Length) + ")");
      check(c.Kinds == LoopKinds::HandlesAndTunnels ||
          l.Type == (c.Kinds == LoopKinds::Handles ? LoopType::Handle : LoopType::Tunnel),
        std::string(c.Name) + ": only loops of the wanted kind");
    }
    check(MapsBack(g.Soup, r.Surface), std::string(c.Name) + ": faces away from the cuts kept");
    const LinkingContext embedded(out, LinkingOptions());
    check(embedded.Embedding(0).Embedded,
      std::string(c.Name) + ": the repaired surface does not intersect itself");
    std::printf("  tiny features, %s: genus %lld -> %lld, loops:", c.Name,
      static_cast<long long>(r.GenusBefore), static_cast<long long>(r.GenusAfter));
    for (const RemovedLoop& l : r.Removed)
    {
      std::printf(" %s %.3f", LoopTypeName(l.Type), l.Length);
    }
    std::printf("\n");
  }
}

/** Removal on every test mesh: the genus drops by the loops cut, the output is manifold. */
void TestRemovalEverywhere(Checker& check)
{
  std::vector<std::pair<std::string, PolygonSoup>> meshes;
  for (const TestMesh& t : ValidTestMeshes())
  {
    meshes.emplace_back(t.Name, t.Soup);
  }
  for (const char* name : { "pretzel2-3k", "pretzel3-3k", "trefoil", "torus-in-sphere",
         "pretzel2-bounded", "multi-tuning" })
  {
    meshes.emplace_back(name, MakeGeneratedMesh(*FindMeshCase(name)).Soup);
  }
  for (const auto& [name, soup] : meshes)
  {
    for (double size : { 1e-6, 2.0, 5.0 })
    {
      HandleRemovalOptions o;
      o.MaximumLoopLength = size;
      const HandleRemovalResult r = RemoveSmallHandles(soup, o);
      const SurfaceMesh in = BuildSurfaceMesh(soup), out = BuildSurfaceMesh(r.Surface.Soup);
      check(r.Verified && Genus(out) == Genus(in) - static_cast<Id>(r.Removed.size()) &&
          out.Components.size() == in.Components.size(),
        name + ", size " + std::to_string(size) + ": genus drops by the loops cut (" +
          std::to_string(Genus(in)) + " -> " + std::to_string(Genus(out)) + ", " +
          std::to_string(r.Removed.size()) + " cut)");
      check(AllValid(out) == AllValid(in), name + ": the output is as manifold as the input");
      check(MapsBack(soup, r.Surface), name + ": faces away from the cuts kept");
      if (size == 1e-6)
      {
        check(r.Removed.empty() && r.Surface.Soup.Points == soup.Points &&
            r.Surface.Soup.Connectivity == soup.Connectivity,
          name + ": nothing shorter than the limit, nothing changes");
      }
      for (const RemovedLoop& l : r.Removed)
      {
        check(l.Length < size && (l.Type == LoopType::Handle || l.Type == LoopType::Tunnel),
          name + ": removed loops are short handles or tunnels");
      }
    }
  }
  // Bounded components are left alone, with a reason.
  HandleRemovalOptions o;
  o.MaximumLoopLength = 100.0;
  const HandleRemovalResult bounded = RemoveSmallHandles(DropFaces(Torus(16, 10, true), { 5 }), o);
  check(bounded.Removed.empty() && !bounded.Problems.empty() &&
      bounded.Problems[0].find("boundary") != std::string::npos,
    "a bounded torus keeps its handle, and says why");
  HandleRemovalOptions zero;
  const HandleRemovalResult refused = RemoveSmallHandles(Torus(16, 10, true), zero);
  check(!refused.Problems.empty() && refused.Removed.empty(), "a size of 0 is refused");
}

/** Everything RemoveSmallHandles returns, compared field by field (lengths exactly). */
bool SameRemoval(const HandleRemovalResult& a, const HandleRemovalResult& b)
{
  bool same = a.Removed.size() == b.Removed.size() && a.GenusBefore == b.GenusBefore &&
    a.GenusAfter == b.GenusAfter && a.Verified == b.Verified && a.Problems == b.Problems &&
    a.Surface.Soup.Points == b.Surface.Soup.Points &&
    a.Surface.Soup.Offsets == b.Surface.Soup.Offsets &&
    a.Surface.Soup.Connectivity == b.Surface.Soup.Connectivity &&
    a.Surface.PointSource == b.Surface.PointSource && a.Surface.FaceSource == b.Surface.FaceSource;
  for (size_t k = 0; same && k < a.Removed.size(); ++k)
  {
    const RemovedLoop &x = a.Removed[k], &y = b.Removed[k];
    same = x.Type == y.Type && x.Length == y.Length && x.Round == y.Round &&
      x.InputPoints == y.InputPoints;
  }
  return same;
}

/**
 * The reduced stream (per root the typed greedy basis of the wanted kinds only, Surgery.h)
 * cuts what the unreduced one cuts: at sizes that take some, all or none of the small
 * features, with each kind; and one kind's stream holds at most g candidates per root.
 */
void TestReducedRemoval(Checker& check)
{
  struct Input
  {
    std::string Name;
    PolygonSoup Soup;
    std::vector<double> Sizes;
  };
  MeshRequest coarse;
  coarse.Faces = 10000;
  std::vector<Input> inputs;
  inputs.push_back({ "torus-small-features 10k",
    MakeGeneratedMesh(*FindMeshCase("torus-small-features"), coarse).Soup,
    { 0.5, 0.7, 0.95, 4.0 } });
  inputs.push_back({ "torus-tiny-features 10k",
    MakeGeneratedMesh(*FindMeshCase("torus-tiny-features"), coarse).Soup, { 0.85, 1.5 } });
  inputs.push_back({ "genus-3 plate", PlateWithCurves(3, true, 4).Soup, { 2.0, 5.0 } });
  inputs.push_back(
    { "pretzel3-3k", MakeGeneratedMesh(*FindMeshCase("pretzel3-3k")).Soup, { 2.0, 5.0 } });
  inputs.push_back({ "coupling", MakeGeneratedMesh(*FindMeshCase("coupling")).Soup, { 1.0, 2.0 } });
  inputs.push_back(
    { "multi-tuning", MakeGeneratedMesh(*FindMeshCase("multi-tuning")).Soup, { 2.0, 5.0 } });
  int compared = 0, cutting = 0, several = 0, handles = 0, tunnels = 0;
  for (const Input& in : inputs)
  {
    for (double size : in.Sizes)
    {
      for (LoopKinds kinds :
        { LoopKinds::HandlesAndTunnels, LoopKinds::Handles, LoopKinds::Tunnels })
      {
        HandleRemovalOptions reduced, all;
        reduced.MaximumLoopLength = all.MaximumLoopLength = size;
        reduced.Kinds = all.Kinds = kinds;
        reduced.Linking.For = ThreadedFor(2);
        all.ReducePerRoot = false;
        const HandleRemovalResult a = RemoveSmallHandles(in.Soup, reduced);
        const HandleRemovalResult b = RemoveSmallHandles(in.Soup, all);
        check(SameRemoval(a, b),
          in.Name + ", size " + std::to_string(size) + ", kinds " +
            std::to_string(static_cast<int>(kinds)) + ": the reduced stream cuts the " +
            std::to_string(b.Removed.size()) + " loops of the unreduced one (cut " +
            std::to_string(a.Removed.size()) + "), the same surface");
        ++compared;
        cutting += !b.Removed.empty();
        several += b.Removed.size() > 1;
        for (const RemovedLoop& l : b.Removed)
        {
          handles += l.Type == LoopType::Handle;
          tunnels += l.Type == LoopType::Tunnel;
        }
      }
    }
  }
  std::printf("  reduced removal: %d runs compared, %d cut loops, %d several; %d handle and %d "
              "tunnel loops cut\n",
    compared, cutting, several, handles, tunnels);
  check(cutting > compared / 2 && several > 0 && handles > 0 && tunnels > 0 && cutting < compared,
    "the comparison covers runs that cut none, one and several loops of both types");

  // One kind's stream: at most g per root, fewer than both kinds'.
  const SurfaceMesh m = BuildSurfaceMesh(inputs[0].Soup);
  const LinkingContext context(m, LinkingOptions());
  const ReferenceLinking ref = ComputeReferenceLinking(context, 0, ReferenceBasis(m));
  std::vector<Id> roots;
  for (const Cycle& r : ref.Cycles)
  {
    roots.insert(roots.end(), r.Vertices.begin(), r.Vertices.end());
  }
  std::sort(roots.begin(), roots.end());
  roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
  const ShortLoopCandidates none(m, 0, roots, 1.5);
  const ShortLoopCandidates both(m, 0, roots, 1.5, 0, {}, &ref);
  const ShortLoopCandidates onlyHandles(m, 0, roots, 1.5, 0, {}, &ref, LoopKinds::Handles);
  const ShortLoopCandidates onlyTunnels(m, 0, roots, 1.5, 0, {}, &ref, LoopKinds::Tunnels);
  const size_t g = static_cast<size_t>(ref.Genus);
  check(ref.Valid && onlyHandles.Size() <= g * roots.size() &&
      onlyTunnels.Size() <= g * roots.size() && onlyHandles.Size() + onlyTunnels.Size() > 0 &&
      onlyHandles.Size() < both.Size() && onlyTunnels.Size() < both.Size() &&
      both.Size() < none.Size(),
    "torus-small-features: candidates of one kind at most g per root (" +
      std::to_string(onlyHandles.Size()) + " handles, " + std::to_string(onlyTunnels.Size()) +
      " tunnels, " + std::to_string(both.Size()) + " both, " + std::to_string(none.Size()) +
      " unreduced, " + std::to_string(roots.size()) + " roots)");
}

/** Cut to disk on every mesh with three cut graphs; returns nothing, prints seam lengths. */
void TestCutToDisk(Checker& check)
{
  std::vector<std::pair<std::string, PolygonSoup>> meshes;
  for (const TestMesh& t : ValidTestMeshes())
  {
    meshes.emplace_back(t.Name, t.Soup);
  }
  for (const char* name : { "pretzel2-3k", "pretzel3-3k", "trefoil", "torus-in-sphere",
         "pretzel2-bounded", "trefoil-bounded", "animal-bounded", "multi-tuning", "ellipsoid" })
  {
    meshes.emplace_back(name, MakeGeneratedMesh(*FindMeshCase(name)).Soup);
  }
  std::printf("  %-22s %12s %12s %12s\n", "seam length", "tree-cotree", "shortest", "fundamental");
  for (const auto& [name, soup] : meshes)
  {
    const SurfaceMesh m = BuildSurfaceMesh(soup);
    const CycleSet treeCotree = ComputeFundamentalCycles(m, {}, FundamentalCycleOptions());
    const ShortestBasisResult shortest = ComputeShortestBasis(m, {}, ShortestBasisOptions());
    const CutGraph graphs[3] = { CutGraphFromTreeCotree(m, treeCotree),
      CutGraphFromCycles(m, shortest.Cycles), CutGraphFromCycles(m, treeCotree.Cycles) };
    Id valid = 0;
    for (const ComponentInfo& c : m.Components)
    {
      valid += c.Valid();
    }
    for (const CutGraph& graph : graphs)
    {
      const CutToDiskResult r = CutToDisk(soup, m, graph);
      const SurfaceMesh out = BuildSurfaceMesh(r.Surface.Soup);
      Id disks = 0;
      for (const ComponentInfo& c : out.Components)
      {
        disks += c.Valid() && c.EulerCharacteristic == 1 && c.BoundaryLoops == 1;
      }
      check(r.Verified && disks == valid && static_cast<Id>(out.Components.size()) == valid,
        name + ": one disk per component (" + std::to_string(disks) + " of " +
          std::to_string(valid) + ")");
      check(MapsBack(soup, r.Surface) && MovedPoints(soup, r.Surface) == 0,
        name + ": glued back along the seams, the disks are the input");
      check(r.Surface.Soup.NumberOfFaces() == soup.NumberOfFaces(), name + ": no face added");
      check(std::abs(r.SeamLength - graph.SeamLength) < 1e-9 * (1 + graph.SeamLength),
        name + ": seam length as the cut graph's");
      bool labelled = r.SeamId.size() == r.SeamEdges.size();
      for (Id id : r.SeamId)
      {
        labelled = labelled && id >= 0;
      }
      check(labelled, name + ": every seam edge has a seam id");
    }
    std::printf("  %-22s %12.3f %12.3f %12.3f\n", name.c_str(), graphs[0].SeamLength,
      graphs[1].SeamLength, graphs[2].SeamLength);
  }
}

} // namespace

int main()
{
  Checker check;
  TestCutAndCap(check);
  TestTinyFeatures(check);
  TestRemovalEverywhere(check);
  TestReducedRemoval(check);
  TestCutToDisk(check);
  return check.Result("TestSurgery");
}
