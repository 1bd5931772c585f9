// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Surgery.h
 * @brief Surgery along loops: small-handle removal and cutting a surface open to disks
 * (beyond the paper; what its cycles are computed for, Sec. 1).
 *
 * Small-handle removal (topological noise of scans and isosurfaces): per round, the short
 * handle and tunnel loops of every closed, embedded component are found (HandleTunnel.h,
 * candidates sigma(x, e) no longer than the size limit), the shortest of the wanted kinds
 * are taken while they are vertex-disjoint, and the surface is cut along each and both
 * sides capped by a fan of new triangles. A non-trivial simple loop does not separate, so
 * each cut lowers the genus by exactly one; that is verified per round by the Euler
 * characteristic of the result, not assumed. Rounds repeat until no loop is left.
 *
 * Cutting to a disk (parameterization seams): a dual spanning tree of the real faces is
 * grown by priority (edges kept uncut first); the primal edges it does not cross form a cut
 * graph, pruned of dangling branches. Cutting along it duplicates every cut-graph vertex
 * once per wedge of faces between two cut edges: each component becomes one disk (Euler
 * characteristic 1, one boundary loop), verified on the output.
 *
 * Both keep every point and face away from the cut as in the input (ids, coordinates,
 * corner order) and report, per output point and face, the input one it comes from.
 */
#ifndef curvaturecycles_Surgery_h
#define curvaturecycles_Surgery_h

#include "CoreTypes.h"
#include "FundamentalCycles.h"
#include "HandleTunnel.h"
#include "Linking.h"
#include "SigmaSearch.h"
#include "SurfaceMesh.h"

#include <memory>
#include <string>
#include <vector>

