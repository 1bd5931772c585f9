// SPDX-License-Identifier: BSD-3-Clause
// Peer comparison (issue 5, optional, built only where CGAL is found): CGAL's
// Surface_mesh_topology on the benchmark meshes of BenchMeshes.h, beside this project's
// cycle stage (Sec. 3) on the same mesh in the same run.
//
// CGAL side, on a CGAL::Surface_mesh (its construction is timed apart, as I/O-like set-up):
//  - reduced map: Curves_on_surface_topology::compute_minimal_quadrangulation(), the
//    tree-cotree reduction to a minimal quadrangulation;
//  - shortest non-contractible cycle through a base point (the first halfedge), Euclidean
//    edge lengths: the representation (its own reduced map) and the query, timed apart.
// This project: BuildSurfaceMesh (connectivity, timed apart) and ComputeFundamentalCycles
// with edge-length weights (the 2g cycles, the command line's defaults).
//
// Usage: BenchCgalTopology [--mesh NAME]... [--off FILE]... [--cgal-only | --ours-only]
//   (default: genus4 genus100 genus1000). --off reads an OFF file (e.g. make-test-mesh
//   bracket-486k), so that the whole process can be timed against curvature-cycles on the
//   same file (issue 11); --cgal-only skips this project's side (its columns print 0);
//   --global queries CGAL's global shortest non-contractible cycle instead of the one
//   through a base point; --ours-only skips CGAL's side (for profiling ours). After the
//   table, the stages of our cycle stage (tree, cograph, lengths, selection, extraction)
//   as the core times them. The program is linked with Filters/Core/HugePageNew.cxx, as
//   curvature-cycles is, so both sides run on the same allocator (huge pages for large
//   blocks); CURVATURECYCLES_HUGE_PAGES=0 turns that off for both.
// Single-threaded on both sides. Prints a Markdown table: wall ms (CPU ms).
//
//        BenchCgalTopology --process FILE
// CGAL's whole process as a user would run it, the peer of `curvature-cycles FILE` (issue 16):
// read the OFF file into a Surface_mesh (CGAL::IO::read_OFF), the reduced map, and the
// shortest non-contractible cycle through a base point (representation + query). Prints the
// stages (wall ms (CPU ms)); Testing/Benchmarks/bench_cli_vs_cgal.py times both processes.
#include "BenchMeshes.h"

#include "FundamentalCycles.h"
#include "MeshFileParsing.h"
#include "SurfaceMesh.h"

#include <CGAL/Curves_on_surface_topology.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh/IO/OFF.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace curvaturecycles;
using namespace curvaturecycles::bench;

