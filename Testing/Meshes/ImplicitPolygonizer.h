// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ImplicitPolygonizer.h
 * @brief Closed, orientable, embedded triangle meshes of implicit surfaces f = 0.
 *
 * Marching tetrahedra on a regular grid: each cube is split into the 6 tetrahedra around
 * its main diagonal (the Kuhn split, consistent between neighbouring cubes), grid values
 * are nudged off exact zero, and each crossed grid edge gets one welded vertex at the root
 * of f along the edge. Every crossed edge is surrounded by a ring of crossed tetrahedra,
 * so the output is always a closed 2-manifold, oriented with normals toward f > 0, and
 * embedded (each triangle lies in its tetrahedron).
 *
 * Only grid blocks near the surface are visited: f must be Lipschitz with the declared
 * bound L (L = 1 for the signed distances of ImplicitFunctions.h), so a block whose centre
 * value exceeds L times its half-diagonal holds no root.
 *
 * Polygonize() then (PolygonizerSteps.h): for CSG solids, splits every edge between two
 * leaves on their crease, so sharp edges become chains of mesh edges; coarsens to the
 * target edge length by edge collapses under the link condition (the topology cannot
 * change) with Delaunay flips, which also removes the slivers of marching; and runs a few
 * passes of tangential relaxation (toward the 1-ring centroid, in the tangent plane) with
 * Newton projection back onto f = 0. Moves that flip a triangle are refused; crease
 * vertices slide along their crease, corners stay. Optional normal noise displaces every
 * vertex along its normal by a seeded uniform amount. Everything is deterministic: the
 * same function, options and seed give the same soup, bit for bit.
 */
#ifndef curvaturecycles_testing_ImplicitPolygonizer_h
#define curvaturecycles_testing_ImplicitPolygonizer_h

#include "ImplicitFunctions.h"

#include <functional>
#include <memory>

namespace curvaturecycles
{
namespace testing
{

/** An implicit solid: Value < 0 inside, > 0 outside, f > 0 outside the box. */
struct ImplicitSurface
{
  std::function<double(const Point3&)> Value;
  /** Bound on |grad f|; the block culling relies on it. */
  double Lipschitz = 1.0;
  Point3 Lower = Point3::Constant(-1.0);
  Point3 Upper = Point3::Constant(1.0);
  /** Set for CSG parts (Value is then Csg->Value): creases are meshed as edges. */
  std::shared_ptr<const CsgTree> Csg;
  /** Smallest feature (bar radius, hole radius, half gap) the grid must resolve; the grid
   * spacing is at most 0.7 of it, and the mesh is coarsened to the face target after. */
  double FeatureSize = 0.0;
  /** How far the surface may reach beyond [Lower, Upper] (a smooth union bulges out by up
   * to a quarter of its blend radius): the grid extends by whole cells to cover it. */
  double Margin = 0.0;
};

struct PolygonizeOptions
{
  /** Grid spacing; 0 chooses it from TargetFaces (the area of a coarse probe run) and the
   * surface's FeatureSize. An explicit spacing only cleans the mesh (target edge 0.54 h). */
  double Spacing = 0.0;
  Id TargetFaces = 10000;
  int RelaxationPasses = 6;
  /** Degrees: a vertex whose normal differs from a neighbour's by more is not relaxed
   * (sharp edges of non-CSG functions; CSG creases are meshed exactly instead). */
  double CreaseAngle = 45.0;
  /** Uniform normal displacement in [-Noise, Noise] x the mean edge length; 0 = none. */
  double Noise = 0.0;
  unsigned Seed = 1;
};

/** Quantiles of the smallest angle of each triangle, in degrees. */
struct AngleQuantiles
{
  double Min = 0, Q01 = 0, Q05 = 0, Median = 0;
};

struct PolygonizeReport
{
  double Spacing = 0;
  Id VisitedCells = 0;    ///< cells in blocks that survived culling
  Id EvaluatedPoints = 0; ///< grid values computed
  Id FrozenVertices = 0;  ///< crease vertices left in place
  Id RefusedMoves = 0;    ///< relaxation moves that would have flipped a triangle
  AngleQuantiles Before, After;
};

/** Marching tetrahedra only: the raw closed mesh at grid spacing h. */
PolygonSoup MarchTetrahedra(const ImplicitSurface& s, double h, PolygonizeReport* report = nullptr);

/** Tangential relaxation with projection onto f = 0 (triangle soups only). */
void RelaxOnSurface(PolygonSoup& soup, const ImplicitSurface& s, int passes, double creaseAngle,
  PolygonizeReport* report = nullptr);

/** Moves every vertex along its (area-weighted) normal by a seeded uniform amount in
 * [-fraction, fraction] x the mean edge length. */
void AddNormalNoise(PolygonSoup& soup, double fraction, unsigned seed);

/** The whole pipeline: march, relax, add noise. */
PolygonSoup Polygonize(
  const ImplicitSurface& s, const PolygonizeOptions& options, PolygonizeReport* report = nullptr);

/** Smallest-angle quantiles over the triangles of a soup. */
AngleQuantiles MinAngleQuantiles(const PolygonSoup& soup);

/** Mean edge length of a triangle soup (each interior edge counted twice). */
double MeanEdgeLength(const PolygonSoup& soup);

/** Unit gradient of f at p by central differences of step `step`. */
Point3 ImplicitNormal(const ImplicitSurface& s, const Point3& p, double step);

} // namespace testing
} // namespace curvaturecycles

#endif
