// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ShapeLibrary.h
 * @brief The implicit solids behind the catalog (GeneratedMeshes.h), with their expected
 * topology. Internal to the CurvatureCyclesTestMeshes library: use the catalog.
 */
#ifndef curvaturecycles_testing_ShapeLibrary_h
#define curvaturecycles_testing_ShapeLibrary_h

#include "GeneratedMeshes.h"

namespace curvaturecycles
{
namespace testing
{

/** An implicit solid with its expected topology and reference data. */
struct ImplicitShape
{
  ImplicitSurface Surface;
  std::vector<int> Genus; ///< per component, in the order the polygonizer emits them
  /** Smooth shapes have no creases: every vertex is relaxed. CSG parts set 45 degrees. */
  double CreaseAngle = 180.0;
  std::vector<ReferenceCurve> Curves;
  double TubeRadius = 0;
  std::vector<double> MarkedPoints;
};

// Smooth shapes (SmoothShapes.cxx).
ImplicitShape Pretzel2();
ImplicitShape Pretzel3();
ImplicitShape Pretzel2Uneven();
ImplicitShape Pretzel3Bent();
ImplicitShape Trefoil();
ImplicitShape TwoTrefoils();
ImplicitShape TorusBumps();
ImplicitShape Ellipsoid(double a, double b, double c);
ImplicitShape TorusTinyFeatures();
ImplicitShape TorusSmallFeatures();
ImplicitShape TorusInSphere();
ImplicitShape Mug();

// CAD-like parts (CadShapes.cxx).
ImplicitShape Bracket();
ImplicitShape Coupling();
ImplicitShape Turbine();

// Organic shapes (OrganicShapes.cxx).
ImplicitShape Animal();
ImplicitShape Eight();
ImplicitShape Elephant();

} // namespace testing
} // namespace curvaturecycles

#endif
