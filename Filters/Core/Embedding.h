// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Embedding.h
 * @brief Is a closed component embedded, and which side is inside: the geometric
 * preconditions of the handle / tunnel classification (Linking.h).
 *
 * Handles and tunnels are defined by the two sides of the surface in space (Dey, Li, Sun
 * 2007): a component that touches or crosses itself has no inside. This unit splits the
 * real faces of the chosen components into triangles (polygons as fans from their first
 * corner, the same surface every test here sees), puts them in a uniform grid, and finds
 * pairs of triangles that meet other than along the vertices and edges they share. It also
 * gives each component its signed volume, which says whether the consistently oriented
 * faces (SurfaceMesh) point out of the bounded side.
 *
 * Predicates are evaluated in double precision with a relative tolerance: a configuration
 * within the tolerance of touching counts as touching, so every decision errs towards
 * "intersecting" (a refusal), never towards a wrong classification. A "meets" of two
 * triangles is then checked against distances: when the edges through which they could meet
 * are further apart than 1e-6 of the pair's extent, they do not (nearly coplanar flat faces
 * of CAD meshes read as touching otherwise).
 */
#ifndef curvaturecycles_Embedding_h
#define curvaturecycles_Embedding_h

#include "ParallelFor.h"
#include "SurfaceMesh.h"

#include <Eigen/Core>
#include <Eigen/Geometry> // cross products

#include <algorithm>
#include <array>
#include <functional>
#include <string>
#include <vector>

namespace curvaturecycles
{

using Vec3 = Eigen::Vector3d;

/** Coordinates of point v. */
inline Vec3 PointOf(const SurfaceMesh& mesh, Id v)
{
  return Vec3(mesh.Points[3 * v], mesh.Points[3 * v + 1], mesh.Points[3 * v + 2]);
}

/** Triangles of real faces (fans from the first corner), in the mesh's orientation. */
struct FaceTriangles
{
  std::vector<std::array<Id, 3>> Vertices; ///< point ids
  std::vector<Id> Face;                    ///< mesh face of each triangle
  /** 1 when the triangle is its whole face (a triangular face): then the face's corners
   * are the triangle's, and adjacency tests need not read the face. */
  std::vector<unsigned char> WholeFace;
};

/** The triangles of the real faces of the components with include[c] != 0. */
FaceTriangles TriangulateFaces(const SurfaceMesh& mesh, const std::vector<unsigned char>& include);

/** Appends the fan triangles of face f. */
void AppendFaceTriangles(const SurfaceMesh& mesh, Id f, FaceTriangles& triangles);

/** Per component: the signed volume enclosed by its oriented real faces and their area. */
struct ComponentVolume
{
  double SignedVolume = 0.0;
  double Area = 0.0; ///< 0 when not asked for
  /** Sum over the fan triangles of (|ab|^2 + |bc|^2 + |ca|^2) / (4 sqrt 3), at least the
   * area (Weitzenboeck's inequality) and within 1.2x of it for well-shaped triangles: a
   * bound without a square root per face. */
  double AreaBound = 0.0;
};
/** Box of the points of real faces and their longest edge. */
struct MeshExtent
{
  Vec3 Lo = Vec3::Zero(), Hi = Vec3::Zero();
  double LongestEdge = 0.0;
};
/** Signed volume, area bound and (when area) area per component, in one pass over the faces
 * (which also gives the extent, when asked for). pfor: a parallel loop over fixed blocks of
 * faces, summed in block order, so the sums are the same for any number of threads (empty:
 * serial); the volume and the area do not depend on whether the others are asked for. */
std::vector<ComponentVolume> ComponentVolumes(const SurfaceMesh& mesh, MeshExtent* extent = nullptr,
  const ParallelFor& pfor = {}, bool area = true);

/**
 * Uniform grid over the bounding boxes of triangles. Each triangle is listed in every cell
 * its box overlaps; queries report each triangle once without any per-query state (a
 * triangle is reported from the first cell of its range inside the query range), so
 * queries may run in parallel.
 */
class TriangleGrid
{
public:
  /** cellSize <= 0: about twice the mean triangle edge, enlarged to keep the grid at most
   * a few cells per triangle. */
  void Build(const SurfaceMesh& mesh, const FaceTriangles& triangles, double cellSize = 0.0);

  /** Calls visit(t) once for every triangle t whose box overlaps the box [lo, hi]. */
  template<typename Visit>
  void ForEachInBox(const Vec3& lo, const Vec3& hi, Visit&& visit) const
  {
    if (this->Lo.empty() || (hi.array() < this->Origin.array()).any())
    {
      return;
    }
    const std::array<Id, 3> c0 = this->CellOf(lo), c1 = this->CellOf(hi);
    for (Id k = c0[2]; k <= c1[2]; ++k)
      for (Id j = c0[1]; j <= c1[1]; ++j)
        for (Id i = c0[0]; i <= c1[0]; ++i)
        {
          const Id cell = this->CellIndex(i, j, k);
          for (Id s = this->CellStart[cell]; s < this->CellStart[cell + 1]; ++s)
          {
            const Id t = this->CellTriangles[s];
            const auto& f = this->FirstCell[t];
            // Report t from the first cell of its range inside the query's range only.
            if (i != std::max(f[0], c0[0]) || j != std::max(f[1], c0[1]) ||
              k != std::max(f[2], c0[2]))
            {
              continue;
            }
            if ((this->Lo[t].array() <= hi.array()).all() &&
              (this->Hi[t].array() >= lo.array()).all())
            {
              visit(t);
            }
          }
        }
  }

