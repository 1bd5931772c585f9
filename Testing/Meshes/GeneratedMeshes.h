// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file GeneratedMeshes.h
 * @brief The catalog of generated test and benchmark surfaces, split into a tuning set and
 * a held-out set.
 *
 * Every mesh is made by code here (implicit solids polygonized by ImplicitPolygonizer.h,
 * then optionally clipped, combined or Loop-subdivided); none is copied from elsewhere.
 * Each comes with its expected topology per component and, where tests need it, analytic
 * extras (a knot tube's core curve and a meridian circle, an ellipsoid's umbilics).
 *
 * **Tuning set and held-out set.** Parameters of the algorithms (tolerances, weights,
 * field alignment, thresholds) may be tuned on the tuning cases only. The held-out cases
 * are different shapes, seeds and resolutions, for final measurements only:
 *   - tuning: pretzel2 and pretzel3 (3k, 12k, 50k faces, with and without 10% noise,
 *     seed 1), trefoil, torus-bumps, ellipsoid, animal, torus-tiny-features,
 *     torus-small-features,
 *     torus-in-sphere, bracket, bracket-486k (the bracket Loop-subdivided 3 times),
 *     coupling, the bounded variants pretzel2-bounded, trefoil-bounded, animal-bounded,
 *     bracket-bounded, and multi-tuning;
 *   - held-out: pretzel2-uneven and pretzel3-bent (6k and 25k faces, with and without 10%
 *     noise, seed 7), two-trefoils, eight, elephant, turbine, the bounded variants
 *     pretzel3-bent-bounded, eight-bounded, turbine-bounded, and multi-heldout.
 * `make-test-mesh --list` prints the split with genus and face counts.
 */
#ifndef curvaturecycles_testing_GeneratedMeshes_h
#define curvaturecycles_testing_GeneratedMeshes_h

#include "ImplicitPolygonizer.h"

#include <functional>
#include <string>
#include <vector>

namespace curvaturecycles
{
namespace testing
{

enum class MeshSet
{
  Tuning,
  HeldOut
};

inline const char* MeshSetName(MeshSet s)
{
  return s == MeshSet::Tuning ? "tuning" : "held-out";
}

/** How to make a case: 0 / negative fields keep the case's defaults. */
struct MeshRequest
{
  Id Faces = 0;        ///< approximate face count before subdivision (0: the case's)
  double Noise = -1;   ///< fraction of the mean edge length (< 0: the case's)
  long long Seed = -1; ///< noise seed (< 0: the case's)
  int Subdivide = -1;  ///< Loop subdivision steps after polygonization (< 0: the case's)
};

/**
 * A closed polyline (3 coordinates per vertex) with a known relation to the surface:
 *  - "core" (knot tubes): the tube's centre curve, inside the solid; (mug) the handle's
 *    centre line closed through the wall;
 *  - "meridian": a circle of twice the tube radius around the core (links it once),
 *    outside the solid; (mug) a circle around the handle's outermost cross-section;
 *  - "handle-meridian" (torus-tiny-features): a circle around the tiny handle's bar,
 *    outside the solid; "tunnel-core": the axis of the tiny drilled hole, closed far
 *    away, outside the solid.
 */
struct ReferenceCurve
{
  std::string Name;
  std::vector<double> Points;
};

/** A generated surface with what tests need to know about it. */
struct GeneratedMesh
{
  std::string Name;
  MeshSet Set = MeshSet::Tuning;
  PolygonSoup Soup;
  /** Expected genus and boundary loops per component, in SurfaceMesh's component order
   * (components numbered by their lowest face). */
  std::vector<int> Genus;
  std::vector<int> BoundaryLoops;
  /** Analytic closed curves near the surface (see ReferenceCurve). */
  std::vector<ReferenceCurve> Curves;
  /** Radius of the knot tubes (0 for other shapes). */
  double TubeRadius = 0;
  /** Analytic points of interest (3 per point): an ellipsoid's umbilics. */
  std::vector<double> MarkedPoints;
  /** The polygonizer's figures of the (last) implicit part. */
  PolygonizeReport Report;
};

/** One entry of the catalog. */
struct MeshCase
{
  std::string Name;
  MeshSet Set = MeshSet::Tuning;
  std::string Description;
  MeshRequest Defaults;
  /** Expected genus per component (for --list; the mesh carries its own). */
  std::vector<int> Genus;
  /** Built by TestGeneratedMeshes: every shape at its default resolution (the pretzels'
   * finer resolutions are left to benchmarks). */
  bool InUnitTest = true;
  std::function<GeneratedMesh(const MeshRequest&)> Make;
};

/** Every case, tuning set first. */
const std::vector<MeshCase>& MeshCatalog();

/** The case of that name, nullptr if none. */
const MeshCase* FindMeshCase(const std::string& name);

/** Builds a case; fields of `request` left at their defaults take the case's values. */
GeneratedMesh MakeGeneratedMesh(const MeshCase& c, const MeshRequest& request = MeshRequest());

/** Drops the faces with a vertex on the positive side of the plane n . x = d, then more
 * faces where needed so that no vertex is pinched (the result stays a 2-manifold with
 * boundary); unused points are removed. */
PolygonSoup ClipByPlane(const PolygonSoup& soup, const Point3& n, double d);

/** Concatenation of soups (point ids shifted), in order. */
PolygonSoup ConcatenateSoups(const std::vector<PolygonSoup>& parts);

/** Closed (p, q) torus knot on the torus of radii R, r, rotated by `phase` about z. */
std::vector<double> TorusKnotCurve(int p, int q, double R, double r, double phase, int samples);

} // namespace testing
} // namespace curvaturecycles

#endif
