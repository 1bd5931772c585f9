// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SigmaSearch.h
 * @brief The candidate cycles sigma(x, e) of the Erickson-Whittlesey greedy, root by root.
 *
 * sigma(x, e) is the closed walk from x along its shortest-path tree T_x to one end of the
 * non-tree edge e, across e, and back along T_x: length d(x, a) + c(e) + d(x, b) in the
 * basis metric c. Every closed walk C through x is, as a mod-2 chain, the sum of the
 * sigma(x, e) of its non-tree edges, each at most as long as C (the arcs of C from x to the
 * ends of e are no shorter than the tree paths). So the sigma(x, e) of the roots x that
 * every non-trivial cycle meets contain a shortest homology basis (Erickson and Whittlesey,
 * "Greedy optimal homotopy and homology generators", SODA 2005); which roots, and how far
 * each search must go, is ShortestBasis.h's business.
 *
 * A sigma of length <= L has both ends within L/2 of x (|d(x, a) - d(x, b)| <= c(e)), so
 * the search from x stops at radius L/2. Its class is A(a) + A(b) + ann(e), A the prefix
 * sum of the annotation (HomologyAnnotation.h) along T_x, and candidates of class 0 are
 * dropped. Per root, only its own greedy basis (shortest first, independent) may be kept:
 * a candidate dependent on shorter ones of its root is dependent on shorter ones of any
 * union, so the greedy over the union never takes it.
 *
 * A reducing search stops as soon as that greedy basis is complete (rank 2g): a candidate
 * closes when the later of its ends is settled, at a distance D no greater than its other
 * end's plus c(e), so it is at least 2D long; before a vertex at distance d is settled,
 * every candidate shorter than 2d is known, and once those reach rank 2g in the greedy's
 * order nothing later is kept. Searches that never reach rank 2g (most, on genus > 1)
 * run to their radius as before.
 *
 * Ties: the exactness argument above needs only that T_x is a shortest-path tree, not
 * which one, so equal path lengths need no special rule. What must hold is that a search
 * stopped at radius r is the prefix of the unstopped one (the same tree on what it
 * reaches): Dijkstra here is a deterministic sequence of operations, and the candidate
 * order (length, root, edge) is total. Results never depend on threads.
 */
#ifndef curvaturecycles_SigmaSearch_h
#define curvaturecycles_SigmaSearch_h

