// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CycleBasis.h
 * @brief The 2g cycles per component by the method the user picks: the paper's
 * tree-cotree greedy (Sec. 3) or the shortest homology basis (ShortestBasis.h, issue 11).
 *
 * One entry point for the filter vtkFundamentalCycles and the command line, so that both
 * methods give the same CycleSet (cycles, edge roles for the decomposition picture) and the
 * same report: every cycle's length in the basis metric, and for the shortest basis whether
 * it is proven optimal and its certified ratio bound.
 *
 * The basis metric is the metric of the filter's weights: length * (WeightEpsilon + weight)
 * when the surface carries per-edge weights (the EdgeWeights array of
 * vtkCurvatureEdgeWeights: a curvature-aware metric), else Euclidean length, or with
 * WeightMode Uniform one per edge (hops).
 */
#ifndef curvaturecycles_CycleBasis_h
#define curvaturecycles_CycleBasis_h

#include "FundamentalCycles.h"
#include "ShortestBasis.h"
#include "SurfaceMesh.h"

#include <string>
#include <vector>

namespace curvaturecycles
{

/** Which basis: the paper's (Sec. 3, one spanning tree) or the globally shortest one. */
enum class BasisMethod
{
  TreeCotree = 0, ///< Sec. 3: the best 2g cycles of one spanning tree (the paper)
  Shortest = 1    ///< Erickson-Whittlesey greedy over all sigma(x, e): the shortest basis
};

/** The choice of method and the shortest basis' own options (their defaults written once,
 * in ShortestBasisOptions; its WeightEpsilon, Tighten, WiderTightening and For are taken
 * from the FundamentalCycleOptions of the run, so that both methods share them). */
struct CycleBasisOptions
{
  BasisMethod Method = BasisMethod::TreeCotree;
  ShortestBasisOptions Shortest;
};

/** What the front ends report beside the cycles. */
struct CycleBasisReport
{
  BasisMethod Method = BasisMethod::TreeCotree;
  /** Per cycle of the set, its length in the basis metric (boundary loops included). */
  std::vector<double> WeightedLength;
  bool Optimal = false; ///< Shortest: every component proven optimal
  double Bound = 0.0;   ///< Shortest: certified total / optimum (1 when Optimal); else 0
  /** Bad input that stopped the shortest basis (weights that are NaN, infinite or
   * negative); the set is then empty. BadEdge names the first offending edge. (TreeCotree
   * keeps its own handling of such weights and then reports no WeightedLength.) */
  std::string Error;
  Id BadEdge = NoId;
  bool Aborted = false; ///< the progress callback asked to stop
};

/**
 * The basis metric's per-edge costs (see the file comment); metricWeights: one weight per
 * edge (the per-side weights averaged, EdgeWeightsFromSides) or empty. Error on bad weights.
 */
BasisMetric CycleBasisMetric(const SurfaceMesh& mesh, const std::vector<double>& metricWeights,
  const FundamentalCycleOptions& options);

/**
 * The cycles of every valid component by options.Method. treeWeights are the weights Sec. 3
 * needs (TreeEdgeWeights), metricWeights those of the basis metric (CycleBasisMetric); the
 * shortest basis uses only the latter. With Shortest the CycleSet's tree and roles are those
 * of the shortest-path tree every search shares (its greedy loops' edges are the
 * Generators); CandidateLength is then each non-tree edge's tree-loop length in the metric.
 * options.BoundaryGenerators appends the boundary loops with either method.
 */
CycleSet ComputeCycleBasis(const SurfaceMesh& mesh, const std::vector<double>& treeWeights,
  const std::vector<double>& metricWeights, const FundamentalCycleOptions& options,
  const CycleBasisOptions& basis, CycleBasisReport& report,
  bool (*progress)(void*, double) = nullptr, void* progressData = nullptr);

/**
 * ComputeCycleBasis with the shortest basis (basis.Method is read as Shortest), handing
 * back in `shortest` the basis as ComputeShortestBasis returned it (cycles before any
 * boundary loop, roots, components, guarantee; not its Tree, Generators, LoopLength, which
 * move into the CycleSet), for CombinedBasis.h to reuse instead of computing it again.
 */
CycleSet ComputeShortestCycleBasis(const SurfaceMesh& mesh,
  const std::vector<double>& metricWeights, const FundamentalCycleOptions& options,
  const CycleBasisOptions& basis, CycleBasisReport& report, ShortestBasisResult& shortest,
  bool (*progress)(void*, double) = nullptr, void* progressData = nullptr);

} // namespace curvaturecycles

#endif
