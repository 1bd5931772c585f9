// SPDX-License-Identifier: BSD-3-Clause
// Sec. 4.1 cost: the contour walk (O(n) once) and the O(1) crossing query against the
// push-off count (O(cycle length) per pair) on triangulated tori of growing size.
//
//   BenchContourCrossing          the table (tori up to 1000 x 1000, 2M triangles)
//   BenchContourCrossing --smoke  a small torus; fails if a sampled query disagrees
#include "ContourCrossing.h"
#include "Intersection.h"
#include "SpanningTree.h"
#include "SurfaceMesh.h"
#include "TestMeshes.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

using namespace curvaturecycles;

namespace
{

double Seconds(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/** Returns the number of sampled pairs where the O(1) test and the push-off disagree. */
long long Run(int n, int pushOffPairs)
{
  using Clock = std::chrono::steady_clock;
  const SurfaceMesh mesh = BuildSurfaceMesh(testing::Torus(n, n, true));
  auto t = Clock::now();
  const RootedTree tree = BuildSpanningTree(mesh, TreeKind::BreadthFirst, {});
  const double treeSeconds = Seconds(t);
  t = Clock::now();
  const TreeContour contour = BuildTreeContour(mesh, tree);
  const double contourSeconds = Seconds(t);

  std::vector<Id> nonTree;
  for (Id e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    if (!tree.InTree[e])
    {
      nonTree.push_back(e);
    }
  }
  std::mt19937 rng(1);
  std::uniform_int_distribution<std::size_t> pick(0, nonTree.size() - 1);
  const int queries = 1000000;
  long long sum = 0;
  t = Clock::now();
  for (int q = 0; q < queries; ++q)
  {
    sum += ContourCrossing(mesh, contour, nonTree[pick(rng)], nonTree[pick(rng)]);
  }
  const double querySeconds = Seconds(t);

  long long disagreements = 0;
  double pushOffSeconds = 0.0;
  for (int q = 0; q < pushOffPairs; ++q)
  {
    const Id e = nonTree[pick(rng)], f = nonTree[pick(rng)];
    const Cycle a = TreeCycle(mesh, tree, e), b = TreeCycle(mesh, tree, f);
    t = Clock::now();
    const int exact = SignedIntersection(mesh, a, b);
    pushOffSeconds += Seconds(t);
    disagreements += exact != ContourCrossing(mesh, contour, e, f);
  }
  std::printf("| %4d x %-4d | %9d | %8.3f | %10.3f | %9.1f | %12.1f | %lld / %d |\n", n, n,
    mesh.NumberOfPoints, treeSeconds, contourSeconds, 1e9 * querySeconds / queries,
    1e6 * pushOffSeconds / pushOffPairs, disagreements, pushOffPairs);
  return disagreements + (sum == 0x7fffffffffffLL); // keep the query loop observable
}

} // namespace

int main(int argc, char* argv[])
{
  const bool smoke = argc > 1 && std::strcmp(argv[1], "--smoke") == 0;
  std::printf("| torus       | vertices  | BFS tree s | contour s | O(1) query ns | push-off "
              "per pair us | disagree / pairs |\n|---|---|---|---|---|---|---|\n");
  long long disagreements = 0;
  for (int n : smoke ? std::vector<int>{ 30 } : std::vector<int>{ 100, 300, 1000 })
  {
    disagreements += Run(n, smoke ? 2000 : 200);
  }
  return disagreements == 0 ? 0 : 1;
}
