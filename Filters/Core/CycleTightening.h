// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CycleTightening.h
 * @brief Local shortening of closed edge walks that keeps their homotopy class (Sec. 3.3).
 *
 * The paper's rule: a walk through two edges u-v, v-w of a triangle (u, v, w) is rerouted
 * through the third edge u-w. Backtracking u-v-u is cancelled. The "wider search" the
 * paper mentions: at a vertex v whose faces are all real triangles, u-v-w may be replaced
 * by either arc of the ring of neighbours of v from u to w when that is shorter; the star
 * of v is a disk, so the walk keeps its homotopy class; an arc that turns back along the
 * walk counts the backtracking it creates as cancelled. Rules are applied to a fixed point.
 */
#ifndef curvaturecycles_CycleTightening_h
#define curvaturecycles_CycleTightening_h

#include "FundamentalCycles.h"
#include "ParallelFor.h"
#include "SurfaceMesh.h"

#include <vector>

namespace curvaturecycles
{

/** Euclidean length of a walk. */
double WalkLength(const SurfaceMesh& mesh, const Cycle& cycle);

/**
 * The star of every vertex of the valid components, as TightenCycle reads it: the ring of
 * neighbours in ccw order from VertexHalfEdge[v], per neighbour the edge to it and the third
 * vertex of the real triangle of v -> neighbour (NoId if that face is not one). Reading a
 * star here is one contiguous read instead of a rotation, a chain of dependent reads over
 * the half-edge arrays: worth building once when the walks to tighten are long against the
 * mesh (the 2000 cycles of a genus-1000 plate visit 1.5M vertices of 528k). Results are the
 * same with and without it.
 */
struct VertexStars
{
  std::vector<Id> Start; ///< vertex v's slots: Start[v] .. Start[v+1]-1 (none: not valid)
  std::vector<Id> Ring, Third, Edge;
  std::vector<unsigned char> AllTriangles; ///< every face at v is a real triangle
};

/** The stars of the mesh; `parallelFor` (optional) partitions the vertices. */
VertexStars BuildVertexStars(const SurfaceMesh& mesh, const ParallelFor& parallelFor = nullptr);

/** Tightens in place; returns the number of local moves applied. `stars`, if given, must be
 * BuildVertexStars(mesh). */
Id TightenCycle(
  const SurfaceMesh& mesh, Cycle& cycle, bool widerSearch, const VertexStars* stars = nullptr);

/** Edge joining a and b, found through the rotation at a (NoId if none). */
Id FindEdge(const SurfaceMesh& mesh, Id a, Id b);

} // namespace curvaturecycles

#endif
