// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Linking.h
 * @brief Push-offs of cycles off a closed embedded surface and their exact linking numbers:
 * the geometry behind the handle / tunnel labels of HandleTunnel.h (beyond paper Sec. 4;
 * Dey, Li, Sun 2007).
 *
 * Push-offs: each vertex v of a cycle moves along its outward normal n_v (the area-weighted
 * normal of its triangles, oriented by the component's signed volume; it must lie above the
 * plane of every triangle at v, with margin kappa_v = min n_v . n_f; where the average does
 * not clear them by 0.1 the direction of largest margin is used) by
 *   delta_v = min(OffsetFraction * l_v * kappa_v, ClearanceFraction * D_v),
 * l_v the shortest edge at v, D_v the distance from the cycle's edges at v to the nearest
 * face touching neither end of that edge (found in a grid over the triangles near the
 * cycles). The ribbon between an edge ab and its push-off then stays closer to ab than any
 * such face, so it can meet the surface only in faces around a or b; those are certified by
 * their planes or tested exactly (triangle against triangle, shared vertices and edges
 * allowed), and delta is halved at a and b until none is met. So c- lies in the bounded
 * side, c+ in the unbounded one, each joined to c by a ribbon that meets the surface in c.
 *
 * Linking numbers: the Gauss integral of two straight segments is the solid angle of a
 * planar parallelogram seen from the origin (Banchoff), in closed form (Van Oosterom and
 * Strackee), summed over all segment pairs and rounded; more than RoundingTolerance from an
 * integer is refused. Before summing, each curve is shortened by removing a vertex b of a
 * run a b c whenever the triangle abc stays clear of the other set of curves: a homotopy in
 * the complement of the other curves, so every linking number is unchanged, and far from
 * each other two curves shrink to a few chords.
 */
#ifndef curvaturecycles_Linking_h
#define curvaturecycles_Linking_h

#include "Embedding.h"
#include "FundamentalCycles.h"
#include "ParallelFor.h"
#include "SurfaceMesh.h"

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace curvaturecycles
{

struct LinkingOptions
{
  /** Push-off distance as a fraction of the shortest edge at the vertex (times kappa_v). */
  double OffsetFraction = 0.1;
  /** At most this fraction of the distance to the nearest face not adjacent to the edge. */
  double ClearanceFraction = 0.5;
  /** Refuse a linking number further than this from an integer. */
  double RoundingTolerance = 0.1;
  /** Search every component for self-intersections (a refusal); off trusts the input. */
  bool CheckEmbedding = true;
  /** Halvings of delta at a vertex before a cycle is refused as not pushable. */
  int MaximumOffsetHalvings = 8;
  /** Parallel loop hook (the filters plug vtkSMPTools in; empty: serial). */
  ParallelFor For;
};

/** A cycle pushed into the inside (Inner) and the outside (Outer), vertex by vertex. */
struct PushedCycle
{
  std::vector<Vec3> Inner, Outer;
  std::vector<double> Offset; ///< delta per cycle vertex
};

/** Integer linking numbers of inner curve i with outer curve j, row-major. */
struct LinkingNumbers
{
  std::vector<int> Matrix;
  Id Rows = 0, Columns = 0;
  double MaximumRoundingError = 0.0; ///< largest |x - round(x)| over the entries
  bool Valid = true;                 ///< every entry within the rounding tolerance
  Id SegmentPairs = 0;               ///< Gauss terms summed (after shortening)
};

/** Gauss linking integral of the segments p1p2 and p3p4 (a signed fraction of 1). */
double SegmentPairLinking(const Vec3& p1, const Vec3& p2, const Vec3& p3, const Vec3& p4);

/** Gauss integral of two closed polygons, every segment pair, not rounded. */
double PolygonLinking(const std::vector<Vec3>& a, const std::vector<Vec3>& b);

/**
 * Each closed polygon of `curves` shortened by vertex removals whose swept triangle stays
 * further than margin from every segment of the closed polygons `obstacles` (a homotopy in
 * their complement: linking numbers with them are unchanged). At least 3 vertices are kept.
 */
std::vector<std::vector<Vec3>> ShortenAgainst(const std::vector<std::vector<Vec3>>& curves,
  const std::vector<std::vector<Vec3>>& obstacles, double margin, const ParallelFor& pfor = {});

/** lk(inner[i], outer[j]) for all pairs: shortening both ways, Gauss sums, rounding. */
LinkingNumbers ComputeLinkingNumbers(const std::vector<std::vector<Vec3>>& inner,
  const std::vector<std::vector<Vec3>>& outer, double margin, const LinkingOptions& options);

/** Triangles within reach of some push-offs (or of all), in a grid: PushOff's search
 * structure for the distance to non-adjacent faces. */
struct NearbyTriangles
{
  FaceTriangles Triangles;
  TriangleGrid Grid;
};

/**
 * Geometry of the closed components of one mesh: orientation (signed volume), embedding
 * (self-intersections, when CheckEmbedding), and the push-offs of cycles.
 */
class LinkingContext
{
public:
  LinkingContext(const SurfaceMesh& mesh, const LinkingOptions& options);

  const SurfaceMesh& Mesh() const { return this->M; }
  const LinkingOptions& Options() const { return this->Opt; }
  /** Can the loops of component c be classified; otherwise Problem(c) says why. */
  bool Classifiable(Id c) const { return this->Problems[c].empty(); }
  const std::string& Problem(Id c) const { return this->Problems[c]; }
  const ComponentEmbedding& Embedding(Id c) const { return this->Geometry[c]; }
  /** +1 when the mesh's face orientation points out of the bounded side, -1 otherwise. */
  int OutwardSign(Id c) const { return this->Outward[c]; }

  /**
   * The triangles close enough to these cycles' edges to bound their push-offs, found in
   * one pass over the faces (no grid over the whole mesh). A cycle pushed off with it must
   * be one of these.
   */
  NearbyTriangles TrianglesNear(const std::vector<const Cycle*>& cycles) const;

  /** Pushes a closed edge walk off both sides; false (and why) if it cannot. nearby: from
   * TrianglesNear for a set containing the cycle; null: a grid over every triangle (built
   * once, or by the embedding check). */
  bool PushOff(const Cycle& cycle, PushedCycle& pushed, std::string& problem,
    const NearbyTriangles* nearby = nullptr) const;

  /**
   * PushOff of each of `cycles` (ok[k], pushed[k], problems[k]: the same results, bit for
   * bit), with the frame of a vertex (star, direction, wanted offset), the clearance of an
   * edge and the first test of a ribbon (edge and both offsets) that several cycles share
   * computed once; parallel: over vertices, edges and ribbons with Options().For.
   */
  std::vector<unsigned char> PushOffAll(const std::vector<const Cycle*>& cycles,
    std::vector<PushedCycle>& pushed, std::vector<std::string>& problems,
    const NearbyTriangles* nearby = nullptr, bool parallel = true) const;

private:
  const NearbyTriangles& AllTriangles() const;

  const SurfaceMesh& M;
  LinkingOptions Opt;
  std::vector<unsigned char> Closed; ///< valid, closed components
  MeshExtent Extent;
  mutable std::unique_ptr<NearbyTriangles> All;
  mutable std::once_flag AllOnce;
  std::vector<ComponentEmbedding> Geometry;
  std::vector<int> Outward;
  std::vector<std::string> Problems;
};

} // namespace curvaturecycles

#endif
