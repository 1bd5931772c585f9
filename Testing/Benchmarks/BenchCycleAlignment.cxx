// SPDX-License-Identifier: BSD-3-Clause
/**
 * BenchCycleAlignment: how well the cycles of each weighting scheme follow the principal
 * curvature directions (issue 3, paper Sec. 5 and Fig. 6), through the VTK filters:
 * vtkCurvatureFrame -> vtkCurvatureEdgeWeights (min | max) -> vtkFundamentalCycles, the
 * uniform-weight cycles of the same surface, and the merge of the min and max sets by
 * vtkCyclePairing (Sec. 4.2), and each weighted set merged with the Euclidean shortest-path
 * set (curvature-cycles --partners shortest); each with LengthMeasure Geometric and Weighted.
 *
 * Columns (defined in Testing/Cxx/CycleAlignment.h, the measure TestCycleAlignment asserts):
 * cycles, edges and Euclidean length of the set; guide angle, the length-weighted mean
 * angle between the cycle edges and the guiding field (min field for the min set, max for
 * max, the nearer of the two for uniform and merged); nearer angle, the same against the
 * nearer principal direction for every set; worst cycle, the largest per-cycle nearer
 * angle. Angles use the estimated frame (vtkCurvatureFrame defaults: curvature tensor, 3
 * smoothing passes). On the analytic torus the exact frame (parallel and meridian) gives
 * "exact nearer" and each cycle's homology class (turns around z, turns around the tube).
 *
 *   BenchCycleAlignment [--smoke] [--tree mst|spt] [--epsilon E] [--tolerance T] [DATA_DIR]
 * --smoke: the analytic torus only (the CTest run); exit 1 when a set lacks its 2g cycles.
 */
#include "ArrayNames.h"
#include "CycleAlignment.h"
#include "vtkCurvatureEdgeWeights.h"
#include "vtkCurvatureFrame.h"
#include "vtkCyclePairing.h"
#include "vtkFundamentalCycles.h"
#include "vtkOFFReader.h"

#include "Cograph.h"
#include "EdgeWeighting.h"
#include "FundamentalCycles.h"
#include "TestChecker.h"

#include <vtkFieldData.h>
#include <vtkOBJReader.h>

#include <cstdio>
#include <cstring>
#include <map>

namespace ArrayNames = curvaturecycles::ArrayNames;

#ifndef CURVATURECYCLES_DATA_DIR
#define CURVATURECYCLES_DATA_DIR "Testing/Data"
#endif

namespace
{
using namespace cyclealignment;
double Epsilon = 0.1; ///< WeightedLengthEpsilon (--epsilon), vtkFundamentalCycles' default
int TreeType = vtkFundamentalCycles::MINIMUM_SPANNING_TREE; ///< --tree mst|spt
double Tolerance = -1.0; ///< WeightTolerance (--tolerance T), negative: the filter's default

struct Surface
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Mesh;
  bool Analytic = false; ///< the analytic torus, with the exact frame
};

/**
 * Why a set spirals (or not): on the analytic torus, the homology class of the tree cycle of every
 * candidate connection (non-tree edge whose dual is no cograph bridge, Sec. 3.2) of the
 * minimum spanning tree on the `fieldName` angle weights
 * (with the WeightTolerance in use), with the number of candidates of
 * each class and the shortest geometric and weighted (epsilon) length among them. The
 * selection (Sec. 3.4), whatever it measures, can only pick among these classes.
 */
