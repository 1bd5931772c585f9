// SPDX-License-Identifier: BSD-3-Clause
// Handle, tunnel and mixed labels (HandleTunnel.h): labels and the whole linking matrix of
// loops on tori (also with reversed faces), genus-2/3 plates, a trefoil tube and a torus
// inside a sphere against the analytic answer (linking with the core curves inside and the
// meridian circles outside); refusals of bounded and invalid components; the greedy
// handle-and-tunnel basis from a brute-force sigma(x, e) stream, with the cover search where
// the stream has no loop of a type (the trefoil's Seifert longitude).
#include "CandidateStreams.h"
#include "GeneratedMeshes.h"
#include "HandleTunnel.h"
#include "Intersection.h"
#include "LoopTestMeshes.h"
#include "MeshChecks.h"
#include "ShortestBasis.h"
#include "Surgery.h"
#include "TestChecker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace curvaturecycles;
using namespace curvaturecycles::testing;

namespace
{

struct Expected
{
  LoopType Type;
  std::vector<int> Inside, Outside; ///< lk(c, mu_k), lk(gamma_k, c)
};

Expected Oracle(const SurfaceMesh& m, const Cycle& c, const SpaceSurface& s)
{
  Expected e;
  const Polygon3 p = WalkPoints(m, c);
  bool trivialIn = true, trivialOut = true;
  for (size_t k = 0; k < s.Cores.size(); ++k)
  {
    e.Inside.push_back(CrossingLinkingNumber(p, s.Meridians[k]));
    e.Outside.push_back(CrossingLinkingNumber(s.Cores[k], p));
    trivialIn = trivialIn && e.Inside.back() == 0;
    trivialOut = trivialOut && e.Outside.back() == 0;
  }
  e.Type = trivialIn && trivialOut
    ? LoopType::Trivial
    : (trivialIn ? LoopType::Handle : (trivialOut ? LoopType::Tunnel : LoopType::Mixed));
  return e;
}

/** Labels and linking matrix of `cycles` (all on s.Component) against the analytic answer. */
void CheckAgainstOracle(Checker& check, const SurfaceMesh& m, const SpaceSurface& s,
  const std::vector<Cycle>& cycles, const LoopClassification& result, const std::string& name)
{
  std::vector<int> eps;
  for (size_t k = 0; k < s.Cores.size(); ++k)
  {
    eps.push_back(CrossingLinkingNumber(s.Cores[k], s.Meridians[k]));
    check(std::abs(eps.back()) == 1, name + ": core and meridian circle link once");
  }
  const size_t n = cycles.size();
  std::vector<Expected> expected;
  int counts[4] = { 0, 0, 0, 0 };
  for (size_t k = 0; k < n; ++k)
  {
    expected.push_back(Oracle(m, cycles[k], s));
    const LoopType got = result.Types[k];
    check(got == expected[k].Type,
      name + ": cycle " + std::to_string(k) + " is " + LoopTypeName(got) + ", analytically " +
        LoopTypeName(expected[k].Type) +
        (result.Problems[k].empty() ? "" : " (" + result.Problems[k] + ")"));
    if (static_cast<int>(expected[k].Type) >= 0)
    {
      ++counts[static_cast<int>(expected[k].Type)];
    }
  }
  int wrong = 0;
  for (size_t i = 0; i < n; ++i)
  {
    for (size_t j = 0; j < n; ++j)
    {
      int lk = 0;
      for (size_t k = 0; k < s.Cores.size(); ++k)
      {
        lk += eps[k] * expected[i].Inside[k] * expected[j].Outside[k];
      }
      wrong += result.LinkingMatrix[i * n + j] != lk;
    }
  }
  check(wrong == 0,
    name + ": linking matrix equals sum_k eps_k lk(c_i, mu_k) lk(gamma_k, c_j) (" +
      std::to_string(wrong) + " entries differ)");
  check(result.MaximumRoundingError < 1e-6,
    name + ": Gauss sums are integers (error " + std::to_string(result.MaximumRoundingError) + ")");
  std::printf(
    "  %s: %zu loops (%d handle, %d tunnel, %d mixed), %lld Gauss terms, rounding error %.2g\n",
    name.c_str(), n, counts[0], counts[1], counts[2], static_cast<long long>(result.SegmentPairs),
    result.MaximumRoundingError);
}

/** Vertex of the soup at (x, y, z), NoId if none. */
Id FindPoint(const PolygonSoup& s, double x, double y, double z)
{
  for (Id v = 0; v < s.NumberOfPoints(); ++v)
  {
    if (std::abs(s.Points[3 * v] - x) < 1e-9 && std::abs(s.Points[3 * v + 1] - y) < 1e-9 &&
      std::abs(s.Points[3 * v + 2] - z) < 1e-9)
    {
      return v;
    }
  }
  return NoId;
}

std::vector<Cycle> OnComponent(const std::vector<Cycle>& cycles, Id c)
{
  std::vector<Cycle> out;
  for (const Cycle& cy : cycles)
  {
    if (cy.Component == c)
    {
      out.push_back(cy);
    }
  }
  return out;
}

void TestTorus(Checker& check, bool reversed)
{
  SpaceSurface s = TorusWithCurves(16, 10);
  if (reversed)
  {
    s.Soup = Reversed(s.Soup);
  }
  const SurfaceMesh m = BuildSurfaceMesh(s.Soup);
  const LinkingContext ctx(m, LinkingOptions());
  check(ctx.Classifiable(0), "torus is classifiable: " + ctx.Problem(0));
  check(ctx.OutwardSign(0) == (reversed ? -1 : 1), "signed volume gives the outward side");
  std::vector<Cycle> cycles = ReferenceBasis(m);
  for (auto pq : std::vector<std::array<int, 2>>{
         { 1, 0 }, { 0, 1 }, { 1, 1 }, { 1, -1 }, { 2, 1 }, { -1, 0 }, { 0, -1 }, { 1, 2 } })
  {
    cycles.push_back(WalkThrough(m, GridLoop(16, 10, 3, 2, pq[0], pq[1])));
  }
  const LoopClassification result = ClassifyLoops(ctx, cycles);
  CheckAgainstOracle(check, m, s, cycles, result, reversed ? "torus, faces reversed" : "torus");
  // The parallel is a tunnel, the meridian a handle (the walks at indices 2 and 3).
  check(result.Types[2] == LoopType::Tunnel && result.Types[3] == LoopType::Handle,
    "torus: the parallel is a tunnel loop, the meridian a handle loop");
}

void TestPlates(Checker& check)
{
  for (int g : { 2, 3 })
  {
    for (unsigned seed : { 0u, 5u })
    {
      const SpaceSurface s = PlateWithCurves(g, true, seed);
      const SurfaceMesh m = BuildSurfaceMesh(s.Soup);
      const LinkingContext ctx(m, LinkingOptions());
      std::vector<Cycle> cycles = ReferenceBasis(m);
      for (int k = 0; k < g; ++k)
      {
        const double x0 = 2 + 3 * k;
        // Around the hole's rim (a tunnel), and around the bar below it (a handle).
        cycles.push_back(WalkThrough(m,
          { FindPoint(s.Soup, x0, 2, 0), FindPoint(s.Soup, x0 + 1, 2, 0),
            FindPoint(s.Soup, x0 + 1, 3, 0), FindPoint(s.Soup, x0, 3, 0) }));
        cycles.push_back(WalkThrough(m,
          { FindPoint(s.Soup, x0, 2, 0), FindPoint(s.Soup, x0, 1, 0.5), FindPoint(s.Soup, x0, 0, 0),
            FindPoint(s.Soup, x0, 1, -0.5) }));
      }
      const LoopClassification result = ClassifyLoops(ctx, cycles);
      CheckAgainstOracle(check, m, s, cycles, result, s.Name + " seed " + std::to_string(seed));
      const size_t b = cycles.size() - 2 * g;
      for (int k = 0; k < g; ++k)
      {
        check(result.Types[b + 2 * k] == LoopType::Tunnel &&
            result.Types[b + 2 * k + 1] == LoopType::Handle,
          s.Name + ": rim loop of hole " + std::to_string(k) +
            " is a tunnel, the bar loop a handle");
      }
    }
  }
}

void TestTrefoil(Checker& check)
{
  const int n = 180, mm = 10;
  const SpaceSurface s = TrefoilWithCurves(n, mm, 0.35);
  const SurfaceMesh m = BuildSurfaceMesh(s.Soup);
  check(m.Components.size() == 1 && m.Components[0].Genus == 1, "trefoil tube is a torus");
  const LinkingContext ctx(m, LinkingOptions());
  check(ctx.Classifiable(0), "trefoil tube is classifiable: " + ctx.Problem(0));
  std::vector<Cycle> cycles = ReferenceBasis(m);
  cycles.push_back(WalkThrough(m, GridLoop(n, mm, 7, 0, 0, 1))); // meridian
  for (int q = -7; q <= 7; ++q)
  {
    cycles.push_back(WalkThrough(m, GridLoop(n, mm, 0, 3, 1, q))); // longitudes, twisted
  }
  const LoopClassification result = ClassifyLoops(ctx, cycles);
  CheckAgainstOracle(check, m, s, cycles, result, "trefoil tube");
  check(result.Types[2] == LoopType::Handle, "trefoil: the meridian is a handle loop");
  int tunnels = 0, mixed = 0;
  for (size_t k = 3; k < cycles.size(); ++k)
  {
    tunnels += result.Types[k] == LoopType::Tunnel;
    mixed += result.Types[k] == LoopType::Mixed;
  }
  check(tunnels == 1 && mixed == 14,
    "trefoil: of 15 longitudes only the Seifert longitude is a tunnel loop, the others mixed (" +
      std::to_string(tunnels) + " tunnels)");
}

void TestTorusInSphere(Checker& check)
{
  SpaceSurface s = TorusWithCurves(16, 10);
  s.Soup = Concatenate({ s.Soup, UvSphere(4.0) });
  const SurfaceMesh m = BuildSurfaceMesh(s.Soup);
  check(m.Components.size() == 2 && m.Components[0].Genus == 1 && m.Components[1].Genus == 0,
    "torus inside a sphere: two components");
  const LinkingContext ctx(m, LinkingOptions());
  check(ctx.Classifiable(0) && ctx.Classifiable(1), "both components classifiable");
  std::vector<Cycle> cycles = OnComponent(ReferenceBasis(m), 0);
  cycles.push_back(WalkThrough(m, GridLoop(16, 10, 3, 2, 1, 0)));
  cycles.push_back(WalkThrough(m, GridLoop(16, 10, 3, 2, 0, 1)));
  const LoopClassification result = ClassifyLoops(ctx, cycles);
  CheckAgainstOracle(check, m, s, cycles, result, "torus inside a sphere");
  // A loop on the sphere is trivial.
  const Id base = 16 * 10;
  const LoopClassification sphere = ClassifyLoops(
    ctx, { WalkThrough(m, { base + 1 + 16, base + 1 + 17, base + 1 + 1, base + 1 }) });
  check(sphere.Types[0] == LoopType::Trivial, "a loop on the sphere is trivial");
}

void TestRefusals(Checker& check)
{
  // Bounded torus.
  {
    const SurfaceMesh m = BuildSurfaceMesh(DropFaces(Torus(16, 10, true), { 5 }));
    const LinkingContext ctx(m, LinkingOptions());
    const LoopClassification r =
      ClassifyLoops(ctx, { WalkThrough(m, GridLoop(16, 10, 8, 2, 0, 1)) });
    check(
      r.Types[0] == LoopType::Unclassified && r.Problems[0].find("boundary") != std::string::npos,
      "bounded torus: no label, the message names the boundary: " + r.Problems[0]);
  }
  // Invalid component.
  {
    const SurfaceMesh m = BuildSurfaceMesh(KleinBottle());
    const LinkingContext ctx(m, LinkingOptions());
    check(!ctx.Classifiable(0) && ctx.Problem(0).find("not a valid") != std::string::npos,
      "Klein bottle refused: " + ctx.Problem(0));
  }
}

void TestBasis(
  Checker& check, const SpaceSurface& s, const std::string& name, bool needsCover = false)
{
  const SurfaceMesh m = BuildSurfaceMesh(s.Soup);
  const LinkingContext ctx(m, LinkingOptions());
  const ReferenceLinking reference = ComputeReferenceLinking(ctx, s.Component, ReferenceBasis(m));
  check(reference.Valid, name + ": reference basis linked (" + reference.Problem + ")");
  BruteForceCandidates candidates(m, s.Component);
  const HandleTunnelBasis basis = ComputeHandleTunnelBasis(reference, candidates.Stream());
  const Id g = m.Components[s.Component].Genus;
  check(basis.Complete && static_cast<Id>(basis.Loops.size()) == 2 * g && basis.Handles == g &&
      basis.Tunnels == g,
    name + ": handle-and-tunnel basis complete (" + basis.Problem + ")");
  // Independent checks: full rank of the mod-2 intersection matrix, and the types by the
  // analytic oracle.
  const Id n = static_cast<Id>(basis.Loops.size());
  check(RankMod2(IntersectionMatrix(m, basis.Loops), n) == n, name + ": basis loops independent");
  int agree = 0;
  double length = 0.0;
  for (Id k = 0; k < n; ++k)
  {
    agree += Oracle(m, basis.Loops[k], s).Type == basis.Types[k];
    length += basis.Loops[k].Length;
  }
  check(agree == n, name + ": every basis loop has the type the analytic oracle gives");
  check(
    !needsCover || basis.CoverLoops > 0, name + ": the cover search supplied the missing loops");
  std::printf("  %s basis: %lld loops, total length %.3f, %lld candidates read, %lld mixed, "
              "%lld from the cover\n",
    name.c_str(), static_cast<long long>(n), length, static_cast<long long>(basis.CandidatesRead),
    static_cast<long long>(basis.CandidatesMixed), static_cast<long long>(basis.CoverLoops));
  if (needsCover)
  {
    // The stream alone must fall short: this is the case the cover search is for.
    BruteForceCandidates again(m, s.Component);
    HandleTunnelBasisOptions plain;
    plain.SearchCover = false;
    const HandleTunnelBasis alone = ComputeHandleTunnelBasis(reference, again.Stream(), plain);
    check(!alone.Complete && !alone.Problem.empty(),
      name + ": the sigma(x, e) stream alone has no tunnel loop: " + alone.Problem);
  }
}

Polygon3 ToPolygon(const std::vector<double>& flat)
{
  Polygon3 p;
  for (size_t i = 0; i + 2 < flat.size(); i += 3)
  {
    p.emplace_back(flat[i], flat[i + 1], flat[i + 2]);
  }
  return p;
}

const ReferenceCurve* Curve(const GeneratedMesh& g, const std::string& name, int which = 0)
{
  for (const ReferenceCurve& c : g.Curves)
  {
    if (c.Name == name && which-- == 0)
    {
      return &c;
    }
  }
  return nullptr;
}

/**
 * The generated shapes of Testing/Meshes with analytic curves: the knot tubes' own core and
 * meridian; for the pretzels, the tori's core circles and meridian circles on their outer
 * sides (the shapes' parameters, SmoothShapes.cxx); for the torus with tiny features, the
 * given arch core, arch meridian and hole axis, plus the big core (radius 1.25, passing the
 * hole on its inner side), a circle around the hole inside the tube, a big meridian.
 */
std::vector<SpaceSurface> GeneratedSpaceSurfaces()
{
  std::vector<SpaceSurface> out;
  const auto make = [](const char* name) { return MakeGeneratedMesh(*FindMeshCase(name)); };
  {
    const GeneratedMesh g = make("trefoil");
    out.push_back({ "generated trefoil", g.Soup, { ToPolygon(Curve(g, "core")->Points) },
      { ToPolygon(Curve(g, "meridian")->Points) }, 0 });
  }
  const auto pretzel = [&](const char* name, const std::vector<Vec3>& centres)
  {
    SpaceSurface s{ std::string("generated ") + name, make(name).Soup, {}, {}, 0 };
    for (size_t k = 0; k < centres.size(); ++k)
    {
      const Vec3& c = centres[k];
      s.Cores.push_back(Circle(c, Vec3::UnitX(), Vec3::UnitY(), 1.0));
      // Meridian where the ring is farthest from the others: the outer end for the end
      // rings, the top for a middle one.
      const bool middle = k > 0 && k + 1 < centres.size();
      const Vec3 dir = middle ? Vec3::UnitY() : Vec3(k == 0 ? -1.0 : 1.0, 0.0, 0.0);
      const Vec3 along = middle ? Vec3::UnitY() : Vec3::UnitX();
      s.Meridians.push_back(Circle(c + dir, along, Vec3::UnitZ(), 0.8));
    }
    out.push_back(s);
  };
  pretzel("pretzel2-3k", { Vec3(-1.05, 0, 0), Vec3(1.05, 0, 0) });
  pretzel("pretzel3-3k", { Vec3(-2.1, 0, 0), Vec3(0, 0, 0), Vec3(2.1, 0, 0) });
  {
    const GeneratedMesh g = make("torus-tiny-features");
    SpaceSurface s{ "generated torus-tiny-features", g.Soup, {}, {}, 0 };
    s.Cores = { Circle(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 1.25),
      ToPolygon(Curve(g, "handle-core")->Points),
      Circle(Vec3(-1.5, 0, 0), Vec3::UnitX(), Vec3::UnitY(), 0.3) };
    s.Meridians = { Circle(Vec3(0, 1.5, 0), Vec3::UnitY(), Vec3::UnitZ(), 0.9),
      ToPolygon(Curve(g, "handle-meridian")->Points), ToPolygon(Curve(g, "tunnel-axis")->Points) };
    out.push_back(s);
  }
  {
    // The mug: its handle's centre line closed through the wall, a circle around the
    // handle outside.
    const GeneratedMesh g = make("mug");
    out.push_back({ "generated mug", g.Soup, { ToPolygon(Curve(g, "core")->Points) },
      { ToPolygon(Curve(g, "meridian")->Points) }, 0 });
  }
  {
    // The torus cavity is component 1 (the sphere first); its inside is the cavity.
    const GeneratedMesh g = make("torus-in-sphere");
    out.push_back({ "generated torus-in-sphere", g.Soup,
      { Circle(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 1.8) },
      { Circle(Vec3(0, 1.8, 0), Vec3::UnitY(), Vec3::UnitZ(), 1.0) }, 1 });
  }
  return out;
}

/** Cores inside, meridians outside (winding numbers of the component's own soup). */
bool CurvesOnTheirSides(const SurfaceMesh& m, const SpaceSurface& s)
{
  PolygonSoup own;
  own.Points = s.Soup.Points;
  for (Id f = 0; f < m.NumberOfRealFaces; ++f)
  {
    if (m.FaceComponent[f] == s.Component)
    {
      own.AddFace(std::vector<Id>(
        m.FaceVertices.begin() + m.FaceOffsets[f], m.FaceVertices.begin() + m.FaceOffsets[f + 1]));
    }
  }
  for (size_t k = 0; k < s.Cores.size(); ++k)
  {
    for (size_t i = 0; i < s.Cores[k].size(); i += 7)
    {
      if (std::abs(std::abs(WindingNumber(own, s.Cores[k][i])) - 1.0) > 0.1)
      {
        return false;
      }
    }
    for (size_t i = 0; i < s.Meridians[k].size(); i += 7)
    {
      if (std::abs(WindingNumber(own, s.Meridians[k][i])) > 0.1)
      {
        return false;
      }
    }
  }
  return true;
}

/** A generated shape of Testing/Meshes as the tests classify it: the mesh case generated,
 * its surface mesh, and the linking context on it (which refers to the mesh: not copied). */
struct GeneratedLinking
{
  explicit GeneratedLinking(const std::string& name)
    : Generated(MakeGeneratedMesh(*FindMeshCase(name)))
    , Mesh(BuildSurfaceMesh(Generated.Soup))
    , Context(Mesh, LinkingOptions())
  {
  }
  GeneratedLinking(const GeneratedLinking&) = delete;
  GeneratedLinking& operator=(const GeneratedLinking&) = delete;

