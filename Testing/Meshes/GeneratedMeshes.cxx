// SPDX-License-Identifier: BSD-3-Clause
#include "GeneratedMeshes.h"

#include "LoopSubdivision.h"
#include "ShapeLibrary.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

namespace curvaturecycles
{
namespace testing
{
namespace
{

const double Pi = std::acos(-1.0);

GeneratedMesh Polygonized(const ImplicitShape& shape, const MeshRequest& r)
{
  PolygonizeOptions o;
  o.TargetFaces = r.Faces;
  o.Noise = r.Noise;
  o.Seed = static_cast<unsigned>(r.Seed);
  o.CreaseAngle = shape.CreaseAngle;
  GeneratedMesh m;
  m.Soup = Polygonize(shape.Surface, o, &m.Report);
  m.Genus = shape.Genus;
  m.BoundaryLoops.assign(shape.Genus.size(), 0);
  m.Curves = shape.Curves;
  m.TubeRadius = shape.TubeRadius;
  m.MarkedPoints = shape.MarkedPoints;
  return m;
}

} // namespace

// ---------------------------------------------------------------------------------------

std::vector<double> TorusKnotCurve(int p, int q, double R, double r, double phase, int samples)
{
  std::vector<double> c;
  c.reserve(3 * samples);
  for (int i = 0; i < samples; ++i)
  {
    const double t = 2 * Pi * i / samples;
    const double rho = R + r * std::cos(q * t);
    c.insert(c.end(),
      { rho * std::cos(p * t + phase), rho * std::sin(p * t + phase), r * std::sin(q * t) });
  }
  return c;
}

PolygonSoup ConcatenateSoups(const std::vector<PolygonSoup>& parts)
{
  PolygonSoup out;
  for (const PolygonSoup& p : parts)
  {
    const Id shift = out.NumberOfPoints();
    out.Points.insert(out.Points.end(), p.Points.begin(), p.Points.end());
    for (Id c : p.Connectivity)
    {
      out.Connectivity.push_back(c + shift);
    }
    const Id base = out.Offsets.back();
    for (Id f = 1; f <= p.NumberOfFaces(); ++f)
    {
      out.Offsets.push_back(base + p.Offsets[f]);
    }
  }
  return out;
}

PolygonSoup ClipByPlane(const PolygonSoup& soup, const Point3& n, double d)
{
  const Id nv = soup.NumberOfPoints();
  std::vector<unsigned char> keep(soup.NumberOfFaces(), 1);
  for (Id f = 0; f < soup.NumberOfFaces(); ++f)
  {
    for (Id c = soup.Offsets[f]; c < soup.Offsets[f + 1]; ++c)
    {
      const Id v = soup.Connectivity[c];
      const Point3 p(soup.Points[3 * v], soup.Points[3 * v + 1], soup.Points[3 * v + 2]);
      keep[f] = keep[f] && n.dot(p) <= d;
    }
  }
  // A vertex where kept faces meet in two or more fans (more than two boundary edges) is
  // pinched: drop its faces and look again, until no vertex is pinched.
  for (int round = 0; round < 100; ++round)
  {
    std::vector<std::array<Id, 3>> sides; // (min, max, 1 if kept) per face side
    for (Id f = 0; f < soup.NumberOfFaces(); ++f)
    {
      if (!keep[f])
      {
        continue;
      }
      const Id k = soup.Offsets[f + 1] - soup.Offsets[f];
      for (Id i = 0; i < k; ++i)
      {
        const Id a = soup.Connectivity[soup.Offsets[f] + i];
        const Id b = soup.Connectivity[soup.Offsets[f] + (i + 1) % k];
        sides.push_back({ std::min(a, b), std::max(a, b), f });
      }
    }
    std::sort(sides.begin(), sides.end());
    std::vector<int> boundaryEdges(nv, 0);
    for (size_t i = 0; i < sides.size(); ++i)
    {
      const bool pairedBefore =
        i > 0 && sides[i - 1][0] == sides[i][0] && sides[i - 1][1] == sides[i][1];
      const bool pairedAfter =
        i + 1 < sides.size() && sides[i + 1][0] == sides[i][0] && sides[i + 1][1] == sides[i][1];
      if (!pairedBefore && !pairedAfter)
      {
        ++boundaryEdges[sides[i][0]];
        ++boundaryEdges[sides[i][1]];
      }
    }
    bool changed = false;
    for (Id f = 0; f < soup.NumberOfFaces(); ++f)
    {
      for (Id c = soup.Offsets[f]; keep[f] && c < soup.Offsets[f + 1]; ++c)
      {
        if (boundaryEdges[soup.Connectivity[c]] > 2)
        {
          keep[f] = 0;
          changed = true;
        }
      }
    }
    if (!changed)
    {
      break;
    }
  }
  PolygonSoup out;
  std::vector<Id> newId(nv, NoId);
  for (Id f = 0; f < soup.NumberOfFaces(); ++f)
  {
    if (!keep[f])
    {
      continue;
    }
    std::vector<Id> ids;
    for (Id c = soup.Offsets[f]; c < soup.Offsets[f + 1]; ++c)
    {
      const Id v = soup.Connectivity[c];
      if (newId[v] == NoId)
      {
        newId[v] = out.AddPoint(soup.Points[3 * v], soup.Points[3 * v + 1], soup.Points[3 * v + 2]);
      }
      ids.push_back(newId[v]);
    }
    out.AddFace(ids);
  }
  return out;
}

namespace
{

MeshCase Case(const std::string& name, MeshSet set, const std::string& description, Id faces,
  double noise, unsigned seed, std::function<ImplicitShape()> shape)
{
  MeshCase c;
  c.Name = name;
  c.Set = set;
  c.Description = description;
  c.Defaults.Faces = faces;
  c.Defaults.Noise = noise;
  c.Defaults.Seed = seed;
  c.Defaults.Subdivide = 0;
  c.Genus = shape().Genus;
  c.InUnitTest = true;
  c.Make = [shape](const MeshRequest& r) { return Polygonized(shape(), r); };
  return c;
}

/** A case made from another by clipping it with a plane. */
MeshCase Clipped(const MeshCase& base, const std::string& name, const Point3& n, double d,
  std::vector<int> genus, std::vector<int> loops)
{
  MeshCase c = base;
  c.Name = name;
  c.Description = base.Description + ", clipped by a plane";
  c.Genus = genus;
  auto make = base.Make;
  c.Make = [make, n, d, genus, loops](const MeshRequest& r)
  {
    GeneratedMesh m = make(r);
    m.Soup = ClipByPlane(m.Soup, n, d);
    m.Genus = genus;
    m.BoundaryLoops = loops;
    return m;
  };
  return c;
}

const MeshCase& Named(const std::vector<MeshCase>& cases, const std::string& name)
{
  return *std::find_if(
    cases.begin(), cases.end(), [&](const MeshCase& m) { return m.Name == name; });
}

/** Moves a mesh and its reference curves by d. */
void Translate(GeneratedMesh& m, const Point3& d)
{
  for (size_t i = 0; i < m.Soup.Points.size(); ++i)
  {
    m.Soup.Points[i] += d[i % 3];
  }
  for (ReferenceCurve& c : m.Curves)
  {
    for (size_t i = 0; i < c.Points.size(); ++i)
    {
      c.Points[i] += d[i % 3];
    }
  }
  for (size_t i = 0; i < m.MarkedPoints.size(); ++i)
  {
    m.MarkedPoints[i] += d[i % 3];
  }
}

/** Several cases side by side along x (1 apart, so the mesh stays embedded), one
 * component (or more) each, in order; parts keep their own resolution and take the noise
 * and seed of the request. */
MeshCase Multi(const std::vector<MeshCase>& cases, const std::string& name, MeshSet set,
  const std::vector<std::string>& parts)
{
  std::vector<MeshCase> members;
  MeshCase c;
  c.Name = name;
  c.Set = set;
  c.Description = "multi-component:";
  for (const std::string& p : parts)
  {
    members.push_back(Named(cases, p));
    c.Description += " " + p;
    c.Genus.insert(c.Genus.end(), members.back().Genus.begin(), members.back().Genus.end());
  }
  c.Defaults.Faces = 0;
  c.Defaults.Noise = 0;
  c.Defaults.Seed = members.front().Defaults.Seed;
  c.Defaults.Subdivide = 0;
  c.Make = [members](const MeshRequest& r)
  {
    GeneratedMesh out;
    std::vector<PolygonSoup> soups;
    double nextX = 0;
    for (const MeshCase& m : members)
    {
      MeshRequest pr;
      pr.Noise = r.Noise;
      pr.Seed = r.Seed;
      GeneratedMesh g = MakeGeneratedMesh(m, pr);
      double lo = 1e300, hi = -1e300;
      for (size_t i = 0; i < g.Soup.Points.size(); i += 3)
      {
        lo = std::min(lo, g.Soup.Points[i]);
        hi = std::max(hi, g.Soup.Points[i]);
      }
      const double shift = soups.empty() ? 0.0 : nextX - lo;
      Translate(g, Point3(shift, 0, 0));
      nextX = hi + shift + 1.0;
      soups.push_back(std::move(g.Soup));
      out.Genus.insert(out.Genus.end(), g.Genus.begin(), g.Genus.end());
      out.BoundaryLoops.insert(
        out.BoundaryLoops.end(), g.BoundaryLoops.begin(), g.BoundaryLoops.end());
      out.Curves.insert(out.Curves.end(), g.Curves.begin(), g.Curves.end());
      out.Report = g.Report;
    }
    out.Soup = ConcatenateSoups(soups);
    return out;
  };
  return c;
}

/** The generated pretzels: 3 resolutions, with and without 10% noise. */
void AddPretzels(std::vector<MeshCase>& cases, const std::string& name, MeshSet set,
  const std::string& description, const std::vector<Id>& faces, unsigned seed,
  std::function<ImplicitShape()> shape)
{
  for (Id f : faces)
  {
    const std::string res = std::to_string(f / 1000) + "k";
    cases.push_back(Case(name + "-" + res, set, description, f, 0.0, seed, shape));
    cases.push_back(Case(
      name + "-" + res + "-noise", set, description + ", 10% normal noise", f, 0.1, seed, shape));
  }
}

std::vector<MeshCase> BuildCatalog()
{
  std::vector<MeshCase> c;
  const MeshSet T = MeshSet::Tuning, H = MeshSet::HeldOut;
  // Tuning set.
  AddPretzels(c, "pretzel2", T, "genus-2 pretzel (two smoothly united tori)",
    { 3000, 12000, 50000 }, 1, Pretzel2);
  AddPretzels(
    c, "pretzel3", T, "genus-3 pretzel (three tori in a row)", { 3000, 12000, 50000 }, 1, Pretzel3);
  c.push_back(
    Case("trefoil", T, "trefoil-knot tube, core curve and meridian given", 6000, 0.0, 1, Trefoil));
  c.push_back(Case("torus-bumps", T, "torus with 8 Gaussian bumps", 8000, 0.0, 1, TorusBumps));
  c.push_back(Case("ellipsoid", T, "ellipsoid, axes 2, 1.4, 1; its 4 umbilics marked", 5000, 0.0, 1,
    [] { return Ellipsoid(2.0, 1.4, 1.0); }));
  const MeshCase pretzel2 = c.front();
  c.push_back(Clipped(pretzel2, "pretzel2-bounded", Point3(1, 0, 0), 1.6, { 1 }, { 2 }));
  c.push_back(Clipped(Named(c, "trefoil"), "trefoil-bounded", Point3(1, 0, 0), 2.6, { 0 }, { 2 }));
  c.push_back(
    Case("animal", T, "organic genus-1 animal (blobby loop with a head)", 3300, 0.0, 1, Animal));
  c.push_back(Clipped(Named(c, "animal"), "animal-bounded", Point3(0, 1, 0), 0.9, { 1 }, { 1 }));
  c.push_back(Case("torus-tiny-features", T,
    "large torus with a tiny handle (arch) and a tiny tunnel (drilled hole)", 30000, 0.0, 1,
    TorusTinyFeatures));
  c.push_back(Case("torus-small-features", T,
    "large torus with two small handles and two small tunnels of different sizes", 30000, 0.0, 1,
    TorusSmallFeatures));
  c.push_back(Case("mug", T,
    "mug (cup with a handle, genus 1), handle core and meridian given: loops, not tuned on", 6000,
    0.0, 1, Mug));
  c.push_back(Case("torus-in-sphere", T, "torus cavity inside a sphere (two nested components)",
    10000, 0.0, 1, TorusInSphere));
  // CAD parts keep their creases and corners through the coarsening and land 8-20% above
  // the request: these requests give about 7.6k, 3.7k and 18k faces (issue 11's models).
  c.push_back(Case("bracket", T, "CAD bracket, 4 holes, sharp edges", 7000, 0.0, 1, Bracket));
  c.push_back(Clipped(Named(c, "bracket"), "bracket-bounded", Point3(0, 0, 1), 1.6, { 4 }, { 1 }));
  MeshCase big = Named(c, "bracket");
  big.Name = "bracket-486k";
  big.Description = "CAD bracket Loop-subdivided 3 times (creases kept): the issue 16 benchmark";
  big.Defaults.Subdivide = 3;
  big.InUnitTest = false;
  c.push_back(big);
  c.push_back(
    Case("coupling", T, "CAD coupling flange, bore and 8 bolt holes", 3300, 0.0, 1, Coupling));
  c.push_back(Multi(c, "multi-tuning", T, { "pretzel3-3k", "torus-bumps", "pretzel2-bounded" }));
  // Held-out set.
  AddPretzels(c, "pretzel2-uneven", H, "genus-2 pretzel with rings of different sizes",
    { 6000, 25000 }, 7, Pretzel2Uneven);
  AddPretzels(
    c, "pretzel3-bent", H, "genus-3 pretzel along a bent chain", { 6000, 25000 }, 7, Pretzel3Bent);
  c.push_back(Case("two-trefoils", H, "two linked trefoil-knot tubes", 9000, 0.0, 7, TwoTrefoils));
  const MeshCase bent = Named(c, "pretzel3-bent-6k");
  const Point3 out(std::cos(Pi / 3), std::sin(Pi / 3), 0);
  const Point3 third(2.1 + 2.1 * std::cos(Pi / 3), 2.1 * std::sin(Pi / 3), 0);
  c.push_back(Clipped(bent, "pretzel3-bent-bounded", out, out.dot(third) + 0.6, { 2 }, { 2 }));
  c.push_back(Case("eight", H, "organic genus-2 eight (blobby figure-eight)", 6000, 0.0, 7, Eight));
  c.push_back(Clipped(Named(c, "eight"), "eight-bounded", Point3(1, 0, 0), 1.5, { 1 }, { 2 }));
  c.push_back(
    Case("elephant", H, "organic genus-1 elephant (trunk reaching a leg)", 8000, 0.0, 7, Elephant));
  c.push_back(Case("turbine", H, "CAD turbine wheel, rim, hub, bore and 10 tilted blades", 15000,
    0.0, 7, Turbine));
  c.push_back(Clipped(Named(c, "turbine"), "turbine-bounded", Point3(0, 0, 1), 0.3, { 10 }, { 2 }));
  c.push_back(Multi(c, "multi-heldout", H, { "eight", "pretzel3-bent-bounded" }));
  return c;
}

} // namespace

const std::vector<MeshCase>& MeshCatalog()
{
  static const std::vector<MeshCase> catalog = BuildCatalog();
  return catalog;
}

const MeshCase* FindMeshCase(const std::string& name)
{
  for (const MeshCase& c : MeshCatalog())
  {
    if (c.Name == name)
    {
      return &c;
    }
  }
  return nullptr;
}

GeneratedMesh MakeGeneratedMesh(const MeshCase& c, const MeshRequest& request)
{
  MeshRequest r = c.Defaults;
  r.Faces = request.Faces > 0 ? request.Faces : r.Faces;
  r.Noise = request.Noise >= 0 ? request.Noise : r.Noise;
  r.Seed = request.Seed >= 0 ? request.Seed : r.Seed;
  r.Subdivide = request.Subdivide >= 0 ? request.Subdivide : r.Subdivide;
  GeneratedMesh m = c.Make(r);
  m.Name = c.Name;
  m.Set = c.Set;
  if (r.Subdivide > 0)
  {
    m.Soup = LoopSubdivide(m.Soup, r.Subdivide, 40.0);
  }
  return m;
}

} // namespace testing
} // namespace curvaturecycles
