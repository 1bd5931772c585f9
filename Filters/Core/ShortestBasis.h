// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ShortestBasis.h
 * @brief The shortest homology basis of each component under any edge metric, exact or
 * with a certified bound (beyond the paper: Erickson-Whittlesey's greedy, SODA 2005).
 *
 * The paper's greedy (Sec. 3.4) picks the best 2g cycles of one spanning tree. The
 * shortest basis of H1(capped surface; Z/2) is the matroid greedy over all closed walks:
 * shortest first, kept when its class is independent of those kept. It is found among the
 * sigma(x, e) of SigmaSearch.h, and only roots x that non-trivial cycles must meet matter:
 *
 * - Cut graph roots (TreeCotreeCutGraph, LoopCutGraph, CentralLoopCutGraph): cutting along
 *   a cut graph leaves a disk, where every cycle is trivial, so every non-trivial cycle meets
 *   it. Each search is stopped at radius U / 2, U the longest cycle of the best basis so far:
 *   the greedy basis is bottleneck-optimal, so no optimal cycle is longer than U.
 * - Basis roots (BasisCycles, the default): a non-trivial class has odd intersection with
 *   some cycle of any basis, so every non-trivial cycle meets every basis, and the vertices
 *   of the best basis so far serve as roots. Finer, with the dual basis D_j of the basis
 *   B_1..B_2g (lengths L_1 <= ... <= L_2g, <D_j, B_i> = [i = j]): a cycle whose class is not
 *   spanned by B_1..B_{k-1} has odd intersection with some D_j, j >= k, so it meets a cycle
 *   B_i of D_j's expansion. A vertex of B_i therefore needs a search radius of only
 *   max { L_j : B_i in the expansion of D_j } / 2, not U / 2. Roots and radii are updated as
 *   the basis improves, until the final basis meets its own requirement: then it is optimal.
 *
 * Certified mode (Tolerance eps > 0): roots on a net of the root set, every vertex within
 * rho = eps s / (1 + 2 eps) of a root (s: the shortest cycle found). A cycle through y is
 * then, detoured through the root x near y, at most 2 rho longer, so the k-th greedy cycle
 * is at most 2 rho above the k-th optimal one, and rho <= eps x (the shortest cycle):
 * total <= (1 + 2 eps) x optimum. Bound reports the tighter sum / sum(L_k - 2 rho).
 *
 * Phases per component: the greedy loops of one shortest-path tree seed the basis; sweeps
 * (searches from a net of the whole component, radius doubling) make it nearly optimal
 * cheaply; then the root set's nets, coarse to fine, until the final basis meets the
 * requirement of the chosen strategy (exact: every root-set vertex; certified: a net of
 * covering radius rho). The basis kept is the greedy basis of everything offered, by basis
 * exchange (unique under a strict order), so batches and threads never change the result.
 *
 * Cycles are closed edge walks: sigma(x, e) without the stem x .. lca(a, b), then tightened
 * (CycleTightening.h, a homotopy) where that is not longer in the basis metric. Exact cycles
 * are optimal, so no tightening can shorten them; it matters in certified mode only.
 */
#ifndef curvaturecycles_ShortestBasis_h
#define curvaturecycles_ShortestBasis_h

#include "FundamentalCycles.h"
#include "SigmaSearch.h"
#include "SurfaceMesh.h"

#include <string>
#include <vector>

namespace curvaturecycles
{

/** Which vertices root the searches (measured in Testing/Benchmarks/README.md). */
enum class ShortestBasisRoots
{
  TreeCotreeCutGraph, ///< cut graph of the breadth-first tree-cotree (tree + leftovers, pruned)
  LoopCutGraph,       ///< cut graph of the greedy loops of one shortest-path tree
  BasisCycles,        ///< vertices of the best basis so far, radii from its dual basis
  /** LoopCutGraph with the tree rooted at a central vertex of each component (the middle of
   * a double sweep's longest path), so the loops reach each handle from the middle. */
  CentralLoopCutGraph
};

struct ShortestBasisOptions
{
  /**
   * eps of the certified mode: total <= (1 + 2 eps) x optimum, BasisBound the certified
   * ratio; 0 = exact (BasisOptimal). The default: on the 22 tuning shapes of Testing/Meshes
   * the result stayed within 0.5% of the exact total (0.1: up to 1.3%), for 1.5-3x fewer
   * settled vertices than exact from 12k faces on (Testing/Benchmarks/README.md).
   */
  double Tolerance = 0.05;
  ShortestBasisRoots Roots = ShortestBasisRoots::BasisCycles;
  /** epsilon of the weighted metric length * (epsilon + weight); the default is that of
   * the tree-cotree cycles (FundamentalCycleOptions), written once there. */
  double WeightEpsilon = FundamentalCycleOptions().WeightEpsilon;
  bool Tighten = true;         ///< tighten each cycle where not longer in the basis metric
  bool WiderTightening = true; ///< the vertex-star moves of TightenCycle as well
  /** Runs the searches of a batch of roots in parallel (FundamentalCycleOptions::For);
   * empty: serial. The result does not depend on the partition. */
  ParallelFor For;
};

/** Per component: the guarantee and what it cost. */
struct ShortestBasisComponent
{
  Id Component = NoId;
  bool Optimal = false;        ///< every root the exactness argument needs was searched far enough
  double Bound = 1.0;          ///< certified total / optimum (1 when Optimal)
  double Total = 0.0;          ///< sum of the cycles' lengths in the basis metric
  double CoveringRadius = 0.0; ///< rho achieved: distance from a root set vertex to its root
  Id RootSetVertices = 0;      ///< vertices of the cut graph (or of the final basis)
  Id Roots = 0;                ///< distinct roots searched
  Id Searches = 0;             ///< searches run (a root may be searched again, farther)
  long long SettledVertices = 0;      ///< vertices settled by all searches
  long long SweepSettledVertices = 0; ///< of which by the seed sweeps
  Id Passes = 0;                      ///< root-set passes after the sweeps
  Id Tightened = 0;          ///< cycles that tightening changed and did not lengthen (kept)
  Id TighteningRejected = 0; ///< cycles whose tightened walk was longer in the metric
};

struct ShortestBasisResult
{
  /** 2g closed walks per valid component, by component, then by length in the metric. */
  std::vector<Cycle> Cycles;
  std::vector<double> WeightedLength;             ///< per cycle, length in the basis metric
  std::vector<Id> Roots;                          ///< per cycle, the root x of its sigma(x, e)
  bool BasisOptimal = true;                       ///< every component proven optimal
  double BasisBound = 1.0;                        ///< worst certified ratio over the components
  std::vector<ShortestBasisComponent> Components; ///< valid components with genus > 0
  /** Bad input that stopped the computation (weights, costs); empty on success. */
  std::string Error;
  Id BadEdge = NoId; ///< the first offending edge when Error is about an edge
  /** Components skipped (invalid), one line each. */
  std::vector<std::string> Messages;
  bool Aborted = false; ///< the progress callback asked to stop (no cycles returned)
  /** The shortest-path tree every search shared and its greedy loops (ShortestBasisSeed),
   * for the decomposition picture of the front ends. */
  RootedTree Tree;
  std::vector<Id> Generators;
  std::vector<double> LoopLength; ///< per edge: length of its tree loop (non-tree edges)
};

/**
 * The shortest basis of every valid component in the metric of ComputeBasisMetric (edge
 * length, or length * (WeightEpsilon + weight) when edgeWeights has one weight per edge).
 * progress, if given, receives values in [0, 1] and returns false to abort.
 */
ShortestBasisResult ComputeShortestBasis(const SurfaceMesh& mesh,
  const std::vector<double>& edgeWeights, const ShortestBasisOptions& options,
  bool (*progress)(void*, double) = nullptr, void* progressData = nullptr);

/** The same with caller-given edge costs (finite, non-negative, one per edge). */
ShortestBasisResult ComputeShortestBasisWithCosts(const SurfaceMesh& mesh,
  const std::vector<double>& costs, const ShortestBasisOptions& options,
  bool (*progress)(void*, double) = nullptr, void* progressData = nullptr);

/**
 * The tree-cotree decomposition every search shares: a shortest-path tree from each
 * component's lowest vertex and, as leftovers, its greedy loops (the matroid selection of
 * Sec. 3.4 on the loops' lengths), so the leftover classes are the basis that seeds the
 * greedy. Exposed with the annotation for the candidate stream of other units (issue 13).
 */
struct ShortestBasisSeed
{
  RootedTree Tree;
  std::vector<Id> Generators;
  std::vector<double> LoopLength; ///< per edge: length of its tree cycle (non-tree edges)
  HomologyAnnotation Annotation;
};
ShortestBasisSeed BuildShortestBasisSeed(const SurfaceMesh& mesh, const std::vector<double>& costs);

/**
 * Per component, a central vertex in the metric: the midpoint of the shortest path between
 * the ends of a double sweep (a farthest from the tree's root, b farthest from a), the
 * usual 2-approximation of the centre. NoId for components without a root in tree.
 */
std::vector<Id> CentralVertices(
  const SurfaceMesh& mesh, const RootedTree& tree, const std::vector<double>& costs);

/** Vertices of the cut graph of (tree, leftovers) on component c, dangling branches pruned. */
std::vector<Id> CutGraphVertices(
  const SurfaceMesh& mesh, const RootedTree& tree, const std::vector<Id>& generators, Id c);

} // namespace curvaturecycles

#endif
