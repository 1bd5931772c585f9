// SPDX-License-Identifier: BSD-3-Clause
// Bridges and dangling edges of the cograph (Sec. 3.2, Fig. 4) against brute force:
// an edge is a bridge iff deleting it disconnects its ends; a bridge is dangling iff the
// side it cuts off (one of the two parts) is a tree.
#include "Cograph.h"
#include "CycleInvariants.h" // ForEachMeshAndTree
#include "TestChecker.h"
#include "TestMeshes.h"

using namespace curvaturecycles;
using namespace curvaturecycles::testing;

namespace
{

/** Nodes reachable from s without using edge `skip`; counts edges seen there. */
std::vector<unsigned char> Reach(const Multigraph& g, Id s, Id skip, Id& nodes, Id& edges)
{
  std::vector<unsigned char> seen(g.NumberOfNodes, 0);
  std::vector<Id> stack{ s };
  seen[s] = 1;
  nodes = 0;
  edges = 0;
  while (!stack.empty())
  {
    const Id v = stack.back();
    stack.pop_back();
    ++nodes;
    for (Id i = g.Start[v]; i < g.Start[v + 1]; ++i)
    {
      const Id e = g.Incident[i];
      if (e == skip)
      {
        continue;
      }
      const Id x = g.Ends[e][0] == v ? g.Ends[e][1] : g.Ends[e][0];
      edges += (g.Ends[e][0] == v ? 1 : 0) + (g.Ends[e][1] == v ? 1 : 0); // loops twice
      if (!seen[x])
      {
        seen[x] = 1;
        stack.push_back(x);
      }
    }
  }
  edges /= 2;
  return seen;
}

void CompareWithBruteForce(Checker& check, const Multigraph& g, const std::string& name)
{
  const std::vector<unsigned char> bridge = FindBridges(g, {});
  const std::vector<unsigned char> dangling = FindDanglingEdges(g);
  for (Id e = 0; e < static_cast<Id>(g.Ends.size()); ++e)
  {
    if (g.Ends[e][0] == NoId)
    {
      continue;
    }
    Id n0, e0, n1, e1;
    const auto seen = Reach(g, g.Ends[e][0], e, n0, e0);
    const bool isBridge = !seen[g.Ends[e][1]];
    check(bridge[e] == isBridge, name + ": bridge " + std::to_string(e));
    bool isDangling = false;
    if (isBridge)
    {
      Reach(g, g.Ends[e][1], e, n1, e1);
      isDangling = e0 == n0 - 1 || e1 == n1 - 1; // one side is a tree
    }
    check(dangling[e] == isDangling, name + ": dangling " + std::to_string(e));
  }
}

Multigraph RandomMultigraph(unsigned seed, Id nodes, Id edges)
{
  std::mt19937 rng(seed);
  Multigraph g;
  g.NumberOfNodes = nodes;
  for (Id e = 0; e < edges; ++e)
  {
    const Id a = rng() % nodes;
    Id b = rng() % nodes;
    if (rng() % 4 == 0 && e > 0)
    {
      b = g.Ends[e - 1][1]; // parallel edges and chains
    }
    g.Ends.push_back({ a, a == b ? (a + 1) % nodes : b });
  }
  BuildAdjacency(g);
  return g;
}

} // namespace

int main()
{
  Checker check;
  ForEachMeshAndTree(
    [&](const TestMesh& t, const SurfaceMesh& m, TreeKind k)
    {
      const RootedTree tree = BuildSpanningTree(m, k, {});
      const Multigraph g = BuildCograph(m, tree);
      CompareWithBruteForce(check, g, t.Name);
      // Sec. 3.1: E - (V - 1) - (F' - 1) = 2g edges are left over, F' counting virtual faces.
      Id present = 0;
      for (const auto& ends : g.Ends)
      {
        present += ends[0] != NoId;
      }
      Id expected = 0;
      for (const ComponentInfo& ci : m.Components)
      {
        expected += ci.Faces + ci.BoundaryLoops - 1 + 2 * ci.Genus;
      }
      check(present == expected, t.Name + ": cograph edge count");
    });
  for (unsigned seed = 1; seed <= 200; ++seed)
  {
    const Id nodes = 2 + seed % 30;
    CompareWithBruteForce(check, RandomMultigraph(seed, nodes, nodes + seed % 7 - 1), "random");
  }
  return check.Result("TestCographBridges");
}
