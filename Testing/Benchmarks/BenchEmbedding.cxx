// SPDX-License-Identifier: BSD-3-Clause
// Issue 13: the self-intersection search of the loop filters (CheckEmbedding, Embedding.h) on
// its own, split into its steps: the fan triangles, the grid, the pair search. Prints the
// best wall and CPU time of each over --repeat runs (vtkSMPTools threads; set
// VTK_SMP_MAX_THREADS for one), the tested pairs by what they share (nothing, a vertex, an
// edge) and the result of every checked component (embedded, pairs, first pair), which must
// not change with an optimisation.
//
// Usage: BenchEmbedding [--mesh NAME]... [--repeat N] [--smoke]
// NAME: a benchmark mesh (genus4, ...) or a generated case (bracket-486k, ...); default
// genus4 and bracket-486k. --smoke (the CTest run): the generated bracket only, once.
#include "BenchCommon.h"
#include "BenchMeshes.h"

#include "Embedding.h"
#include "GeneratedMeshes.h"

#include <cstdio>
#include <string>
#include <vector>

using namespace curvaturecycles;

namespace
{

using bench::Best;
using bench::Timing;

PolygonSoup MeshByName(const std::string& name)
{
  if (const testing::MeshCase* c = testing::FindMeshCase(name))
  {
    return testing::MakeGeneratedMesh(*c).Soup;
  }
  return bench::MakeBenchMesh(name).Soup;
}

/** Pairs with overlapping boxes within one component, by the number of shared point ids. */
std::array<long long, 4> PairsByShared(
  const SurfaceMesh& mesh, const FaceTriangles& t, const TriangleGrid& grid)
{
  std::array<long long, 4> n{ 0, 0, 0, 0 };
  grid.ForEachOverlappingPair(0, grid.CellCount(),
    [&](Id t1, Id t2)
    {
      const Id f1 = t.Face[t1], f2 = t.Face[t2];
      if (f1 == f2 || mesh.FaceComponent[f1] != mesh.FaceComponent[f2])
      {
        return;
      }
      int shared = 0;
      for (Id a : t.Vertices[t1])
      {
        for (Id b : t.Vertices[t2])
        {
          shared += a == b;
        }
      }
      ++n[shared];
    });
  return n;
}

void Benchmark(const std::string& name, int repeat)
{
  const SurfaceMesh mesh = BuildSurfaceMesh(MeshByName(name));
  const std::vector<unsigned char> all(mesh.Components.size(), 1);
  FaceTriangles t;
  const Timing tri = Best(repeat, [&] { t = TriangulateFaces(mesh, all); });
  TriangleGrid grid;
  const Timing build = Best(repeat, [&] { grid.Build(mesh, t); });
  std::vector<ComponentEmbedding> e;
  const Timing search =
    Best(repeat, [&] { e = CheckEmbedding(mesh, t, grid, all, true, bench::SMPFor); });
  const std::array<long long, 4> pairs = PairsByShared(mesh, t, grid);
  std::printf("%s: %d faces, %zu triangles, %d components; pairs with overlapping boxes "
              "sharing 0 / 1 / 2 / 3 points: %lld / %lld / %lld / %lld\n",
    name.c_str(), mesh.NumberOfRealFaces, t.Vertices.size(),
    static_cast<int>(mesh.Components.size()), pairs[0], pairs[1], pairs[2], pairs[3]);
  std::printf("| step | wall ms | CPU ms |\n|---|---:|---:|\n");
  std::printf("| TriangulateFaces | %.1f | %.1f |\n", tri.Wall, tri.Cpu);
  std::printf("| TriangleGrid::Build | %.1f | %.1f |\n", build.Wall, build.Cpu);
  std::printf(
    "| CheckEmbedding (volumes + pair search) | %.1f | %.1f |\n", search.Wall, search.Cpu);
  std::printf("| sum | %.1f | %.1f |\n", tri.Wall + build.Wall + search.Wall,
    tri.Cpu + build.Cpu + search.Cpu);
  for (size_t c = 0; c < e.size(); ++c)
  {
    std::printf("component %zu: checked %d, embedded %d, %lld intersecting pairs, first (%lld, "
                "%lld), signed volume %.17g\n",
      c, e[c].Checked, e[c].Embedded, static_cast<long long>(e[c].IntersectingPairs),
      static_cast<long long>(e[c].FirstIntersection[0]),
      static_cast<long long>(e[c].FirstIntersection[1]), e[c].SignedVolume);
  }
  std::printf("\n");
}

} // namespace

int main(int argc, char* argv[])
{
  std::vector<std::string> meshes;
  int repeat = 3;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--mesh" && i + 1 < argc)
    {
      meshes.push_back(argv[++i]);
    }
    else if (a == "--repeat" && i + 1 < argc)
    {
      repeat = std::max(1, std::atoi(argv[++i]));
    }
    else if (a == "--smoke")
    {
      meshes = { "bracket" };
      repeat = 1;
    }
    else
    {
      std::fprintf(stderr, "usage: BenchEmbedding [--mesh NAME]... [--repeat N] [--smoke]\n");
      return 2;
    }
  }
  if (meshes.empty())
  {
    meshes = { "genus4", "bracket-486k" };
  }
  for (const std::string& m : meshes)
  {
    Benchmark(m, repeat);
  }
  return 0;
}
