// SPDX-License-Identifier: BSD-3-Clause
// Sec. 3.4: the paper's O(gn) greedy with repeated bridge removal and the matroid greedy
// (complement of a maximum spanning tree of the cograph) pick identical edge sets, on the
// test meshes and on many random genus-g surfaces with random weights and ties.
#include "CycleInvariants.h"
#include "GeneratorSelection.h"
#include "TestChecker.h"
#include "TreeLca.h"

using namespace curvaturecycles;
using namespace curvaturecycles::testing;

namespace
{

void Compare(Checker& check, const SurfaceMesh& m, TreeKind kind, const std::vector<double>& w,
  bool geometric, const std::string& name)
{
  const RootedTree tree = BuildSpanningTree(m, kind, w);
  const Multigraph g = BuildCograph(m, tree);
  const std::vector<double> len = CandidateCycleLengths(m, tree, geometric);
  const std::vector<Id> paper = SelectGeneratorsByRepeatedBridges(g, len);
  const std::vector<Id> matroid = SelectGeneratorsByMatroid(g, len);
  check(paper == matroid, name + ": identical generator sets");
  Id expected = 0;
  for (const ComponentInfo& ci : m.Components)
  {
    expected += ci.Valid() ? 2 * ci.Genus : 0;
  }
  check(static_cast<Id>(paper.size()) == expected, name + ": 2g generators");
}

} // namespace

int main()
{
  Checker check;
  ForEachMeshAndTree(
    [&](const TestMesh& t, const SurfaceMesh& m, TreeKind k)
    {
      Compare(check, m, k, {}, false, t.Name);
      Compare(check, m, k, {}, true, t.Name);
    });
  // Random plates: random holes, triangulations, labels and orientations; integer weights
  // in a small range so that ties are frequent.
  for (unsigned seed = 1; seed <= 60; ++seed)
  {
    std::mt19937 rng(seed);
    const int g = 1 + seed % 6;
    std::vector<std::array<int, 2>> holes;
    for (int k = 0; k < g; ++k)
    {
      holes.push_back({ 2 + 3 * k, 2 + 3 * static_cast<int>(rng() % 2) });
    }
    const PolygonSoup soup = Shuffle(HolePlate(3 * g + 2, 8, holes, true, seed), seed, true);
    const SurfaceMesh m = BuildSurfaceMesh(soup);
    check(m.Components.size() == 1 && m.Components[0].Genus == g, "random plate genus");
    std::vector<double> w(m.NumberOfEdges());
    for (double& x : w)
    {
      x = static_cast<double>(rng() % 4);
    }
    Compare(
      check, m, TreeKind::MinimumSpanning, w, seed % 2, "random plate " + std::to_string(seed));
  }
  return check.Result("TestGeneratorSelection");
}
