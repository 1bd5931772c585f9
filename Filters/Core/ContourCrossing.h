// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ContourCrossing.h
 * @brief O(1) signed crossing of two fundamental cycles of one spanning tree (Sec. 4.1).
 *
 * Every non-tree edge e = (a, b) of a spanning tree T closes the tree cycle C_e: e from
 * a = EdgeVertices[e][0] to b = EdgeVertices[e][1], then the tree path back to a.
 * Contracting T (a contractible graph) to one vertex keeps every homology class and turns
 * each C_e into a loop at that vertex; the rotation of the contracted vertex is the contour
 * (Euler tour) of T walked in the mesh rotation. Two loops at one vertex of an oriented
 * surface have algebraic intersection +-1 when their four ends interleave around the
 * vertex and 0 otherwise, so after one O(n) walk every pair is answered in O(1), exactly:
 * shared endpoints and shared tree paths need no perturbation, because the four ends are
 * four distinct corners of the contour even when they sit on the same vertex.
 *
 * The paper's own test (same sorted order of the four endpoints in preorder and postorder,
 * and interleaved) is kept as PaperPrePostOddCrossing for comparison only: it answers
 * "even" whenever one endpoint is an ancestor of another, but crossing parity is a homology
 * invariant, and there the true parity depends on which corner of the ancestor the edge
 * leaves from. Testing/Core/TestContourCrossing shows such pairs on real meshes.
 */
#ifndef curvaturecycles_ContourCrossing_h
#define curvaturecycles_ContourCrossing_h

#include "FundamentalCycles.h"
#include "SpanningTree.h"
#include "SurfaceMesh.h"

#include <vector>

namespace curvaturecycles
{

/** The contour of T: where each non-tree half-edge leaves its origin, in walk order. */
struct TreeContour
{
  /**
   * Per half-edge: index along the contour of the corner where a non-tree half-edge
   * leaves its origin; NoId on tree half-edges and outside valid components. Positions of
   * one component form one contiguous range, [ComponentStart[c], ComponentStart[c + 1]).
   */
  std::vector<Id> Position;
  std::vector<Id> ComponentStart;
  /** Per vertex: first and last visit of the walk (children in counter-clockwise order
   * after the parent edge), the numbering the paper's test uses; NoId outside T. */
  std::vector<Id> Preorder;
  std::vector<Id> Postorder;
};

/**
 * Walks the contour of every tree of the forest in the mesh rotation (RotateCcw), without
 * recursion: O(number of half-edges). The tree must span each valid component.
 */
TreeContour BuildTreeContour(const SurfaceMesh& mesh, const RootedTree& tree);

/**
 * Signed intersection I(C_e, C_f) of the tree cycles of non-tree edges e and f, with the
 * sign convention of SignedIntersection (Intersection.h). 0 when e == f, when they lie in
 * different components or when either is a tree edge.
 */
int ContourCrossing(const SurfaceMesh& mesh, const TreeContour& contour, Id e, Id f);

/**
 * The paper's Sec. 4.1 parity test, for comparison only (wrong in ancestor cases): true
 * when the four endpoints are distinct, appear in the same order in preorder and
 * postorder, and that order interleaves the two edges. Shared endpoints, for which the
 * paper gives no rule, answer false. The paper visits children clockwise, TreeContour
 * counter-clockwise: a mirror image, which changes no interleaving.
 */
bool PaperPrePostOddCrossing(const SurfaceMesh& mesh, const TreeContour& contour, Id e, Id f);

/** True when one endpoint of e is a tree ancestor of an endpoint of f or vice versa
 * (shared endpoints excluded): the pairs where the paper's test may be wrong. */
bool HasAncestorEndpoints(const SurfaceMesh& mesh, const TreeContour& contour, Id e, Id f);

/** The tree cycle C_e as a closed edge walk (Cycle.Vertices[0] = EdgeVertices[e][0]). */
Cycle TreeCycle(const SurfaceMesh& mesh, const RootedTree& tree, Id e);

/**
 * +1 (-1) when the cycle is the untightened tree cycle of its GeneratorEdge traversed in
 * the direction of C_e (reversed): it uses the generator exactly once and otherwise tree
 * edges only. 0 otherwise (tightened cycles, boundary loops), where only the general
 * push-off count applies.
 */
int TreeCycleOrientation(const SurfaceMesh& mesh, const RootedTree& tree, const Cycle& cycle);

/**
 * Signed intersection matrix (row-major n x n) of tree cycles by ContourCrossing, O(n + g^2)
 * after the contour. Returns an empty vector if any cycle is not an untightened tree cycle
 * of this tree (use IntersectionMatrix from Intersection.h for those).
 */
std::vector<int> ContourIntersectionMatrix(const SurfaceMesh& mesh, const RootedTree& tree,
  const TreeContour& contour, const std::vector<Cycle>& cycles);

} // namespace curvaturecycles

#endif