#include "BitMatrix.h"
#include "FundamentalCycles.h"
#include "HomologyAnnotation.h"
#include "ParallelFor.h"
#include "SurfaceMesh.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace curvaturecycles
{

/** Per-edge costs of a basis metric; Error (and BadEdge) name the first invalid edge. */
struct BasisMetric
{
  std::vector<double> Cost;
  std::string Error;
  Id BadEdge = NoId;
};

/**
 * The metric of the shortest basis: Euclidean edge length when edgeWeights is empty, else
 * length * (weightEpsilon + weight), the weighted length of FundamentalCycleOptions (one
 * weight per mesh edge). Weights of edges of valid components that are NaN, infinite or
 * negative, a wrong count, or a negative or non-finite epsilon give an Error that names
 * the first offending edge and its points.
 */
BasisMetric ComputeBasisMetric(
  const SurfaceMesh& mesh, const std::vector<double>& edgeWeights, double weightEpsilon);

/** Checks caller-given costs the same way (one finite, non-negative cost per edge). */
BasisMetric CheckBasisCosts(const SurfaceMesh& mesh, const std::vector<double>& costs);

/** One sigma(Root, Edge) and its length d(Root, a) + c(Edge) + d(Root, b). */
struct SigmaCandidate
{
  double Length = 0.0;
  Id Root = NoId;
  Id Edge = NoId;
};

/** The greedy's strict total order: shorter first, then by root id, then by edge id. */
inline bool operator<(const SigmaCandidate& x, const SigmaCandidate& y)
{
  if (x.Length != y.Length)
  {
    return x.Length < y.Length;
  }
  return x.Root != y.Root ? x.Root < y.Root : x.Edge < y.Edge;
}

/** A candidate found by a search: its class and, when asked, its walk without the stem. */
struct SigmaFound
{
  SigmaCandidate Candidate;
  std::vector<Word> Class;
  Cycle Walk; ///< the tree paths from lca(a, b) to a and b, and e (empty if not asked)
};

/** The sorted candidate stream of one component (issue 13 filters it by type). */
struct SigmaCandidates
{
  Id Component = NoId;
  int Bits = 0;                      ///< 2g
  int Words = 0;                     ///< words per class
  std::vector<SigmaCandidate> Items; ///< sorted by operator<
  std::vector<Word> Classes;         ///< Words per item, in the order of Items
  const Word* Class(size_t i) const { return this->Classes.data() + i * this->Words; }
};

/**
 * A typed per-root reduction (issue 13, Surgery.h): integer labels summed along the search
 * tree and a filter on each candidate's sum. Per edge e, in CSR form, the entries (label,
 * value) for the direction EdgeVertices[e][0] -> [1]. With S(v) the sum along the tree path
 * root -> v, the candidate sigma(root, e), e from a to b, gets S(a) + l(a -> b) - S(b): the
 * sum of l over its closed walk (the stem cancels), an exact integer. A reduced search
 * keeps the root's greedy basis among the candidates Accept takes (shortest first, class
 * independent of those kept) and stops at rank Rank (SigmaSearch.h's cut, the same argument
 * over the accepted candidates only), 2g when Rank is 0.
 */
struct SigmaLabels
{
  int Count = 0;               ///< labels per vertex
  std::vector<Id> EdgeStart;   ///< NumberOfEdges() + 1 offsets into the entries
  std::vector<int> EntryLabel; ///< label index in [0, Count)
  std::vector<int> EntryValue;
  /** Called concurrently from the searches with Count sums; must not keep state. */
  std::function<bool(const std::int64_t* sums)> Accept;
  /** The rank of the accepted candidates' classes once complete (0: the component's 2g).
   * Smaller when Accept takes classes of a subspace only (Surgery.h: handles only, g). */
  int Rank = 0;
};

/**
 * The searches of one mesh: adjacency with the metric's costs, the annotation, and scratch
 * memory per concurrent search. Const member functions may run concurrently.
 */
class SigmaSearch
{
public:
  /** pfor (serial when empty) builds the adjacency; the searches are the same either way. */
  SigmaSearch(const SurfaceMesh& mesh, const std::vector<double>& cost,
    const HomologyAnnotation& annotation, const ParallelFor& pfor = ParallelFor());
  ~SigmaSearch();
  SigmaSearch(const SigmaSearch&) = delete;
  SigmaSearch& operator=(const SigmaSearch&) = delete;

  /**
   * Every sigma(root, e) of non-zero class and length <= maxLength, sorted; with reduce,
   * only the root's greedy basis among them; walks extracted for what is returned when
   * withWalks.
   */
  std::vector<SigmaFound> FromRoot(Id root, double maxLength, bool reduce, bool withWalks) const;

  /** FromRoot for many roots through pfor (serial when empty); results in root order. */
  std::vector<std::vector<SigmaFound>> FromRoots(const std::vector<Id>& roots,
    const std::vector<double>& maxLength, bool reduce, bool withWalks,
    const ParallelFor& pfor) const;

  /** The merged, sorted stream of FromRoots (without walks) for the roots of one component. */
  SigmaCandidates Collect(
    const std::vector<Id>& roots, double maxLength, bool reduce, const ParallelFor& pfor) const;

  /** The typed reduction of SigmaLabels: per root the greedy basis among the accepted
   * candidates of length <= maxLength, merged and sorted as Collect does. */
  SigmaCandidates CollectTyped(const std::vector<Id>& roots, double maxLength,
    const SigmaLabels& labels, const ParallelFor& pfor) const;

  /** The walk of sigma(root, edge) without its stem (a search from root until both ends of
   * edge are reached); empty if root and edge lie in different components. */
  Cycle Walk(Id root, Id edge) const;

  /**
   * A greedy net of the vertices of a component: every vertex within `spacing` (basis
   * metric) of a returned center, centers in id order, each grown by a search to `spacing`.
   */
  std::vector<Id> Net(Id component, double spacing) const;

  /** Length of a walk in the basis metric. */
  double WalkCost(const Cycle& walk) const;

  const SurfaceMesh& Mesh() const { return this->MeshRef; }
  const HomologyAnnotation& Annotation() const { return this->AnnotationRef; }
  const std::vector<double>& Cost() const { return this->CostRef; }

  /** Vertices settled by all searches so far (for the benchmark's statistics). */
  long long SettledVertices() const { return this->Settled.load(); }
  long long Searches() const { return this->SearchCount.load(); }

  struct Scratch;

private:
  struct Arc
  {
    Id To;
    Id Edge;
    double Cost;
    Word Ann; ///< word 0 of the edge's annotation (all of it up to 64 generators)
  };
  std::unique_ptr<Scratch> Acquire() const;
  void Release(std::unique_ptr<Scratch> s) const;
  void Run(Scratch& s, Id root, double radius, double maxLength, Id stopA, Id stopB, int stopRank,
    const SigmaLabels* labels = nullptr) const;
  bool Complete(Scratch& s, ClassElimination& flushed, int rank, double d) const;
  bool Accepted(Scratch& s, Id raw) const;
  void SettleCandidates(Scratch& s, Id v, double d, double maxLength) const;
  size_t SumAt(Scratch& s, Id v) const;
  std::vector<SigmaFound> Select(Scratch& s, Id root, bool reduce, bool withWalks) const;
  std::vector<SigmaFound> FromRootTyped(Id root, double maxLength, const SigmaLabels& labels) const;
  SigmaCandidates Merge(Id component, std::vector<std::vector<SigmaFound>>& found) const;
  Cycle ExtractWalk(Scratch& s, Id edge) const;

  const SurfaceMesh& MeshRef;
  const std::vector<double>& CostRef;
  const HomologyAnnotation& AnnotationRef;
  std::vector<Id> ArcStart;
  std::unique_ptr<Arc[]> Arcs; ///< ArcStart[nv] of them, not value-initialized
  mutable std::mutex PoolMutex;
  mutable std::vector<std::unique_ptr<Scratch>> Pool;
  mutable std::atomic<long long> Settled{ 0 };
  mutable std::atomic<long long> SearchCount{ 0 };
};

} // namespace curvaturecycles

#endif