void ExplainCandidates(vtkPolyData* frame, const char* fieldName, double epsilon)
{
  using namespace curvaturecycles;
  PolygonSoup soup;
  for (vtkIdType p = 0; p < frame->GetNumberOfPoints(); ++p)
  {
    double x[3];
    frame->GetPoint(p, x);
    soup.AddPoint(x[0], x[1], x[2]);
  }
  vtkNew<vtkIdList> cell;
  vtkCellArray* polys = frame->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(cell);)
  {
    soup.AddFace(std::vector<vtkIdType>(cell->begin(), cell->end()));
  }
  vtkDataArray* field = frame->GetPointData()->GetArray(fieldName);
  vtkDataArray* singularArray = frame->GetPointData()->GetArray(ArrayNames::Singular);
  std::vector<double> directions(3 * soup.NumberOfPoints());
  std::vector<std::uint8_t> singular(soup.NumberOfPoints(), 0);
  for (Id p = 0; p < soup.NumberOfPoints(); ++p)
  {
    field->GetTuple(p, &directions[3 * p]);
    singular[p] = singularArray != nullptr && singularArray->GetTuple1(p) != 0;
  }
  const SurfaceMesh mesh = BuildSurfaceMesh(soup);
  const std::vector<double> w = EdgeWeightsFromSides(
    mesh, ComputeEdgeWeights(soup, directions, singular, EdgeWeightOptions()).Weights);
  const RootedTree tree = BuildSpanningTree(mesh, TreeKind::MinimumSpanning, w, {},
    Tolerance >= 0.0 ? Tolerance : FundamentalCycleOptions().WeightTolerance);
  const std::vector<unsigned char> bridge = FindBridges(BuildCograph(mesh, tree), {});
  struct ClassStats
  {
    long Count = 0;
    double Geometric = 1e300, Weighted = 1e300;
  };
  std::map<std::pair<int, int>, ClassStats> classes;
  for (Id e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    if (tree.InTree[e] || bridge[e])
    {
      continue;
    }
    // The closed walk a -> lca -> b -> a, by walking up to equal depth.
    std::vector<Id> up{ mesh.EdgeVertices[e][0] }, down{ mesh.EdgeVertices[e][1] };
    double weighted = mesh.EdgeLength(e) * (epsilon + w[e]);
    while (up.back() != down.back())
    {
      std::vector<Id>& deeper = tree.Depth[up.back()] >= tree.Depth[down.back()] ? up : down;
      const Id edge = tree.ParentEdge[deeper.back()];
      weighted += mesh.EdgeLength(edge) * (epsilon + w[edge]);
      deeper.push_back(tree.Parent[deeper.back()]);
    }
    up.insert(up.end(), down.rbegin() + 1, down.rend());
    up.push_back(up.front());
    double z = 0, tube = 0, geometric = 0;
    for (size_t i = 0; i + 1 < up.size(); ++i)
    {
      const double* a = &soup.Points[3 * up[i]];
      const double* b = &soup.Points[3 * up[i + 1]];
      z += WrapAngle(std::atan2(b[1], b[0]) - std::atan2(a[1], a[0]));
      tube += WrapAngle(std::atan2(b[2], std::hypot(b[0], b[1]) - TorusR) -
        std::atan2(a[2], std::hypot(a[0], a[1]) - TorusR));
      geometric += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
    }
    int cz = static_cast<int>(std::lround(z / (2 * Pi)));
    int ct = static_cast<int>(std::lround(tube / (2 * Pi)));
    if (ct < 0 || (ct == 0 && cz < 0))
    {
      cz = -cz; // a class and its inverse are one line
      ct = -ct;
    }
    ClassStats& c = classes[{ cz, ct }];
    ++c.Count;
    c.Geometric = std::min(c.Geometric, geometric);
    c.Weighted = std::min(c.Weighted, weighted);
  }
  std::printf(
    "\nCandidate connections of the %s tree (analytic torus, isosurface):\n\n", fieldName);
  std::printf(
    "| class (around z, around tube) | candidates | shortest geometric | shortest weighted |\n");
  std::printf("|---|---:|---:|---:|\n");
  for (const auto& [key, c] : classes)
  {
    std::printf(
      "| (%d,%d) | %ld | %.2f | %.3f |\n", key.first, key.second, c.Count, c.Geometric, c.Weighted);
  }
}

vtkSmartPointer<vtkFundamentalCycles> Cycles(vtkAlgorithmOutput* input, int lengthMeasure)
{
  auto cycles = vtkSmartPointer<vtkFundamentalCycles>::New();
  cycles->SetInputConnection(input);
  cycles->SetLengthMeasure(lengthMeasure);
  cycles->SetWeightedLengthEpsilon(Epsilon);
  cycles->SetTreeType(TreeType);
  if (Tolerance >= 0.0)
  {
    cycles->SetWeightTolerance(Tolerance);
  }
  return cycles;
}

vtkSmartPointer<vtkFundamentalCycles> WeightedCycles(
  vtkCurvatureFrame* frame, int direction, int lengthMeasure)
{
  vtkNew<vtkCurvatureEdgeWeights> weights;
  weights->SetInputConnection(frame->GetOutputPort());
  weights->SetDirection(direction);
  return Cycles(weights->GetOutputPort(), lengthMeasure);
}

int Genus(vtkPolyData* cycles)
{
  vtkDataArray* g = cycles->GetFieldData()->GetArray(ArrayNames::Genus);
  int sum = 0;
  for (vtkIdType i = 0; g != nullptr && i < g->GetNumberOfTuples(); ++i)
  {
    sum += static_cast<int>(g->GetTuple1(i));
  }
  return sum;
}

} // namespace

