// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file HandleTunnel.h
 * @brief Handle, tunnel and mixed loops, and a short handle-and-tunnel basis (beyond paper
 * Sec. 4; Dey, Li, Sun 2007).
 *
 * The paper pairs complementary cycles (Sec. 4.1) but says it cannot tell a handle from a
 * tunnel, because it never looks at the space around the surface. For a closed, embedded
 * component M with bounded side I and unbounded side O:
 *  - a handle loop is trivial in H1(I) and not in H1(O) (it spans a disk inside, like a ring
 *    around a mug's handle); a tunnel loop is trivial in H1(O) and not in H1(I) (a loop
 *    around the donut's hole); a mixed loop is non-trivial on both sides.
 *  - Alexander duality: linking numbers pair H1(I) and H1(O) perfectly, and the outward
 *    push-offs d+ of a homology basis of M span H1(O). So c is trivial in I iff
 *    lk(c-, d+) = 0 for every d of a basis, and trivial in O iff lk(d-, c+) = 0 for all d.
 *
 * Per component a reference basis R (2g cycles, a Z-basis of H1(M): tree-cotree cycles) is
 * pushed off and its linking matrix L[i][j] = lk(r_i-, r_j+) computed exactly (Linking.h).
 * It is checked: L - L^T = -o I (the Seifert form identity V - V^T = intersection form; o =
 * +1 when the faces point outward, I the signed intersection matrix of R), and rank L = g.
 *
 * lk(c-, d+) is bilinear in the homology classes, so any cycle's labels follow from its
 * coordinates x in R (I x = (I(r_j, c))_j, exact from R's push-off cochains, Intersection.h):
 * its row lk(c-, r_j+) is L^T x, its column lk(r_j-, c+) is L x. ClassifyLoops computes the
 * labels and the linking matrix of given cycles both ways, by their own push-offs and Gauss
 * sums and by coordinates, and refuses the component if the two disagree. The basis search
 * uses the coordinates only (no push-off per candidate).
 */
#ifndef curvaturecycles_HandleTunnel_h
#define curvaturecycles_HandleTunnel_h

#include "FundamentalCycles.h"
#include "Linking.h"
#include "SurfaceMesh.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace curvaturecycles
{

/** Label of a loop; the numeric values are the LoopType array of vtkHandleTunnelLoops. */
enum class LoopType : int
{
  Unclassified = -1, ///< component refused (bounded, not embedded, ...): no label guessed
  Handle = 0,        ///< trivial in H1(inside), not in H1(outside)
  Tunnel = 1,        ///< trivial in H1(outside), not in H1(inside)
  Mixed = 2,         ///< non-trivial on both sides
  Trivial = 3        ///< trivial on both sides, hence in H1 of the surface
};

/** Name of a label ("handle", "tunnel", ...). */
const char* LoopTypeName(LoopType type);

/** The default reference basis: short tree-cotree cycles (shortest-path tree, geometric
 * lengths, tightened) of every valid component. */
std::vector<Cycle> ReferenceBasis(const SurfaceMesh& mesh);

/** The linking form of one component in the coordinates of its reference basis. */
class ReferenceLinking
{
public:
  Id Component = NoId;
  Id Genus = 0;
  bool Valid = false;
  std::string Problem;
  std::vector<Cycle> Cycles;       ///< the 2g reference cycles
  std::vector<PushedCycle> Pushed; ///< their push-offs
  std::vector<int> Linking;        ///< 2g x 2g, lk(r_i-, r_j+), checked
  std::vector<int> Intersection;   ///< 2g x 2g, I(r_i, r_j), unimodular
  double MaximumRoundingError = 0.0;
  Id SegmentPairs = 0;

  /** (I(r_j, c))_j: exact, from the push-off cochains of the reference cycles. */
  std::vector<std::int64_t> IntersectionsWith(const Cycle& c) const;
  /** Coordinates x of the class of c: Intersection x = IntersectionsWith(c). */
  std::vector<std::int64_t> Coordinates(const Cycle& c) const;
  /** lk(a-, b+) of classes with coordinates xa, xb: xa^T Linking xb. */
  std::int64_t LinkingOf(
    const std::vector<std::int64_t>& xa, const std::vector<std::int64_t>& xb) const;
  /** Row L^T x (lk(c-, r_j+)) and column L x (lk(r_j-, c+)) of a class. */
  std::vector<std::int64_t> Row(const std::vector<std::int64_t>& x) const;
  std::vector<std::int64_t> Column(const std::vector<std::int64_t>& x) const;
  LoopType TypeOf(const std::vector<std::int64_t>& x) const;
  const SurfaceMesh& Surface() const { return *this->Mesh; }
  /** Per edge e (direction EdgeVertices[e][0] -> [1]), calls visit(cycle, value) for each
   * nonzero entry of the reference cycles' push-off cochains. */
  template<typename Visit>
  void ForEachCochainEntry(Id e, Visit&& visit) const
  {
    for (Id k = this->EdgeStart[e]; k < this->EdgeStart[e + 1]; ++k)
    {
      visit(this->EntryCycle[k], this->EntryValue[k]);
    }
  }
  const std::vector<std::int64_t>& InverseIntersectionMatrix() const
  {
    return this->InverseIntersection;
  }

private:
  friend ReferenceLinking ComputeReferenceLinking(
    const LinkingContext&, Id, const std::vector<Cycle>&, const NearbyTriangles*);
  /** EdgeStart, EntryCycle, EntryValue from the cochains of Cycles. */
  void BuildCochainIndex();
  const SurfaceMesh* Mesh = nullptr;
  std::vector<std::int64_t> InverseIntersection; ///< integer inverse of Intersection
  /** Per edge (CSR), the entries (reference cycle, value) of the push-off cochains, value
   * for the direction EdgeVertices[e][0] -> [1]. */
  std::vector<Id> EdgeStart, EntryCycle;
  std::vector<int> EntryValue;
};

/** Pushes off and links the reference cycles of component c, checks the result (Valid and
 * Problem say how it went). nearby: see LinkingContext::PushOff. */
ReferenceLinking ComputeReferenceLinking(const LinkingContext& context, Id c,
  const std::vector<Cycle>& reference, const NearbyTriangles* nearby = nullptr);

/** Labels and linking numbers of a set of cycles (vtkHandleTunnelLoops). */
struct LoopClassification
{
  std::vector<LoopType> Types;       ///< per cycle
  std::vector<std::string> Problems; ///< per cycle, empty when labelled
  /** n x n, lk(c_i-, c_j+); 0 for cycles of different or refused components. */
  std::vector<int> LinkingMatrix;
  /** Per component: why its cycles got no label (empty: labelled, or no cycles there). */
  std::vector<std::string> ComponentProblems;
  double MaximumRoundingError = 0.0;
  Id SegmentPairs = 0; ///< Gauss terms summed over all linking computations
};

/**
 * Classifies cycles (closed edge walks) against a reference homology basis per component:
 * reference = 2g cycles per closed component (a Z-basis, for example tree-cotree cycles), or
 * empty for ReferenceBasis(). Labels and matrix come from the cycles' own push-offs and are
 * checked against the coordinates in the reference basis.
 */
LoopClassification ClassifyLoops(const LinkingContext& context, const std::vector<Cycle>& cycles,
  const std::vector<Cycle>& reference = {});

/** Closed edge walks in non-decreasing length, one per call; false when exhausted. */
using CandidateStream = std::function<bool(Cycle& next)>;

struct HandleTunnelBasisOptions
{
  /** Stop reading the stream after this many candidates (0: until complete). */
  Id MaximumCandidates = 0;
  /** When the stream runs out before g loops of a type are found, search short loops of
   * that type directly: shortest cycles through the vertices of the loops found so far in
   * the cover of the surface where a loop closes iff it is trivial on the other side. */
  bool SearchCover = true;
  /** Range of the cover's sheets per coordinate (|z_i| <= CoverRange) and its size limit
   * (points times sheets). */
  Id CoverRange = 8;
  std::int64_t MaximumCoverSize = 4000000;
};

/** g handle loops and g tunnel loops of one component, chosen shortest first. */
struct HandleTunnelBasis
{
  Id Component = NoId;
  Id Genus = 0;
  std::vector<Cycle> Loops;
  std::vector<LoopType> Types; ///< Handle or Tunnel, per loop
  Id Handles = 0, Tunnels = 0;
  Id CandidatesRead = 0;  ///< taken from the stream
  Id CandidatesMixed = 0; ///< independent ones that were mixed (skipped)
  Id CoverLoops = 0;      ///< loops found by the cover search
  /** 2g loops, g of each type, independent over GF(2) (their mod-2 intersection matrix has
   * full rank), types confirmed by coordinates: checked, not assumed. */
  bool Complete = false;
  std::string Problem;
};

/**
 * Candidates whose Z/2 class is known before their walk (SigmaSearch's sorted stream, in
 * the classes of a HomologyAnnotation of the component): the greedy skips one whose class
 * the kept candidates' classes span without extracting its walk.
 */
struct ClassedCandidates
{
  size_t Count = 0;
  int Bits = 0; ///< 2g
  std::function<const std::uint64_t*(size_t)> Class;
  std::function<bool(size_t, Cycle&)> Walk; ///< false: skip this one
};

/** The greedy of ComputeHandleTunnelBasis over classed candidates (then the cover). */
HandleTunnelBasis ComputeHandleTunnelBasis(const ReferenceLinking& reference,
  const ClassedCandidates& candidates, const HandleTunnelBasisOptions& options = {});

/**
 * Greedy handle-and-tunnel basis of component c (reference: as for ClassifyLoops, already
 * linked): candidates are read shortest first; one is kept when its Z/2 class is
 * independent of the loops kept so far and its type (by coordinates) still lacks loops. A
 * handle and a tunnel class are never dependent mod 2 (H1(M) = H1(I) + H1(O) with any
 * coefficients), so one elimination serves both types.
 */
HandleTunnelBasis ComputeHandleTunnelBasis(const ReferenceLinking& reference,
  const CandidateStream& candidates, const HandleTunnelBasisOptions& options = {});

} // namespace curvaturecycles

#endif