namespace curvaturecycles
{

/** A surface made from another one, with the map back. */
struct SurgeryResult
{
  PolygonSoup Soup;
  std::vector<Id> PointSource; ///< per output point: the input point, NoId for new points
  std::vector<Id> FaceSource;  ///< per output face: the input face, NoId for new faces
};

/**
 * Cuts the surface along simple, pairwise vertex-disjoint closed edge walks of valid
 * components and caps each side with a fan of triangles around a new centre point. The two
 * copies of each loop point move apart by `separation` of the way towards the centroid of
 * their side's faces (0: they stay together, and so do the two caps). Faces keep their
 * input corner order; caps follow the mesh's orientation. False (and why) on bad loops.
 */
bool CutAndCap(const PolygonSoup& soup, const SurfaceMesh& mesh, const std::vector<Cycle>& loops,
  double separation, SurgeryResult& result, std::string& problem);

/** Which loops small-handle removal cuts. */
enum class LoopKinds : int
{
  HandlesAndTunnels = 0,
  Handles = 1,
  Tunnels = 2
};

struct HandleRemovalOptions
{
  /** Cut loops shorter than this (the SIZE of --remove-handles); must be > 0. */
  double MaximumLoopLength = 0.0;
  LoopKinds Kinds = LoopKinds::HandlesAndTunnels;
  /** How far the two copies of a cut loop move apart (see CutAndCap). */
  double Separation = 0.25;
  /** Rounds of find-and-cut at most (each lowers the genus by at least one). */
  Id MaximumRounds = 1000;
  /** Keep only each root's typed greedy basis of the wanted kinds (ShortLoopCandidates):
   * the same cuts (RemoveSmallHandles), less memory; false: every candidate (for tests). */
  bool ReducePerRoot = true;
  LinkingOptions Linking;
};

/** One loop that was cut. */
struct RemovedLoop
{
  LoopType Type = LoopType::Unclassified;
  double Length = 0.0;
  Id Round = 0;
  std::vector<Id> InputPoints; ///< its vertices as input point ids
};

struct HandleRemovalResult
{
  SurgeryResult Surface;
  std::vector<RemovedLoop> Removed;
  Id GenusBefore = 0, GenusAfter = 0; ///< sums over the valid components
  /** Every round lowered the total genus by the number of loops it cut, and the output's
   * components are valid (manifold, orientable) and as many as before. */
  bool Verified = false;
  /** Components skipped (bounded, not embedded, invalid) and anything that stopped a round. */
  std::vector<std::string> Problems;
};

/**
 * Small-handle removal as described above. Per round and component, the loops cut are
 * those the typed greedy (ComputeHandleTunnelBasis without the cover) keeps over the
 * candidates no longer than the size, of the wanted kinds and shorter than the size, then
 * shortest first and vertex-disjoint; so the cuts depend only on the kept loops of the
 * wanted kinds. The stream is reduced per root (ReducePerRoot, ShortLoopCandidates) to the
 * root's typed greedy basis of those kinds only, and that keeps the same loops:
 * - both kinds: the greedy keeps the same loops (ShortLoopCandidates' argument);
 * - one kind, say handles: K_I and K_O, the classes mod 2 trivial in the inside I and in
 *   the outside O, are complementary, g dimensions each (Mayer-Vietoris for M in S^3:
 *   H1(M) = H1(I) + H1(O) with any coefficients). A handle loop's class lies in K_I (it
 *   bounds in I over Z, so mod 2), a tunnel's in K_O. With handles A and tunnels B kept,
 *   span(A + B) = span(A) + span(B) directly, so a handle lies in it iff it lies in
 *   span(A): the greedy's decisions on handles depend on the earlier handles only, and the
 *   handles it keeps are the greedy over the handle candidates alone (its limit of g
 *   handles is implied: g independent handles span K_I). Over that stream the matroid
 *   argument applies: every earlier handle candidate lies in the span of those kept, so a
 *   candidate in the span of its own root's earlier kept ones is never kept, and dropping
 *   it changes no later decision (the order (length, root, edge) keeps each root's order).
 *   Each root's search stops at rank g (SigmaLabels::Rank), the dimension of K_I.
 * Mixed, trivial and unwanted candidates are never among the loops cut, so dropping them is
 * safe. TestSurgery compares the reduced and unreduced removal (loops, lengths, types, output).
 */
HandleRemovalResult RemoveSmallHandles(
  const PolygonSoup& soup, const HandleRemovalOptions& options);

/**
 * The short loops of component c: sigma(x, e) no longer than maxLength from the roots x
 * (vertices of a basis: a non-trivial loop crosses some basis cycle oddly, so it meets its
 * vertices), shortest first, from SigmaSearch (ShortestBasis.h) with their Z/2 classes;
 * walks extracted only for the candidates the greedy looks at.
 *
 * Typed (a ReferenceLinking given): per root only its typed greedy basis, the candidates a
 * typed greedy (ComputeHandleTunnelBasis) over that root's stream alone would keep: shortest
 * first, of handle or tunnel type, class independent mod 2 of those kept. The others can
 * never be kept by the greedy over the union of all roots, so its result is the same:
 * - the greedy keeps a candidate iff it is a handle or a tunnel, its class is outside the
 *   span of the loops kept so far, and its type still lacks loops; a type lacks none only
 *   when its g kept loops span all its classes mod 2 (handle and tunnel classes are
 *   complementary, HandleTunnel.h), so the third condition follows from the second;
 * - hence, when a candidate c of root x comes, every earlier handle or tunnel candidate is
 *   in the span of the kept loops (it was kept, or rejected for lying in it), and the
 *   order (length, root, edge) keeps the order of each root's own stream;
 * - so a c that is mixed, or whose class the root's earlier kept candidates span, is
 *   rejected by the global greedy; dropping candidates it rejects changes nothing else
 *   (each decision depends only on the loops kept before).
 * Types come without walks: the integer intersections with the reference cycles (their
 * push-off cochains) summed along each root's tree (SigmaLabels), exactly the coordinates
 * the greedy computes from the walk. A root's search stops once it keeps 2g (SigmaSearch's
 * cut over the typed candidates). The stream then holds at most 2g per root.
 *
 * kinds (with a ReferenceLinking): Handles or Tunnels keeps per root only the typed greedy
 * basis among the candidates of that one type, at most g (RemoveSmallHandles says why that
 * keeps the loops of that type which the greedy over every candidate keeps).
 */
class ShortLoopCandidates
{
public:
  /** maxCount > 0: collect nothing (Exceeded) when the stream would hold more candidates
   * than that, or its searches would settle more than 8 maxCount vertices (estimated by
   * plain searches from 4 roots, before anything is built); pfor runs the searches (the
   * stream does not depend on it). */
  ShortLoopCandidates(const SurfaceMesh& mesh, Id c, const std::vector<Id>& roots, double maxLength,
    size_t maxCount = 0, const ParallelFor& pfor = {}, const ReferenceLinking* typed = nullptr,
    LoopKinds kinds = LoopKinds::HandlesAndTunnels);
  ~ShortLoopCandidates();
  /** The stream again, up to a new maxLength (the search structures are kept). */
  void Collect(double maxLength);
  /** The last Collect was refused by maxCount (the stream is then empty). */
  bool Exceeded() const;
  ClassedCandidates View() const;
  size_t Size() const;
  /** Vertices settled by the searches so far (all Collects). */
  long long SettledVertices() const;

private:
  struct Impl;
  std::unique_ptr<Impl> P;
};

struct HandleTunnelLoopsOptions
{
  /** Largest classified stream (candidates; its searches may settle 8 times as many
   * vertices) a component may use; above it, or when the
   * stream does not complete the basis, the shortest basis filtered by type and the cover
   * search of ComputeHandleTunnelBasis are used instead. */
  size_t MaximumCandidates = 1000000;
  /** The stream starts at the longest cycle of the component's shortest basis and doubles
   * its length bound at most this many times before giving up. */
  int LengthDoublings = 2;
  /** Keep only each root's typed greedy basis (ShortLoopCandidates): the same loops, with
   * memory for 2g candidates per root; false: every candidate (for the tests). */
  bool ReducePerRoot = true;
  /** When the exact stream is over budget: also the stream of a net of roots along the
   * shortest basis cycles, as dense as NetSettledVertices allows (estimated), and keep it
   * when it is complete and shorter in total than the fallback (FromStream 2). A
   * heuristic: no bound against the exact stream is known. */
  bool NetStream = true;
  /** Vertices the net stream's searches may settle, about 0.2 us each (estimated by
   * BallSize before they run). On the 100k-500k-face meshes of Testing/Benchmarks/README.md
   * 2M gave the loops of 4M and 6M to within 0.04% in total, at a third of the cost. */
  size_t NetSettledVertices = 2000000;
};

/** What the classified stream of one component cost (HandleTunnelLoopsResult::Streams). */
struct HandleTunnelStreamStats
{
  Id Roots = 0;
  size_t Candidates = 0;   ///< in the last stream read
  double Bound = 0.0;      ///< its length bound
  int Collects = 0;        ///< streams collected (1 + doublings used)
  long long Settled = 0;   ///< vertices settled by its searches
  bool OverBudget = false; ///< refused by MaximumCandidates (estimated or counted)
  double Total = 0.0;      ///< total length of its basis when complete, else 0
};

/** The loops of vtkHandleTunnelLoops without given cycles. */
struct HandleTunnelLoopsResult
{
  std::vector<Cycle> Loops;
  std::vector<LoopType> Types;
  /** Components refused (invalid, bounded, not embedded, no volume) or left incomplete. */
  std::vector<std::string> Problems;
  /** Per component: 1 when its loops come from the classified stream of the reference
   * basis' vertices (the exact typed greedy over it), 2 from the net stream (NetStream),
   * 0 from the fallback. */
  std::vector<unsigned char> FromStream;
  std::vector<HandleTunnelStreamStats> Streams, NetStreams; ///< per component
  std::vector<double> FallbackTotal; ///< per component: the fallback's total, 0 if not run
};

/**
 * g handle loops and g tunnel loops of every closed, embedded component, short: the greedy
 * of ComputeHandleTunnelBasis (shortest first, independent mod 2, of a type still needed)
 * over ShortLoopCandidates, the sigma(x, e) of the reference basis' vertices x, classified
 * without their walks. Per type this greedy is the matroid greedy over the handle (tunnel)
 * classes, so among loops of the stream it is the shortest: TestHandleTunnel compares its
 * total length with an independent typed greedy over the loops of every vertex. The stream
 * is reduced per root (ShortLoopCandidates): the same loops, at most 2g candidates per root.
 * A component whose searches would settle more than 8 MaximumCandidates vertices (estimated)
 * also runs the stream of a net of roots along its shortest basis cycles, as dense as
 * NetSettledVertices allows (FromStream 2 when it is kept: complete and shorter in total than the
 * fallback); otherwise, or when no stream completes, the shortest basis filtered by type
 * and the cover search (FromStream 0).
 */
HandleTunnelLoopsResult ComputeHandleTunnelLoops(
  const LinkingContext& context, const HandleTunnelLoopsOptions& options = {});

/** A cut graph: per mesh edge, 1 if it is cut (boundary edges always are). */
struct CutGraph
{
  std::vector<unsigned char> Cut;
  double SeamLength = 0.0; ///< total length of its non-boundary edges
  Id SeamEdges = 0;
};

/**
 * The cut graph of a dual spanning tree of the real faces of each valid component, grown
 * by Kruskal over the interior edges in the order `keep` (edges listed first stay uncut
 * first; edges not listed come after, longest first), then pruned of dangling branches. A
 * closed genus-0 component keeps two edges of one path (a disk needs a boundary).
 */
CutGraph CutGraphFromDualTree(const SurfaceMesh& mesh, const std::vector<Id>& keep);

/**
 * The cut graph that follows the given cycles: every other edge is kept uncut first
 * (longest first), then the cycle edges (longest first); dangling branches pruned.
 */
CutGraph CutGraphFromCycles(const SurfaceMesh& mesh, const std::vector<Cycle>& cycles);

/** The tree-cotree cut graph of a cycle set: its cotree (and bridges) kept first. */
CutGraph CutGraphFromTreeCotree(const SurfaceMesh& mesh, const CycleSet& set);

struct CutToDiskResult
{
  SurgeryResult Surface;
  /** Seam edges (mesh edge ids) and a branch id for each: a branch runs between cut-graph
   * vertices of degree other than 2. */
  std::vector<Id> SeamEdges, SeamId;
  double SeamLength = 0.0;
  /** Every valid component became one disk (Euler characteristic 1, one boundary loop). */
  bool Verified = false;
  std::vector<std::string> Problems; ///< invalid components, passed through uncut
};

/** Cuts the surface open along the cut graph (points duplicated per wedge). */
CutToDiskResult CutToDisk(const PolygonSoup& soup, const SurfaceMesh& mesh, const CutGraph& graph);

} // namespace curvaturecycles

#endif