int main(int argc, char* argv[])
{
  bool smoke = false;
  std::string data = CURVATURECYCLES_DATA_DIR;
  for (int i = 1; i < argc; ++i)
  {
    if (std::strcmp(argv[i], "--smoke") == 0)
    {
      smoke = true;
    }
    else if (std::strcmp(argv[i], "--tree") == 0 && i + 1 < argc)
    {
      TreeType = std::strcmp(argv[++i], "spt") == 0 ? vtkFundamentalCycles::SHORTEST_PATH_TREE
                                                    : vtkFundamentalCycles::MINIMUM_SPANNING_TREE;
    }
    else if (std::strcmp(argv[i], "--epsilon") == 0 && i + 1 < argc)
    {
      Epsilon = std::atof(argv[++i]);
    }
    else if (std::strcmp(argv[i], "--tolerance") == 0 && i + 1 < argc)
    {
      Tolerance = std::atof(argv[++i]);
    }
    else
    {
      data = argv[i];
    }
  }
  std::vector<Surface> surfaces;
  surfaces.push_back({ "analytic torus, isosurface", AnalyticIsoTorus(), true });
  if (!smoke)
  {
    surfaces.push_back({ "analytic torus, grid 150x50", AnalyticTorus(), true });
    for (const char* file : { "torus.off", "eight.obj", "genus3.off" })
    {
      surfaces.push_back({ file, ReadMeshFile(data + "/" + file), false });
    }
  }
  curvaturecycles::testing::Checker check; // the tests' one checker (Testing/Core/TestChecker.h)
  std::printf("| mesh | faces | length measure | set | cycles | edges | length | guide angle | "
              "nearer angle | worst cycle | exact nearer | classes |\n");
  std::printf("|---|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---|\n");
  for (const Surface& surface : surfaces)
  {
    vtkNew<vtkCurvatureFrame> frame;
    frame->SetInputData(surface.Mesh);
    frame->Update();
    for (int measure :
      { vtkFundamentalCycles::GEOMETRIC_LENGTH, vtkFundamentalCycles::WEIGHTED_LENGTH })
    {
      auto uniform = Cycles(frame->GetOutputPort(), measure);
      uniform->SetWeightModeToUniform();
      auto minimum = WeightedCycles(frame, vtkCurvatureEdgeWeights::MINIMUM, measure);
      auto maximum = WeightedCycles(frame, vtkCurvatureEdgeWeights::MAXIMUM, measure);
      uniform->Update();
      minimum->Update();
      maximum->Update();
      vtkNew<vtkCyclePairing> merge;
      merge->SetInputConnection(0, frame->GetOutputPort());
      merge->SetCyclesConnection(minimum->GetOutputPort(0));
      merge->SetSecondCyclesConnection(maximum->GetOutputPort(0));
      merge->Update();
      vtkDataArray* merged = merge->GetOutput()->GetFieldData()->GetArray(ArrayNames::Merged);
      const bool mergedOk = merged != nullptr && merged->GetTuple1(0) != 0;
      // --partners shortest: each weighted set merged with the Euclidean shortest-path set.
      auto shortest = Cycles(frame->GetOutputPort(), measure);
      shortest->SetWeightModeToUniform();
      shortest->SetTreeTypeToShortestPath();
      vtkNew<vtkCyclePairing> minPartners, maxPartners;
      bool partnersOk[2] = { false, false };
      int k = 0;
      for (vtkCyclePairing* p : { minPartners.Get(), maxPartners.Get() })
      {
        p->SetInputConnection(0, frame->GetOutputPort());
        p->SetCyclesConnection((k == 0 ? minimum : maximum)->GetOutputPort(0));
        p->SetSecondCyclesConnection(shortest->GetOutputPort(0));
        p->Update();
        vtkDataArray* ok = p->GetOutput()->GetFieldData()->GetArray(ArrayNames::Merged);
        partnersOk[k++] = ok != nullptr && ok->GetTuple1(0) != 0;
      }
      const int expected = 2 * Genus(uniform->GetOutput(0));
      const struct
      {
        const char* Name;
        vtkPolyData* Cycles;
        Guide How;
      } sets[] = { { "uniform", uniform->GetOutput(0), Guide::Nearer },
        { "min", minimum->GetOutput(0), Guide::Min }, { "max", maximum->GetOutput(0), Guide::Max },
        { mergedOk ? "merged" : "merged (failed: first set)", merge->GetOutput(), Guide::Nearer },
        { partnersOk[0] ? "min + shortest partners" : "min + shortest (failed: min set)",
          minPartners->GetOutput(), Guide::Nearer },
        { partnersOk[1] ? "max + shortest partners" : "max + shortest (failed: max set)",
          maxPartners->GetOutput(), Guide::Nearer } };
      for (const auto& set : sets)
      {
        const SetStats s =
          MeasureAlignment(set.Cycles, frame->GetOutput(), set.How, surface.Analytic);
        check(s.Cycles == expected && expected != 0,
          surface.Name + " " + set.Name + ": " + std::to_string(s.Cycles) + " cycles, expected " +
            std::to_string(expected));
        char exact[32] = "";
        if (surface.Analytic)
        {
          std::snprintf(exact, sizeof(exact), "%.2f", s.Exact * Deg);
        }
        std::printf("| %s | %lld | %s | %s | %d | %ld | %.2f | %.2f | %.2f | %.2f | %s | %s |\n",
          surface.Name.c_str(), static_cast<long long>(surface.Mesh->GetNumberOfPolys()),
          measure == vtkFundamentalCycles::WEIGHTED_LENGTH ? "weighted" : "geometric", set.Name,
          s.Cycles, s.Edges, s.Length, s.Guide * Deg, s.Nearer * Deg, s.Worst * Deg, exact,
          surface.Analytic ? s.Classes().c_str() : "");
      }
    }
  }
  if (!smoke)
  {
    vtkNew<vtkCurvatureFrame> frame;
    frame->SetInputData(surfaces.front().Mesh);
    frame->Update();
    ExplainCandidates(frame->GetOutput(), ArrayNames::MinCurvatureDirection, Epsilon);
    ExplainCandidates(frame->GetOutput(), ArrayNames::MaxCurvatureDirection, Epsilon);
  }
  return check.Result("BenchCycleAlignment");
}