  /** Calls visit(t1, t2) once for every pair of triangles with overlapping boxes, t1 < t2;
   * cells [begin, end) of CellCount() only (for a parallel partition). A pair is reported
   * from the first cell of the overlap of the two triangles' ranges: the cell where, along
   * each axis, one of the two ranges begins. */
  template<typename Visit>
  void ForEachOverlappingPair(Id beginCell, Id endCell, Visit&& visit) const
  {
    std::vector<CellEntry> entries;
    for (Id cell = beginCell; cell < endCell; ++cell)
    {
      this->GatherCell(cell, entries);
      const size_t n = entries.size();
      for (size_t s = 0; s < n; ++s)
      {
        const CellEntry& e1 = entries[s];
        for (size_t r = s + 1; r < n; ++r)
        {
          const CellEntry& e2 = entries[r];
          if ((e1.Begins | e2.Begins) == 7 && (e1.Lo.array() <= e2.Hi.array()).all() &&
            (e2.Lo.array() <= e1.Hi.array()).all())
          {
            visit(std::min(e1.Triangle, e2.Triangle), std::max(e1.Triangle, e2.Triangle));
          }
        }
      }
    }
  }

  Id CellCount() const { return static_cast<Id>(this->CellStart.size()) - 1; }
  const Vec3& BoxLo(Id t) const { return this->Lo[t]; }
  const Vec3& BoxHi(Id t) const { return this->Hi[t]; }

private:
  /** A triangle listed in a cell, with its box; bit k of Begins: its range of cells begins
   * at this cell along axis k. */
  struct CellEntry
  {
    Vec3 Lo, Hi;
    Id Triangle;
    int Begins;
  };
  /** The entries of one cell, in CellTriangles' order. */
  void GatherCell(Id cell, std::vector<CellEntry>& entries) const;

  std::array<Id, 3> CellOf(const Vec3& p) const
  {
    std::array<Id, 3> c;
    for (int k = 0; k < 3; ++k)
    {
      // Clamped below at 0 first, so truncation is floor.
      const double x = std::max(0.0, (p[k] - this->Origin[k]) / this->Size);
      c[k] = x >= this->Dims[k] - 1 ? this->Dims[k] - 1 : static_cast<Id>(x);
    }
    return c;
  }
  Id CellIndex(Id i, Id j, Id k) const { return (k * this->Dims[1] + j) * this->Dims[0] + i; }

  Vec3 Origin = Vec3::Zero();
  double Size = 1.0;
  std::array<Id, 3> Dims{ 1, 1, 1 };
  std::vector<Vec3> Lo, Hi;                 ///< per triangle box
  std::vector<std::array<Id, 3>> FirstCell; ///< per triangle, lowest cell of its range
  std::vector<Id> CellStart, CellTriangles; ///< CSR: cell -> triangles
};

/** Sign of the orientation of d with respect to the plane abc (0 within the tolerance). */
int OrientationSign(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/**
 * The plane of a triangle abc for many OrientationSign(a, b, c, d) tests: Sign(d) does the
 * same arithmetic in the same order, so it gives the same sign, with the triangle's part
 * (its normal and the tolerance's scale) computed once.
 */
struct OrientedPlane
{
  Vec3 Origin = Vec3::Zero(), Normal = Vec3::Zero();
  double Scale = 0.0; ///< tolerance^2 |b - a|^2 |c - a|^2

  OrientedPlane() = default;
  OrientedPlane(const Vec3& a, const Vec3& b, const Vec3& c);
  int Sign(const Vec3& d) const
  {
    const Vec3 w = d - this->Origin;
    const double o = this->Normal.dot(w);
    const double bound = this->Scale * w.squaredNorm();
    return o * o <= bound ? 0 : (o > 0.0 ? 1 : -1);
  }
};

/** Does the closed segment pq meet the closed triangle abc (touching counts)? */
bool SegmentMeetsTriangle(
  const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c);

/**
 * Do two triangles meet anywhere other than in the vertices they share? Shared vertices are
 * recognised by equal ids (ids < 0 are never shared): no shared vertex, any contact counts;
 * one shared vertex, only contact away from it; a shared edge, only a fold onto each other.
 */
bool TrianglesMeetImproperly(const std::array<Vec3, 3>& a, const std::array<Id, 3>& aIds,
  const std::array<Vec3, 3>& b, const std::array<Id, 3>& bIds);

/** The point of the closed triangle abc nearest to p (degenerate triangles allowed). */
Vec3 ClosestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/** Euclidean distance between the segment pq and the triangle abc. */
double SegmentTriangleDistance(
  const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c);

/** Geometric checks of one component. */
struct ComponentEmbedding
{
  bool Checked = false;     ///< a valid, closed component (the others are not examined)
  bool Embedded = false;    ///< no two of its triangles meet improperly
  Id IntersectingPairs = 0; ///< number of improperly meeting triangle pairs found
  std::array<Id, 2> FirstIntersection{ NoId, NoId }; ///< the faces of the first pair
  /** Volume enclosed by the oriented faces: > 0 when they point out of the bounded side. */
  double SignedVolume = 0.0;
};

/**
 * Signed volume of every component with check[c] != 0, and, if findIntersections, its
 * self-intersections (pairs within one component; pairs across components are ignored:
 * each component's inside is its own). For runs the pair search over a partition of the
 * grid cells (empty: serial); the result does not depend on the partition.
 */
std::vector<ComponentEmbedding> CheckEmbedding(const SurfaceMesh& mesh,
  const FaceTriangles& triangles, const TriangleGrid& grid, const std::vector<unsigned char>& check,
  bool findIntersections, const ParallelFor& For = {});

} // namespace curvaturecycles

#endif
