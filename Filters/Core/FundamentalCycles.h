// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FundamentalCycles.h
 * @brief The whole of Sec. 3: tree, cograph bridges, LCA lengths, selection, extraction.
 *
 * ComputeFundamentalCycles() runs the pipeline on a SurfaceMesh and returns a CycleSet:
 * per valid component, 2g closed edge walks forming a homology basis of the capped
 * surface, plus the role of every edge for pictures like the paper's Fig. 2 and 4.
 */
#ifndef curvaturecycles_FundamentalCycles_h
#define curvaturecycles_FundamentalCycles_h

#include "ParallelFor.h"
#include "SpanningTree.h"
#include "StageTimes.h"
#include "SurfaceMesh.h"

#include <vector>

namespace curvaturecycles
{

/** How a candidate cycle is measured (Sec. 3.3). */
enum class CycleLength
{
  Hops,      ///< number of edges: 1 + d(a) + d(b) - 2 d(lca)
  Geometric, ///< Euclidean length along T plus the edge
  Weighted   ///< sum of length * (WeightEpsilon + weight) over the cycle: prefers aligned cycles
};

/** How the 2g generators are chosen among the candidates (Sec. 3.4). */
enum class SelectionMethod
{
  Matroid,        ///< complement of a maximum spanning tree of the cograph, O(n log n)
  RepeatedBridges ///< the paper's greedy with repeated bridge removal, O(gn), reference
};

/** Edge weights of the minimum spanning tree when no per-side weights are given. */
enum class WeightMode
{
  Uniform,   ///< all equal: ties broken by edge id
  EdgeLength ///< Euclidean length: short edges first
};

/** Role of each mesh edge in the decomposition (Fig. 2 and 4). */
enum class EdgeRole : unsigned char
{
  Tree = 0,
  Cotree = 1,         ///< non-bridge cograph edge kept in the cotree
  Generator = 2,      ///< one of the 2g leftover edges
  DanglingBridge = 3, ///< bridge removed by shaving leaves: contractible cycle
  InternalBridge = 4, ///< other bridge: separating cycle
  Ignored = 5         ///< edge of an invalid component
};

/** A closed edge walk: Edges[i] joins Vertices[i] and Vertices[(i+1) % n]. */
struct Cycle
{
  Id Component = NoId;
  Id GeneratorEdge = NoId; ///< the leftover edge that induced it (NoId for boundary loops)
  std::vector<Id> Vertices;
  std::vector<Id> Edges;
  double Length = 0.0; ///< Euclidean length
  bool IsBoundaryLoop = false;
};

/**
 * The parameters of Sec. 3 with their defaults: the one place a default is written. The
 * filter vtkFundamentalCycles, the command line and the ParaView XML map onto these
 * (Plugin/Testing/TestServerManagerXML.py checks the XML against them).
 */
struct FundamentalCycleOptions
{
  TreeKind Tree = TreeKind::MinimumSpanning;
  /** Weights of the minimum spanning tree when no per-side weights are given. */
  WeightMode Weights = WeightMode::EdgeLength;
  /** Weight classes of the minimum spanning tree, as a fraction of the weight range: ties
   * within a class go to the edge nearest the root (BuildSpanningTree); 0 = exact weights.
   * The default keeps the tree aligned and its cycles in the classes a torus suggests. */
  double WeightTolerance = 0.0625;
  /** Euclidean length by default; the paper's hop count is Hops. */
  CycleLength Length = CycleLength::Geometric;
  /** Edge cost length * (WeightEpsilon + weight) of the Weighted length and of the
   * shortest-path tree on weights, in the units of the weights (the angle weights of Sec. 5
   * are radians in [0, pi/2]); > 0 so aligned edges still count. */
  double WeightEpsilon = 0.1;
  SelectionMethod Selection = SelectionMethod::Matroid;
  bool Tighten = true;             ///< triangle shortcut to a fixed point (Sec. 3.3)
  bool WiderTightening = true;     ///< also shortcut through vertex stars (homotopy preserving)
  bool BoundaryGenerators = false; ///< add b-1 boundary loops per bounded component
  /** Roots the tree of this point's component at the point (NoId, or a point of no face:
   * every component at its lowest point id). */
  Id RootPoint = NoId;
  std::vector<Id> Roots; ///< per component root (NoId = lowest vertex id); overrides RootPoint
  /** Runs body(begin, end) over a partition of [0, n), possibly in parallel (the filters
   * plug vtkSMPTools in; empty: serial). Used for the extraction and tightening of the
   * cycles, which are independent; the result does not depend on the partition. */
  ParallelFor For;
};

/** Everything a filter or a test may want to inspect. */
struct CycleSet
{
  std::vector<Cycle> Cycles;
  RootedTree Tree;
  std::vector<EdgeRole> Roles;         ///< per edge
  std::vector<double> CandidateLength; ///< per edge: LCA cycle length (non-tree edges)
  std::vector<Id> Generators;          ///< the selected leftover edges, by component then order
  /** Tree, Cograph, Lengths, Selection, Extraction (StageNames), as they ran. */
  StageTimes Times;
};

/** Per-edge weights from per-corner weights: the average of the finite values of the
 * sides that use the edge; an edge without any gets its Euclidean length. */
std::vector<double> EdgeWeightsFromSides(
  const SurfaceMesh& mesh, const std::vector<double>& sideWeights);

/**
 * The weights Sec. 3 needs for options.Tree: per-side weights (the EdgeWeights contract,
 * indexed like the soup's corners) averaged per edge when given (sideWeights non-null),
 * else as options.Weights says; empty where none are needed (breadth-first tree, or
 * shortest paths by Euclidean length) or for Uniform.
 */
std::vector<double> TreeEdgeWeights(const SurfaceMesh& mesh, const FundamentalCycleOptions& options,
  const std::vector<double>* sideWeights);

/** The cycles (by component) with b-1 boundary loops of each bounded component after its
 * own cycles (options.BoundaryGenerators; also used by the shortest basis, CycleBasis.h). */
std::vector<Cycle> AppendBoundaryLoops(const SurfaceMesh& mesh, std::vector<Cycle> cycles);

/** The per-component roots of options.RootPoint: empty when it is NoId or on no face. */
std::vector<Id> RootsAtPoint(const SurfaceMesh& mesh, Id point);

/**
 * Runs Sec. 3 on every valid component. edgeWeights has one entry per edge: the weights of
 * the minimum spanning tree, or, for the shortest-path tree, the weights of the edge costs
 * length * (WeightEpsilon + weight) (empty: uniform, resp. Euclidean length). progress, if given,
 * is called with values in [0,1] and returns false to abort; an abort before the last report (1.0)
 * gives an empty result.
 */
CycleSet ComputeFundamentalCycles(const SurfaceMesh& mesh, const std::vector<double>& edgeWeights,
  const FundamentalCycleOptions& options, bool (*progress)(void*, double) = nullptr,
  void* progressData = nullptr);

} // namespace curvaturecycles

#endif