  const GeneratedMesh Generated;
  const SurfaceMesh Mesh;
  const LinkingContext Context;
};

void TestGeneratedShapes(Checker& check)
{
  for (const SpaceSurface& s : GeneratedSpaceSurfaces())
  {
    const SurfaceMesh m = BuildSurfaceMesh(s.Soup);
    check(CurvesOnTheirSides(m, s), s.Name + ": analytic cores inside, meridians outside");
    const LinkingContext ctx(m, LinkingOptions());
    check(ctx.Classifiable(s.Component), s.Name + " is classifiable: " + ctx.Problem(s.Component));
    // The reference basis, the shortest basis and the handle-and-tunnel basis built from it.
    std::vector<Cycle> cycles = OnComponent(ReferenceBasis(m), s.Component);
    const ShortestBasisResult shortest = ComputeShortestBasis(m, {}, ShortestBasisOptions());
    const std::vector<Cycle> mine = OnComponent(shortest.Cycles, s.Component);
    cycles.insert(cycles.end(), mine.begin(), mine.end());
    const ReferenceLinking ref = ComputeReferenceLinking(ctx, s.Component, ReferenceBasis(m));
    const HandleTunnelBasis basis = ComputeHandleTunnelBasis(ref, testing::StreamOf(mine));
    check(basis.Complete,
      s.Name + ": handle-and-tunnel basis from the shortest basis (" + basis.Problem + ")");
    cycles.insert(cycles.end(), basis.Loops.begin(), basis.Loops.end());
    const LoopClassification result = ClassifyLoops(ctx, cycles);
    CheckAgainstOracle(check, m, s, cycles, result, s.Name);
    std::printf("  %s: basis of %zu loops, %lld from the cover\n", s.Name.c_str(),
      basis.Loops.size(), static_cast<long long>(basis.CoverLoops));
  }
  // Two linked trefoil tubes: each component's labels come from its own core and meridian.
  const GeneratedLinking trefoils("two-trefoils");
  const auto& [g, m, ctx] = trefoils;
  const std::vector<Cycle> reference = ReferenceBasis(m);
  for (int k = 0; k < 2; ++k)
  {
    const Polygon3 core = ToPolygon(Curve(g, "core", k)->Points);
    // The component of the tube around this core: that of the point nearest to it (the
    // tubes are linked, so linking numbers cannot tell).
    Id c = NoId;
    double best = 1e300;
    for (Id v = 0; v < m.NumberOfPoints; ++v)
    {
      const double d = (PointOf(m, v) - core[0]).norm();
      if (m.VertexComponent[v] != NoId && d < best)
      {
        best = d;
        c = m.VertexComponent[v];
      }
    }
    {
      const std::vector<Cycle> cycles = OnComponent(reference, c);
      const SpaceSurface s{ "two trefoils, tube " + std::to_string(c), g.Soup, { core },
        { ToPolygon(Curve(g, "meridian", k)->Points) }, c };
      CheckAgainstOracle(check, m, s, cycles, ClassifyLoops(ctx, cycles), s.Name);
    }
  }
}

/**
 * The mug's two loops (ComputeHandleTunnelLoops, what vtkHandleTunnelLoops computes): the
 * handle loop goes around the handle's cross-section (close to the handle's centre circle,
 * about 2 pi 0.14 long, links the core, not the meridian), the tunnel loop through the hole
 * between handle and cup (links the meridian circle around the handle, not the core).
 */
void TestMug(Checker& check)
{
  const GeneratedLinking mug("mug");
  const auto& [g, m, ctx] = mug;
  const HandleTunnelLoopsResult loops = ComputeHandleTunnelLoops(ctx);
  const Polygon3 core = ToPolygon(Curve(g, "core")->Points);
  const Polygon3 meridian = ToPolygon(Curve(g, "meridian")->Points);
  check(loops.Loops.size() == 2 && loops.Types.size() == 2 && loops.Problems.empty(),
    "mug: two loops (" + (loops.Problems.empty() ? std::string() : loops.Problems[0]) + ")");
  int handles = 0, tunnels = 0;
  for (size_t k = 0; k < loops.Loops.size() && k < loops.Types.size(); ++k)
  {
    const Polygon3 walk = WalkPoints(m, loops.Loops[k]);
    const int withCore = CrossingLinkingNumber(core, walk);
    const int withMeridian = CrossingLinkingNumber(walk, meridian);
    double length = 0.0, farthest = 0.0;
    for (size_t i = 0; i < walk.size(); ++i)
    {
      length += (walk[(i + 1) % walk.size()] - walk[i]).norm();
      // Distance from the handle's centre circle (radius 0.6 around (1, 0, 1), plane xz).
      const Vec3 q = walk[i] - Vec3(1.0, 0.0, 1.0);
      const double ring = std::hypot(q.x(), q.z()) - 0.6;
      farthest = std::max(farthest, std::hypot(ring, q.y()));
    }
    if (loops.Types[k] == LoopType::Handle)
    {
      ++handles;
      check(std::abs(withCore) == 1 && withMeridian == 0,
        "mug: the handle loop links the handle's core once and not the meridian (" +
          std::to_string(withCore) + ", " + std::to_string(withMeridian) + ")");
      check(farthest < 0.25 && length < 1.2,
        "mug: the handle loop goes around the handle's cross-section (" + std::to_string(farthest) +
          " from its centre line, length " + std::to_string(length) + ")");
    }
    else if (loops.Types[k] == LoopType::Tunnel)
    {
      ++tunnels;
      check(withCore == 0 && std::abs(withMeridian) == 1,
        "mug: the tunnel loop passes through the hole: it links the meridian once, not the "
        "core (" +
          std::to_string(withCore) + ", " + std::to_string(withMeridian) + ")");
    }
  }
  check(handles == 1 && tunnels == 1, "mug: one handle loop and one tunnel loop");
}

/**
 * The cochain index of ComputeReferenceLinking on a shuffled mesh of three components
 * (a torus of triangles, one of quads inside it, a sphere around both): per reference cycle,
 * the entries ForEachCochainEntry visits are its LeftPushOff cochain, visited by (cycle,
 * value) on each edge; IntersectionsWith(c)[j] = SignedIntersection(r_j, c) for every
 * reference and tree-cotree cycle c of the component.
 */
void TestCochainIndex(Checker& check)
{
  const SurfaceMesh m = BuildSurfaceMesh(Shuffle(
    Concatenate({ Torus(60, 24, true), Torus(40, 16, false, 2.0, 0.5), UvSphere(4.0, 16, 20) }), 3,
    false));
  const LinkingContext ctx(m, LinkingOptions());
  const std::vector<Cycle> reference = ReferenceBasis(m);
  const CycleSet other = ComputeFundamentalCycles(m, {}, FundamentalCycleOptions());
  int components = 0, wrong = 0;
  for (Id c = 0; c < static_cast<Id>(m.Components.size()); ++c)
  {
    if (m.Components[c].Genus <= 0)
    {
      continue;
    }
    const ReferenceLinking ref = ComputeReferenceLinking(ctx, c, reference);
    check(ref.Valid, "cochain test: component linked (" + ref.Problem + ")");
    ++components;
    std::vector<std::vector<std::pair<Id, int>>> seen(ref.Cycles.size());
    for (Id e = 0; e < m.NumberOfEdges(); ++e)
    {
      std::pair<Id, int> last{ -1, 0 };
      ref.ForEachCochainEntry(e,
        [&](Id j, int value)
        {
          wrong += std::make_pair(j, value) < last;
          last = { j, value };
          seen[j].push_back({ e, value });
        });
    }
    for (size_t j = 0; j < ref.Cycles.size(); ++j)
    {
      const PushOffCochain cochain = LeftPushOff(m, ref.Cycles[j]);
      std::vector<std::pair<Id, int>> expected;
      for (size_t k = 0; k < cochain.Edges.size(); ++k)
      {
        expected.push_back({ cochain.Edges[k], cochain.Values[k] });
      }
      std::sort(expected.begin(), expected.end());
      std::sort(seen[j].begin(), seen[j].end());
      wrong += expected != seen[j];
    }
    std::vector<const Cycle*> cycles;
    for (const Cycle& cy : ref.Cycles)
    {
      cycles.push_back(&cy);
    }
    for (const Cycle& cy : other.Cycles)
    {
      if (!cy.IsBoundaryLoop && m.VertexComponent[cy.Vertices[0]] == c)
      {
        cycles.push_back(&cy);
      }
    }
    for (const Cycle* cy : cycles)
    {
      const std::vector<std::int64_t> w = ref.IntersectionsWith(*cy);
      for (size_t j = 0; j < ref.Cycles.size(); ++j)
      {
        wrong += w[j] != SignedIntersection(m, ref.Cycles[j], *cy);
      }
    }
  }
  check(components == 2 && wrong == 0,
    "cochain index: each reference cycle's LeftPushOff, in (cycle, value) order per edge, and "
    "IntersectionsWith = SignedIntersection (" +
      std::to_string(wrong) + " wrong)");
}

/**
 * ClassifyLoops on a shuffled mesh of a triangle torus, a quad torus inside it and a bounded
 * torus around both, with tree-cotree cycles (not the reference ones) and two reference
 * cycles: on the closed tori every cycle labelled, by the same label as alone on its
 * component, the reference cycles in their slots; on the bounded one refused; nothing for
 * no cycles.
 */
void TestClassifyMixed(Checker& check)
{
  const SurfaceMesh m =
    BuildSurfaceMesh(Shuffle(Concatenate({ Torus(24, 12, true), Torus(12, 8, false, 2.0, 0.5),
                               DropFaces(Torus(16, 10, true, 6.0, 0.7), { 5 }) }),
      9, false));
  const LinkingContext ctx(m, LinkingOptions());
  const std::vector<Cycle> reference = ReferenceBasis(m);
  std::vector<Cycle> cycles;
  for (Cycle& c : ComputeFundamentalCycles(m, {}, FundamentalCycleOptions()).Cycles)
  {
    if (!c.IsBoundaryLoop)
    {
      cycles.push_back(std::move(c));
    }
  }
  cycles.push_back(reference[0]);
  cycles.push_back(reference[1]);
  const LoopClassification all = ClassifyLoops(ctx, cycles, reference);
  int wrong = 0, refused = 0;
  for (size_t k = 0; k < cycles.size(); ++k)
  {
    const Id c = m.VertexComponent[cycles[k].Vertices[0]];
    if (m.Components[c].BoundaryLoops > 0)
    {
      refused += all.Types[k] == LoopType::Unclassified && !all.Problems[k].empty();
      continue;
    }
    const LoopClassification alone = ClassifyLoops(ctx, { cycles[k] }, reference);
    wrong += all.Types[k] == LoopType::Unclassified || all.Types[k] != alone.Types[0] ||
      all.LinkingMatrix[k * cycles.size() + k] != alone.LinkingMatrix[0];
  }
  check(m.Components.size() == 3 && refused > 0 && wrong == 0,
    "mixed mesh: cycles on the closed tori labelled as alone, on the bounded one refused (" +
      std::to_string(wrong) + " wrong)");
  const LoopClassification none = ClassifyLoops(ctx, {}, reference);
  check(none.Types.empty() && none.LinkingMatrix.empty() && none.ComponentProblems.size() == 3 &&
      std::all_of(none.ComponentProblems.begin(), none.ComponentProblems.end(),
        [](const std::string& p) { return p.empty(); }),
    "ClassifyLoops of no cycles: nothing labelled, no component refused");
}

} // namespace

int main()
{
  Checker check;
  TestTorus(check, false);
  TestTorus(check, true);
  TestPlates(check);
  TestTrefoil(check);
  TestTorusInSphere(check);
  TestRefusals(check);
  TestCochainIndex(check);
  TestClassifyMixed(check);
  TestBasis(check, TorusWithCurves(16, 10), "torus");
  TestBasis(check, PlateWithCurves(2), "genus-2 plate");
  TestBasis(check, PlateWithCurves(3, true, 4), "genus-3 plate");
  TestBasis(check, TrefoilWithCurves(90, 8, 0.35), "trefoil tube", true);
  TestGeneratedShapes(check);
  TestMug(check);
  return check.Result("TestHandleTunnel");
}
