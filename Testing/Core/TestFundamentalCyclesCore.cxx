// SPDX-License-Identifier: BSD-3-Clause
// Sec. 3 end to end on every test mesh and every option: 2g closed walks per component
// forming a homology basis; tightening keeps homology (same intersection matrix) and
// never lengthens; boundary generators add b-1 loops.
#include "CycleInvariants.h"
#include "CycleTightening.h"
#include "TestChecker.h"

#include <algorithm>

using namespace curvaturecycles;
using namespace curvaturecycles::testing;

namespace
{

std::vector<double> RandomWeights(const SurfaceMesh& m, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> w(m.NumberOfEdges());
  for (double& x : w)
  {
    x = u(rng);
  }
  return w;
}

void CheckAllOptions(Checker& check, const TestMesh& t)
{
  const SurfaceMesh m = BuildSurfaceMesh(t.Soup);
  const std::vector<std::vector<double>> weightSets = { {}, RandomWeights(m, 1) };
  for (TreeKind tree : AllTreeKinds)
  {
    for (CycleLength len : { CycleLength::Hops, CycleLength::Geometric })
    {
      for (const auto& w : weightSets)
      {
        FundamentalCycleOptions o;
        o.Tree = tree;
        o.Length = len;
        o.Tighten = false;
        const std::string name = t.Name + " tree " + std::to_string(static_cast<int>(tree)) +
          " len " + std::to_string(static_cast<int>(len)) + (w.empty() ? "" : " random");
        const CycleSet raw = ComputeFundamentalCycles(m, w, o);
        const std::vector<int> before = CheckCycleSet(check, m, raw, name + " raw");
        o.Tighten = true;
        const CycleSet tight = ComputeFundamentalCycles(m, w, o);
        const std::vector<int> after = CheckCycleSet(check, m, tight, name + " tight");
        check(before == after, name + ": tightening keeps the intersection matrix");
        for (size_t i = 0; i < raw.Cycles.size() && i < tight.Cycles.size(); ++i)
        {
          check(tight.Cycles[i].Length <= raw.Cycles[i].Length + 1e-9, name + ": never longer");
        }
      }
    }
  }
  FundamentalCycleOptions ob;
  ob.BoundaryGenerators = true;
  CheckCycleSet(check, m, ComputeFundamentalCycles(m, {}, ob), t.Name + " boundary", true);
}

/** Tightening of an explicitly bad walk: a zig-zag around a torus meridian. */
void CheckTighteningShortens(Checker& check)
{
  const SurfaceMesh m = BuildSurfaceMesh(Torus(12, 8, true));
  FundamentalCycleOptions o;
  o.Tree = TreeKind::BreadthFirst;
  o.Tighten = false;
  const CycleSet raw = ComputeFundamentalCycles(m, {}, o);
  double total = 0.0, tightTotal = 0.0;
  Id moves = 0;
  for (Cycle c : raw.Cycles)
  {
    total += c.Length;
    moves += TightenCycle(m, c, true);
    tightTotal += c.Length;
    check(IsClosedWalk(m, c), "tightened walk is closed");
  }
  check(moves > 0 && tightTotal < total, "BFS cycles on a torus get shorter when tightened");
}

/**
 * A meridian of a 24 x 8 torus with a hairpin: along ring 3 for 9 steps, across to ring 4,
 * back along ring 4: tightening must shrink the hairpin to a plain 8-edge meridian (on this
 * regular mesh the triangle shortcut already does; the wider search's counting of the
 * backtracking a ring arc creates, which shortens the curvature cycles of irregular meshes,
 * must not get in the way).
 */
void CheckTighteningHairpin(Checker& check)
{
  const int n = 24, m = 8;
  const SurfaceMesh mesh = BuildSurfaceMesh(Torus(n, m, true));
  auto id = [&](int i, int j) { return static_cast<Id>(((i + n) % n) * m + (j + m) % m); };
  Cycle c;
  for (int j = 0; j <= 3; ++j)
  {
    c.Vertices.push_back(id(0, j));
  }
  for (int i = 1; i <= 9; ++i)
  {
    c.Vertices.push_back(id(i, 3));
  }
  for (int i = 9; i >= 0; --i)
  {
    c.Vertices.push_back(id(i, 4));
  }
  for (int j = 5; j < m; ++j)
  {
    c.Vertices.push_back(id(0, j));
  }
  for (size_t k = 0; k < c.Vertices.size(); ++k)
  {
    c.Edges.push_back(FindEdge(mesh, c.Vertices[k], c.Vertices[(k + 1) % c.Vertices.size()]));
  }
  c.Length = WalkLength(mesh, c);
  check(IsClosedWalk(mesh, c) && c.Edges.size() == 2u * 9 + m, "hairpin walk built");
  Cycle narrow = c;
  TightenCycle(mesh, narrow, false);
  TightenCycle(mesh, c, true);
  check(IsClosedWalk(mesh, c) && c.Edges.size() == static_cast<size_t>(m),
    "hairpin meridian tightens to an 8-edge meridian (got " + std::to_string(c.Edges.size()) +
      " edges; triangle shortcuts alone: " + std::to_string(narrow.Edges.size()) + ")");
}

/**
 * The precomputed stars (VertexStars, used by ComputeFundamentalCycles when the walks are
 * long) give the very same tightening as rotating around each vertex: same moves, walks,
 * edges and lengths, bit for bit, with and without the wider search, on the breadth-first
 * cycles (long, zig-zagging walks) and the default ones of every test mesh.
 */
void CheckStarsAgree(Checker& check, const TestMesh& t)
{
  const SurfaceMesh m = BuildSurfaceMesh(t.Soup);
  const VertexStars stars = BuildVertexStars(m);
  check(stars.Start.size() == static_cast<size_t>(m.NumberOfPoints) + 1,
    t.Name + ": one star per point");
  for (TreeKind tree : { TreeKind::BreadthFirst, TreeKind::MinimumSpanning })
  {
    FundamentalCycleOptions o;
    o.Tree = tree;
    o.Tighten = false;
    for (const Cycle& c : ComputeFundamentalCycles(m, {}, o).Cycles)
    {
      for (bool wider : { false, true })
      {
        Cycle a = c, b = c;
        const Id ma = TightenCycle(m, a, wider);
        const Id mb = TightenCycle(m, b, wider, &stars);
        check(ma == mb && a.Vertices == b.Vertices && a.Edges == b.Edges && a.Length == b.Length,
          t.Name + ": tightening with the star table equals the rotations (tree " +
            std::to_string(static_cast<int>(tree)) + (wider ? ", wider)" : ")"));
      }
    }
  }
}

/** A genus-120 plate (a 12 x 10 grid of holes): 240 cycles forming a basis. */
void CheckHighGenus(Checker& check)
{
  std::vector<std::array<int, 2>> holes;
  for (int i = 0; i < 12; ++i)
  {
    for (int j = 0; j < 10; ++j)
    {
      holes.push_back({ 2 + 3 * i, 2 + 3 * j });
    }
  }
  const SurfaceMesh m = BuildSurfaceMesh(HolePlate(38, 32, holes, true, 5));
  check(m.Components.size() == 1 && m.Components[0].Genus == 120, "genus-120 plate topology");
  for (SelectionMethod sel : { SelectionMethod::Matroid, SelectionMethod::RepeatedBridges })
  {
    FundamentalCycleOptions o;
    o.Selection = sel;
    CheckCycleSet(check, m, ComputeFundamentalCycles(m, {}, o), "genus-120 plate");
  }
}

/** Progress is reported in increasing fractions, and returning false aborts (empty result). */
void CheckProgressAndAbort(Checker& check)
{
  const SurfaceMesh m = BuildSurfaceMesh(GenusPlate(3, true));
  struct Log
  {
    std::vector<double> Values;
    double AbortAt;
  };
  auto progress = [](void* data, double f)
  {
    auto* log = static_cast<Log*>(data);
    log->Values.push_back(f);
    return f < log->AbortAt;
  };
  Log all{ {}, 2.0 };
  const CycleSet full = ComputeFundamentalCycles(m, {}, FundamentalCycleOptions(), progress, &all);
  check(full.Cycles.size() == 6 && !all.Values.empty() && all.Values.back() == 1.0,
    "progress reaches 1");
  check(std::is_sorted(all.Values.begin(), all.Values.end()), "progress increases");
  Log stop{ {}, 0.4 };
  const CycleSet aborted =
    ComputeFundamentalCycles(m, {}, FundamentalCycleOptions(), progress, &stop);
  check(aborted.Cycles.empty() && aborted.Roles.empty(), "abort gives an empty result");
}

} // namespace

int main()
{
  Checker check;
  for (const TestMesh& t : ValidTestMeshes())
  {
    CheckAllOptions(check, t);
    CheckStarsAgree(check, t);
  }
  CheckTighteningShortens(check);
  CheckTighteningHairpin(check);
  CheckHighGenus(check);
  CheckProgressAndAbort(check);
  return check.Result("TestFundamentalCyclesCore");
}
