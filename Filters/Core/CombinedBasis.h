// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CombinedBasis.h
 * @brief One greedy that sees both metrics: candidates of the Euclidean and of the
 * curvature-aware shortest basis, ranked by length and route angle together (issue 12,
 * item 3; beyond the paper, whose Sec. 4.2 merges two finished sets instead).
 *
 * The shortest basis in one metric (ShortestBasis.h) either ignores curvature (Euclidean)
 * or trusts it wholly (the nearer metric of Alignment.h), and the second routes worse than
 * the first on some meshes. Here the pool is the sigma(x, e) of both metrics (SigmaSearch.h,
 * one annotation, so the classes are comparable), from roots spread over both shortest
 * bases, plus the cycles of both bases themselves; and (LinePools) those of the min- and
 * the max-line metric from the same roots, with their own bases' cycles. Each candidate C
 * is scored
 *
 *   score(C) = |C| x (1 + AngleWeight x route(C) / 22.5 degrees),
 *
 * |C| its Euclidean length and route(C) its route angle against the scoring frame, as
 * Alignment.h measures it (22.5, the angle of random directions, when C sees no
 * anisotropy). The scoring frame is the run's field, or (ComputeCombinedBasisScored, as
 * the chain runs it with ScoringPasses) the curvature tensor barely smoothed: the field
 * builds the metrics, but scoring needs local directions, which smoothing blurs. The matroid greedy
 * (lowest score first, kept when its Z/2 class is independent of those kept) gives the basis of
 * least total score among all bases of the pool; the Euclidean shortest basis is in the pool, so
 * the result's total score never exceeds the Euclidean basis's.
 *
 * The guard: per component, the set returned is the one of least route angle (in the
 * scoring frame, the whole set as Alignment.h measures it) among the greedy's, the
 * curvature-metric basis and the Euclidean basis, considering only sets at most
 * MaxLengthRatio x as long as the Euclidean basis. The Euclidean basis always qualifies, so
 * by construction the set is never longer than MaxLengthRatio x, nor routed worse than the
 * Euclidean shortest basis in the scoring frame. Choice says which set won, so a
 * fall-back to the Euclidean basis is visible.
 *
 * Optionally (Exchange, off: no gain on the tuning shapes, Testing/Benchmarks/README.md) the
 * guard's set then moves by basis exchange toward the least route angle of the whole set
 * within the length bound. RouteBound proves a floor for the pool: the route angle (a ratio
 * Sum / Weight over the set) is at least lambda for every basis within the bound when some
 * length multiplier mu >= 0 makes the least Sum(S - lambda W + mu L) over the pool's bases,
 * an exact matroid greedy, at least mu x the bound; the largest such lambda is found by
 * bisection.
 */
#ifndef curvaturecycles_CombinedBasis_h
#define curvaturecycles_CombinedBasis_h

#include "BitMatrix.h"
#include "CurvatureFrame.h"
#include "ShortestBasis.h"
#include "SurfaceMesh.h"

#include <string>
#include <vector>

