// SPDX-License-Identifier: BSD-3-Clause
// Every generated case small enough for a unit test (GeneratedMeshes.h) is a valid surface
// with the expected topology: built with BuildSurfaceMesh it is manifold, orientable and
// finite, consistently oriented with outward normals, free of degenerate faces, with the
// expected genus and boundary loops per component; it is identical when made twice, and
// its reference curves lie on the documented side (winding numbers), it does not cross
// itself (triangle pairs tested through a grid). Loop subdivision keeps
// the topology and multiplies faces by 4.
#include "GeneratedMeshes.h"
#include "ImplicitPolygonizer.h"
#include "LoopSubdivision.h"
#include "MeshChecks.h"
#include "ShapeLibrary.h"
#include "SurfaceMesh.h"
#include "TestChecker.h"

#include <cstdio>
#include <cstdlib>
#include <string>

using namespace curvaturecycles;
using namespace curvaturecycles::testing;

namespace
{

Checker check;

/** Topology and cleanliness of one mesh against its expectations. */
void CheckTopology(const std::string& name, const PolygonSoup& soup, const std::vector<int>& genus,
  const std::vector<int>& loops)
{
  const SurfaceMesh m = BuildSurfaceMesh(soup);
  const MeshDiagnostics& d = m.Diagnostics;
  check(d.Describe().empty(),
    name + ": clean mesh (" + (d.Describe().empty() ? std::string() : d.Describe().front()) + ")");
  check(d.FlippedFaces == 0, name + ": generated consistently oriented");
  bool triangles = true;
  for (Id f = 0; f < soup.NumberOfFaces(); ++f)
  {
    triangles = triangles && soup.Offsets[f + 1] - soup.Offsets[f] == 3;
  }
  check(triangles, name + ": triangles only");
  check(m.Components.size() == genus.size(),
    name + ": " + std::to_string(m.Components.size()) + " components, expected " +
      std::to_string(genus.size()));
  for (size_t i = 0; i < m.Components.size() && i < genus.size(); ++i)
  {
    const ComponentInfo& c = m.Components[i];
    const std::string id = name + " component " + std::to_string(i);
    check(c.Valid(), id + ": valid (" + c.Problem + ")");
    check(c.Genus == genus[i],
      id + ": genus " + std::to_string(c.Genus) + ", expected " + std::to_string(genus[i]));
    check(c.BoundaryLoops == loops[i],
      id + ": " + std::to_string(c.BoundaryLoops) + " boundary loops, expected " +
        std::to_string(loops[i]));
  }
}

bool SameSoup(const PolygonSoup& a, const PolygonSoup& b)
{
  return a.Points == b.Points && a.Offsets == b.Offsets && a.Connectivity == b.Connectivity;
}

/** Reference curves: cores inside the solid (winding 1), meridians outside (winding 0). */
void CheckCurves(const GeneratedMesh& g)
{
  for (const ReferenceCurve& c : g.Curves)
  {
    const bool inside = c.Name == "core" || c.Name == "handle-core";
    const size_t n = c.Points.size() / 3;
    for (size_t i = 0; i < n; i += std::max<size_t>(1, n / 12))
    {
      const double w = WindingNumber(
        g.Soup, Eigen::Vector3d(c.Points[3 * i], c.Points[3 * i + 1], c.Points[3 * i + 2]));
      check(std::abs(w - (inside ? 1.0 : 0.0)) < 1e-6,
        g.Name + ": " + c.Name + " point " + std::to_string(i) + " winding number " +
          std::to_string(w));
    }
  }
}

void CheckCase(const MeshCase& c)
{
  const GeneratedMesh g = MakeGeneratedMesh(c);
  std::printf("%-26s %-8s faces %7d\n", c.Name.c_str(), MeshSetName(c.Set), g.Soup.NumberOfFaces());
  CheckTopology(c.Name, g.Soup, g.Genus, g.BoundaryLoops);
  check(g.Genus == c.Genus, c.Name + ": catalog genus matches the mesh's");
  const bool closed =
    std::all_of(g.BoundaryLoops.begin(), g.BoundaryLoops.end(), [](int b) { return b == 0; });
  if (closed)
  {
    check(SignedVolume(g.Soup) > 0, c.Name + ": normals point out (positive volume)");
  }
  // Relaxation must leave well-shaped triangles. CAD parts keep a few slivers where
  // creases nearly meet (as real CAD tessellations do), so their bound is lower.
  const AngleQuantiles a = MinAngleQuantiles(g.Soup);
  const bool cad = c.Name.rfind("bracket", 0) == 0 || c.Name.rfind("coupling", 0) == 0 ||
    c.Name.rfind("turbine", 0) == 0;
  check(a.Min > (cad ? 0.25 : 1.0), c.Name + ": smallest angle " + std::to_string(a.Min));
  check(a.Q05 > 25.0, c.Name + ": 5% of the triangles below 25 degrees");
  check(a.Median > 40.0, c.Name + ": median smallest angle above 40 degrees");
  if (closed)
  {
    CheckCurves(g);
  }
  const long crossings = CountSelfIntersections(g.Soup);
  check(crossings == 0, c.Name + ": embedded (" + std::to_string(crossings) + " crossing pairs)");
  // Determinism on one case of each kind (the code path is shared by all).
  const bool representative = c.Name == "pretzel2-3k-noise" || c.Name == "trefoil" ||
    c.Name == "animal" || c.Name == "multi-tuning" || c.Name == "bracket";
  if (representative)
  {
    check(SameSoup(g.Soup, MakeGeneratedMesh(c).Soup), c.Name + ": identical when made again");
  }
  if (c.Defaults.Noise > 0 && representative)
  {
    MeshRequest other;
    other.Seed = c.Defaults.Seed + 1;
    check(!SameSoup(g.Soup, MakeGeneratedMesh(c, other).Soup), c.Name + ": the seed matters");
  }
}

void CheckSubdivision()
{
  const GeneratedMesh g = MakeGeneratedMesh(*FindMeshCase("pretzel2-bounded"));
  for (double crease : { 0.0, 40.0 })
  {
    const PolygonSoup s = LoopSubdivide(g.Soup, 2, crease);
    check(s.NumberOfFaces() == 16 * g.Soup.NumberOfFaces(), "subdivision: 16x faces");
    CheckTopology("pretzel2-bounded subdivided twice", s, g.Genus, g.BoundaryLoops);
  }
}

/** Boundary loops and genus of the one component of a soup. */
void LoopsAndGenus(const PolygonSoup& soup, Id& loops, Id& genus)
{
  const SurfaceMesh m = BuildSurfaceMesh(soup);
  loops = m.Components.size() == 1 ? m.Components[0].BoundaryLoops : -1;
  genus = m.Components.size() == 1 ? m.Components[0].Genus : -1;
}

/**
 * The smooth union of the pretzels bulges up to blend / 4 beyond the tori's boxes (at the
 * top and bottom where two rings meet). The grid of make-test-mesh pretzel3-50k --faces
 * 500000 ended inside that bulge and cut 4 holes into the surface. The marching grid at a
 * spacing as fine as that one's: without the margin (as before) the surface is cut open,
 * which shows that this spacing exercises the bug; with the shape's Margin it is closed,
 * genus 3. The marching alone, not the 64 s of coarsening a 500k-face mesh.
 */
void CheckPretzelBulgeCovered()
{
  ImplicitSurface surface = Pretzel3().Surface;
  check(surface.Margin > 0, "pretzel3: the smooth union declares its margin");
  const double h = 0.02;
  Id loops = 0, genus = 0;
  LoopsAndGenus(MarchTetrahedra(surface, h), loops, genus);
  check(loops == 0 && genus == 3, "pretzel3 marched at h = 0.02: closed, genus 3",
    static_cast<double>(loops));
  surface.Margin = 0.0;
  LoopsAndGenus(MarchTetrahedra(surface, h), loops, genus);
  check(loops > 0, "pretzel3 at h = 0.02 without the margin: cut open (the former bug)",
    static_cast<double>(loops));
}

} // namespace

int main()
{
  int tested = 0;
  for (const MeshCase& c : MeshCatalog())
  {
    if (c.InUnitTest)
    {
      CheckCase(c);
      ++tested;
    }
  }
  check(tested >= 10, "at least 10 cases tested");
  CheckSubdivision();
  CheckPretzelBulgeCovered();
  std::printf("TestGeneratedMeshes: %d cases\n", tested);
  return check.Result("TestGeneratedMeshes");
}
