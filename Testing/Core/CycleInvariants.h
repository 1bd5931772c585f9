// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CycleInvariants.h
 * @brief The topological checks every cycle set must pass, on every test mesh.
 *
 * Exactly 2g cycles per valid component, each a closed edge walk on the mesh, and a mod-2
 * intersection matrix of full rank 2g per component (so the cycles form a homology basis
 * of the capped surface); the signed matrix is antisymmetric.
 */
#ifndef curvaturecycles_CycleInvariants_h
#define curvaturecycles_CycleInvariants_h

#include "FundamentalCycles.h"
#include "Intersection.h"
#include "TestChecker.h"
#include "TestMeshes.h"

namespace curvaturecycles
{
namespace testing
{

/** The three spanning trees of Sec. 3.2 (FundamentalCycleOptions::Tree), for the tests that
 * run on each. */
constexpr TreeKind AllTreeKinds[] = { TreeKind::MinimumSpanning, TreeKind::BreadthFirst,
  TreeKind::ShortestPath };

/** body(test mesh, its surface, tree) for every valid test mesh and each of AllTreeKinds. */
template<typename Body>
void ForEachMeshAndTree(Body&& body)
{
  for (const TestMesh& t : ValidTestMeshes())
  {
    const SurfaceMesh m = BuildSurfaceMesh(t.Soup);
    for (TreeKind kind : AllTreeKinds)
    {
      body(t, m, kind);
    }
  }
}

inline bool IsClosedWalk(const SurfaceMesh& m, const Cycle& c)
{
  const size_t n = c.Vertices.size();
  if (n < 2 || c.Edges.size() != n)
  {
    return false;
  }
  for (size_t i = 0; i < n; ++i)
  {
    const Id e = c.Edges[i];
    if (e < 0 || e >= m.NumberOfEdges())
    {
      return false;
    }
    const Id a = c.Vertices[i], b = c.Vertices[(i + 1) % n];
    const auto& ev = m.EdgeVertices[e];
    if (!((ev[0] == a && ev[1] == b) || (ev[0] == b && ev[1] == a)))
    {
      return false;
    }
  }
  return true;
}

/** Checks count, closedness, rank and antisymmetry; returns the signed matrix. */
inline std::vector<int> CheckCycleSet(Checker& check, const SurfaceMesh& m, const CycleSet& set,
  const std::string& name, bool boundaryGenerators = false)
{
  for (size_t c = 0; c < m.Components.size(); ++c)
  {
    const ComponentInfo& ci = m.Components[c];
    std::vector<Cycle> mine;
    for (const Cycle& cy : set.Cycles)
    {
      if (cy.Component == static_cast<Id>(c))
      {
        mine.push_back(cy);
      }
    }
    const int extra = boundaryGenerators && ci.BoundaryLoops > 0 ? ci.BoundaryLoops - 1 : 0;
    const int expected = ci.Valid() ? 2 * ci.Genus + extra : 0;
    check(static_cast<int>(mine.size()) == expected,
      name + ": component " + std::to_string(c) + " has " + std::to_string(mine.size()) +
        " cycles, expected " + std::to_string(expected));
    for (const Cycle& cy : mine)
    {
      check(IsClosedWalk(m, cy), name + ": closed edge walk");
    }
    if (!boundaryGenerators && !mine.empty())
    {
      const std::vector<int> im = IntersectionMatrix(m, mine);
      const int n = static_cast<int>(mine.size());
      check(RankMod2(im, n) == n, name + ": mod-2 intersection matrix has full rank");
      for (int i = 0; i < n; ++i)
      {
        for (int j = 0; j < n; ++j)
        {
          check(im[i * n + j] == -im[j * n + i], name + ": antisymmetric");
        }
      }
    }
  }
  return IntersectionMatrix(m, set.Cycles);
}

} // namespace testing
} // namespace curvaturecycles

#endif