namespace curvaturecycles
{

struct CombinedBasisOptions
{
  /** Strength of the route angle in the score (0: the Euclidean shortest basis's order).
   * Chosen on the tuning shapes (Testing/Benchmarks/README.md, issue 12): with the line
   * pools and ScoringPasses 1, mean route ratios 0.71 (1), 0.69 (2), 0.68 (4), 0.67 (8),
   * 0.67 (16); without them 0.5 to 8 all gave 0.74-0.75. */
  double AngleWeight = 8.0;
  /** The guard's length bound, over the Euclidean shortest basis (issue 12's 1.25x). */
  double MaxLengthRatio = 1.25;
  /** Roots of the candidate searches: this many vertices of every cycle of both bases,
   * evenly spaced along it (tuning shapes: 8 gave a mean route ratio of 0.81, 16 0.74,
   * 32 0.73 for twice the searches). */
  int RootsPerCycle = 16;
  /** Two more pools: the metrics of the min and of the max principal line of the run's
   * field (LineEdgeWeight of Alignment.h; Sec. 4.2's two sets, here candidates of the one
   * greedy), each with its own shortest basis (its cycles in the pool) and searches from
   * the same roots. Tuning shapes: the proven floor of the pool 0.72 -> 0.66, the selection
   * 0.74 -> 0.67 (with AngleWeight 8 and ScoringPasses 1), for about 2x the CPU of the
   * selection (Testing/Benchmarks/README.md). */
  bool LinePools = true;
  /** Roots of the line pools' searches: this many vertices of every cycle of the Euclidean
   * and the curvature basis (RootsPerCycle's roots when equal). A cost knob: tuning shapes
   * 0.67 (16), 0.68 (8, 4), 0.70 (2, 1); 4 cut --curvature's CPU on bracket-486k by a
   * quarter but gave 0.81 instead of 0.78 on the held-out shapes. */
  int LineRootsPerCycle = 16;
  /** The frame the candidates are scored against (route angles of score, guard and
   * exchange): the curvature tensor after this many Laplacian passes (Sec. 5), which the
   * command line's chain computes beside its field; -1: the run's field itself. The field
   * stays what the metrics and line pools are built on; scoring needs only local
   * directions, which smoothing blurs. */
  int ScoringPasses = 1;
  /** After the guard, basis exchange toward the least route angle of the whole set: swap
   * a kept cycle for a pool candidate while the set stays a basis, within MaxLengthRatio,
   * and its route angle (in the scoring frame) drops; to a local optimum (at most 16 x 2g
   * swaps; components of more than 64 generators skip it). */
  bool Exchange = false;
  /** Also prove a floor: CombinedBasisComponent::RouteLowerBound (a diagnostic for the
   * benchmark; about 2000 greedy runs over the pool per component). */
  bool RouteBound = false;
  /** Both shortest bases (tolerance, epsilon of the weighted metric, threads). */
  ShortestBasisOptions Shortest;
};

/** Which set the guard returned for a component. */
enum class CombinedChoice
{
  Combined = 0,  ///< the greedy over both pools
  Curvature = 1, ///< the shortest basis in the curvature-aware metric
  Euclidean = 2  ///< the Euclidean shortest basis (the fall-back)
};

/** Per component: the three sets as the guard compared them (route angles in degrees, in
 * the scoring frame; NaN when a set sees no anisotropy; Euclidean lengths). */
struct CombinedBasisComponent
{
  Id Component = NoId;
  CombinedChoice Choice = CombinedChoice::Euclidean;
  double Route[3] = { 0.0, 0.0, 0.0 };  ///< by CombinedChoice
  double Length[3] = { 0.0, 0.0, 0.0 }; ///< by CombinedChoice
  Id Candidates = 0;                    ///< size of the pool
  Id FromCurvature = 0;                 ///< cycles of the greedy's set from the other pools
  /** Swaps of the exchange (Exchange): when > 0 the set returned is the exchanged one,
   * Choice Combined, and Route[0], Length[0] and FromCurvature are that set's. */
  int Exchanges = 0;
  /** With RouteBound (components of at most 64 generators): no basis drawn from the pool
   * within MaxLengthRatio x the Euclidean length routes below this (degrees, the run's
   * field): the Lagrangian bound of the ratio Sum / Weight with a length multiplier, each
   * inner minimum an exact matroid greedy (Dinkelbach's argument). 0 when not computed. */
  double RouteLowerBound = 0.0;
};

struct CombinedBasisResult
{
  /** 2g closed walks per valid component, by component, then by score. */
  std::vector<Cycle> Cycles;
  /** Per cycle: 0 Euclidean pool, 1 curvature pool, 2 min-line pool, 3 max-line pool. */
  std::vector<int> Source;
  std::vector<double> Score;      ///< per cycle, its score
  std::vector<double> RouteAngle; ///< per cycle, degrees in the scoring frame (NaN: none)
  /** Per cycle, its length in the curvature-aware metric (the run's basis metric). */
  std::vector<double> WeightedLength;
  /** Both shortest bases proven optimal, and the worse of their certified bounds. */
  bool BasisOptimal = true;
  double BasisBound = 1.0;
  std::vector<CombinedBasisComponent> Components; ///< valid components with genus > 0
  /** Bad input that stopped the computation (weights, frame size); empty on success. */
  std::string Error;
  Id BadEdge = NoId;
  std::vector<std::string> Messages; ///< components skipped (invalid), one line each
  bool Aborted = false;
};

/**
 * The combined basis of every valid component. frame: the run's field on mesh.Points;
 * curvatureWeights: one weight per edge of the curvature-aware metric (length x
 * (WeightEpsilon + weight), e.g. NearerEdgeWeight). progress as ComputeShortestBasis.
 */
CombinedBasisResult ComputeCombinedBasis(const SurfaceMesh& mesh, const CurvatureField& frame,
  const std::vector<double>& curvatureWeights, const CombinedBasisOptions& options,
  bool (*progress)(void*, double) = nullptr, void* progressData = nullptr);

/**
 * The same with the curvature-metric shortest basis the caller has already computed (the
 * command line's chain computes it for its own report), so that it is not computed twice:
 * `curved` must be ComputeShortestBasis(mesh, curvatureWeights, options.Shortest) (its
 * Tree, Generators and LoopLength are not read); the result is then bit-identical to the
 * overload above. progress covers the rest of the work.
 */
CombinedBasisResult ComputeCombinedBasis(const SurfaceMesh& mesh, const CurvatureField& frame,
  const std::vector<double>& curvatureWeights, const CombinedBasisOptions& options,
  const ShortestBasisResult& curved, bool (*progress)(void*, double) = nullptr,
  void* progressData = nullptr);

/**
 * The same, with the candidates taken from `field` (its metric weights curvatureWeights,
 * and the line pools) but every score, the guard, the exchange and the bound measured
 * against `scoring` (the chain's: the tensor after ScoringPasses passes; the benchmark's
 * floor: its own reference frame). `curved` as in the overload above, or null.
 */
CombinedBasisResult ComputeCombinedBasisScored(const SurfaceMesh& mesh, const CurvatureField& field,
  const CurvatureField& scoring, const std::vector<double>& curvatureWeights,
  const CombinedBasisOptions& options, const ShortestBasisResult* curved = nullptr);

/** One candidate of the greedy, ordered by Score, then Source, Root, Edge (ties by ids). */
struct ScoredCandidate
{
  double Score = 0.0;
  int Source = 0;
  Id Root = NoId;
  Id Edge = NoId;
};

/**
 * The matroid greedy: indices of `items`, lowest first in the order above, each kept when
 * its class (classes: ClassWords(bits) words per item, in the order of items) is
 * independent of those kept, until `bits` are kept or the items run out.
 */
std::vector<size_t> SelectIndependent(
  const std::vector<ScoredCandidate>& items, const std::vector<Word>& classes, int bits);

} // namespace curvaturecycles

#endif
