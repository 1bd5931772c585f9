// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Intersection.h
 * @brief Signed algebraic intersection of closed edge walks by left push-off (Sec. 4.1).
 *
 * Cycle A is pushed off to its left into the faces beside it: at each vertex of A the
 * pushed curve crosses exactly the edges that leave the vertex strictly between A's
 * outgoing and incoming edge, counter-clockwise. That gives a cochain on edges, and
 * I(A, B) is its sum along B. Shared vertices and shared edges are handled because the
 * pushed curve touches no vertex. Valid (oriented, manifold) components only.
 */
#ifndef curvaturecycles_Intersection_h
#define curvaturecycles_Intersection_h

#include "FundamentalCycles.h"
#include "SurfaceMesh.h"

#include <vector>

namespace curvaturecycles
{

/** Sparse cochain: (edge, value) pairs where value counts crossings of edge a->b. */
struct PushOffCochain
{
  std::vector<Id> Edges;
  std::vector<int> Values;
};

/** The crossings of A's left push-off with the mesh edges. */
PushOffCochain LeftPushOff(const SurfaceMesh& mesh, const Cycle& a);

/** Signed intersection number I(A, B): positive when B crosses A from right to left. */
int SignedIntersection(const SurfaceMesh& mesh, const Cycle& a, const Cycle& b);

/** Full antisymmetric matrix of signed intersection numbers, row-major n x n. */
std::vector<int> IntersectionMatrix(const SurfaceMesh& mesh, const std::vector<Cycle>& cycles);

/** Rank over GF(2) of an n x n integer matrix (entries taken mod 2). */
int RankMod2(const std::vector<int>& matrix, int n);

} // namespace curvaturecycles

#endif
