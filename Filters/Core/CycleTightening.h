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
#include "SurfaceMesh.h"

namespace curvaturecycles
{

/** Euclidean length of a walk. */
double WalkLength(const SurfaceMesh& mesh, const Cycle& cycle);

/** Tightens in place; returns the number of local moves applied. */
Id TightenCycle(const SurfaceMesh& mesh, Cycle& cycle, bool widerSearch);

/** Edge joining a and b, found through the rotation at a (NoId if none). */
Id FindEdge(const SurfaceMesh& mesh, Id a, Id b);

} // namespace curvaturecycles

#endif