namespace
{
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Topology = CGAL::Surface_mesh_topology::Curves_on_surface_topology<Mesh>;

double CpuMs()
{
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

/** CPU ms of the last Ms() call (the machine is shared: wall time includes waiting). */
double LastCpu = 0.0;

template<typename F>
double Ms(F&& f)
{
  const double c0 = CpuMs();
  const auto t0 = std::chrono::steady_clock::now();
  f();
  LastCpu = CpuMs() - c0;
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

Mesh ToCgal(const PolygonSoup& soup)
{
  Mesh m;
  m.reserve(soup.NumberOfPoints(), soup.Connectivity.size() / 2 * 3, soup.NumberOfFaces());
  std::vector<Mesh::Vertex_index> v(soup.NumberOfPoints());
  for (Id p = 0; p < soup.NumberOfPoints(); ++p)
  {
    v[p] = m.add_vertex(
      Kernel::Point_3(soup.Points[3 * p], soup.Points[3 * p + 1], soup.Points[3 * p + 2]));
  }
  std::vector<Mesh::Vertex_index> face;
  for (Id f = 0; f < soup.NumberOfFaces(); ++f)
  {
    face.clear();
    for (Id c = soup.Offsets[f]; c < soup.Offsets[f + 1]; ++c)
    {
      face.push_back(v[soup.Connectivity[c]]);
    }
    m.add_face(face);
  }
  return m;
}

/** A benchmark mesh from an OFF file; its genus is the sum over the file's components. */
BenchMesh ReadOffMesh(const std::string& path)
{
  BenchMesh m;
  m.Name = path.substr(path.find_last_of('/') + 1);
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  ParseError error;
  if (!ParseOff(text.str(), m.Soup, error))
  {
    std::fprintf(stderr, "BenchCgalTopology: cannot read %s\n", path.c_str());
    std::exit(1);
  }
  for (const ComponentInfo& c : BuildSurfaceMesh(m.Soup).Components)
  {
    m.Genus += c.Valid() ? static_cast<int>(c.Genus) : 0;
  }
  return m;
}

/** --process FILE: read, reduced map, one base-point shortest non-contractible cycle. */
int WholeProcess(const std::string& path)
{
  Mesh cgal;
  bool read = false;
  const double tRead = Ms(
    [&]
    {
      std::ifstream in(path);
      read = CGAL::IO::read_OFF(in, cgal);
    });
  const double cRead = LastCpu;
  if (!read || cgal.number_of_faces() == 0)
  {
    std::fprintf(stderr, "BenchCgalTopology: cannot read '%s' as OFF\n", path.c_str());
    return 1;
  }
  Topology topology(cgal);
  const double reduced = Ms([&] { topology.compute_minimal_quadrangulation(false); });
  const double cReduced = LastCpu;
  const double representation =
    Ms([&] { topology.compute_shortest_non_contractible_cycle_representation(false); });
  const double cRepr = LastCpu;
  std::size_t cycleEdges = 0;
  const CGAL::Surface_mesh_topology::Euclidean_length_weight_functor<Mesh> length(cgal);
  const double query = Ms(
    [&]
    {
      const auto cycle = topology.compute_shortest_non_contractible_cycle_with_base_point(
        *cgal.halfedges().begin(), length);
      cycleEdges = cycle.length();
    });
  const double cQuery = LastCpu;
  std::printf("%s: %zu faces; read %.0f (%.0f), reduced map %.0f (%.0f), shortest-cycle "
              "representation %.0f (%.0f), query %.0f (%.0f): %zu edges\n",
    path.c_str(), static_cast<std::size_t>(cgal.number_of_faces()), tRead, cRead, reduced, cReduced,
    representation, cRepr, query, cQuery, cycleEdges);
  return cycleEdges > 0 ? 0 : 1;
}

} // namespace

int main(int argc, char* argv[])
{
  std::vector<std::string> names;
  bool cgalOnly = false;
  bool oursOnly = false;
  bool global = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if ((arg == "--mesh" || arg == "--off") && i + 1 < argc)
    {
      names.push_back((arg == "--off" ? "off:" : "") + std::string(argv[++i]));
    }
    cgalOnly = cgalOnly || arg == "--cgal-only";
    oursOnly = oursOnly || arg == "--ours-only";
    global = global || arg == "--global";
    if (arg == "--process" && i + 1 < argc)
    {
      return WholeProcess(argv[i + 1]);
    }
  }
  if (names.empty())
  {
    names = { "genus4", "genus100", "genus1000" };
  }
  std::printf("| mesh | faces | CGAL Surface_mesh build | CGAL reduced map | CGAL shortest-cycle "
              "representation | CGAL shortest cycle query | ours: connectivity | ours: "
              "cycle stage (2g cycles) | reduced map / cycle stage | reduced map / (connectivity "
              "+ cycle stage) |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  int status = 0;
  std::string stages;
  for (const std::string& name : names)
  {
    const BenchMesh bm =
      name.rfind("off:", 0) == 0 ? ReadOffMesh(name.substr(4)) : MakeBenchMesh(name);
    double build = 0, cBuild = 0, reduced = 0, cReduced = 0, representation = 0, cRepr = 0,
           query = 0, cQuery = 0;
    std::size_t cycleEdges = 0;
    if (!oursOnly)
    {
      Mesh cgal;
      build = Ms([&] { cgal = ToCgal(bm.Soup); });
      cBuild = LastCpu;
      Topology topology(cgal);
      reduced = Ms([&] { topology.compute_minimal_quadrangulation(false); });
      cReduced = LastCpu;
      representation =
        Ms([&] { topology.compute_shortest_non_contractible_cycle_representation(false); });
      cRepr = LastCpu;
      const CGAL::Surface_mesh_topology::Euclidean_length_weight_functor<Mesh> length(cgal);
      query = Ms(
        [&]
        {
          const auto cycle = global
            ? topology.compute_shortest_non_contractible_cycle(length)
            : topology.compute_shortest_non_contractible_cycle_with_base_point(
                *cgal.halfedges().begin(), length);
          cycleEdges = cycle.length();
        });
      cQuery = LastCpu;
    }

    if (cgalOnly)
    {
      status = cycleEdges == 0 ? 1 : status;
      std::printf("| %s | %d | %.0f (%.0f) | %.0f (%.0f) | %.0f (%.0f) | %.1f (%.1f), %zu edges | "
                  "0 | 0 | - | - |\n",
        bm.Name.c_str(), bm.Soup.NumberOfFaces(), build, cBuild, reduced, cReduced, representation,
        cRepr, query, cQuery, cycleEdges);
      continue;
    }
    SurfaceMesh mesh;
    const double connectivity = Ms([&] { mesh = BuildSurfaceMesh(bm.Soup); });
    const double cConn = LastCpu;
    std::vector<double> weights(mesh.NumberOfEdges());
    for (Id e = 0; e < mesh.NumberOfEdges(); ++e)
    {
      weights[e] = mesh.EdgeLength(e);
    }
    FundamentalCycleOptions options;
    options.Length = CycleLength::Geometric;
    CycleSet set;
    const double cycles = Ms([&] { set = ComputeFundamentalCycles(mesh, weights, options); });
    const double cCycles = LastCpu;
    if (static_cast<int>(set.Cycles.size()) != 2 * bm.Genus || (cycleEdges == 0 && !oursOnly))
    {
      status = 1;
    }
    stages += "- " + bm.Name + ", our cycle stage, wall ms (CPU ms):";
    for (const StageTime& t : set.Times)
    {
      char cell[96];
      std::snprintf(
        cell, sizeof cell, " %s %.0f (%.0f)", t.Name.c_str(), 1e3 * t.Seconds, 1e3 * t.CpuSeconds);
      stages += cell;
    }
    stages += "\n";
    std::printf("| %s | %d | %.0f (%.0f) | %.0f (%.0f) | %.0f (%.0f) | %.1f (%.1f), %zu edges | "
                "%.0f (%.0f) | %.0f (%.0f) | %.1fx (%.1fx) | %.1fx (%.1fx) |\n",
      bm.Name.c_str(), bm.Soup.NumberOfFaces(), build, cBuild, reduced, cReduced, representation,
      cRepr, query, cQuery, cycleEdges, connectivity, cConn, cycles, cCycles, reduced / cycles,
      cReduced / cCycles, reduced / (connectivity + cycles), cReduced / (cConn + cCycles));
    std::fflush(stdout);
  }
  std::printf("\n%s", stages.c_str());
  return status;
}
