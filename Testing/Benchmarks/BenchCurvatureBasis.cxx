// SPDX-License-Identifier: BSD-3-Clause
/**
 * BenchCurvatureBasis: route angle, edge angle and length of the cycle sets of issue 12, per
 * mesh and line field (Laplacian: the paper's 3 passes; Optimal: the Knoppel cross field of
 * CrossField.h, FieldAlignment 0.3):
 * - default: curvature-cycles with no option (Euclidean minimum spanning tree cycles);
 * - min: --weights min (Sec. 5: tree on the angle weights of the min field);
 * - merge: --merge (the min and max sets merged, Sec. 4.2);
 * - shortest: the exact Euclidean shortest basis (ShortestBasis.h, Erickson-Whittlesey);
 * - min-shortest, merge-shortest: --weights min / --merge with --basis shortest
 *   --basis-tolerance 0 (the exact shortest bases in the min / max angle metrics, merged);
 * - nearer: the exact shortest basis in the metric length x (0.1 + w), w = NearerEdgeWeight
 *   (Alignment.h) of the run's field: a x nearer angle + (1 - a) x pi / 8; checked equal in
 *   length to curvature-cycles --weights nearer --basis shortest --basis-tolerance 0.
 * Angles (Alignment.h, degrees) are measured against ONE reference frame for every set and
 * field: the raw per-vertex curvature tensor (Rusinkiewicz, no smoothing), so no set is
 * scored against the field it was built on. Length: total Euclidean length of the set, and
 * its ratio to the exact Euclidean shortest basis. Poincare-Hopf of the optimal field is
 * checked on every mesh (exit 1 when it fails or a set lacks its 2g cycles).
 *
 *   BenchCurvatureBasis [--smoke] [FILE.off ...]
 * --smoke: the generated "animal" only (the CTest run).
 */
#include "Alignment.h"
#include "ArrayNames.h"
#include "CurvatureFrame.h"
#include "CycleBasis.h"
#include "GeneratedMeshes.h"
#include "ShortestBasis.h"
#include "SurfaceMesh.h"
#include "TestChecker.h"
#include "vtkCurvatureCyclesChain.h"
#include "vtkCurvatureCyclesConversion.h"
#include "vtkOFFReader.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace curvaturecycles;

namespace
{
using Walks = std::vector<std::vector<Id>>;
testing::Checker Check; // the tests' one checker (Testing/Core/TestChecker.h)

/** The cycles of a chain output as walks of input point ids. */
Walks WalksOf(vtkPolyData* cycles)
{
  Walks walks;
  vtkDataArray* ids = cycles->GetPointData()->GetArray(ArrayNames::OriginalPointIds);
  vtkNew<vtkIdList> cell;
  for (vtkIdType c = 0; c < cycles->GetNumberOfCells(); ++c)
  {
    cycles->GetCellPoints(c, cell);
    std::vector<Id> walk;
    for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
    {
      const vtkIdType p = cell->GetId(k);
      walk.push_back(ids != nullptr ? static_cast<Id>(ids->GetTuple1(p)) : static_cast<Id>(p));
    }
    walks.push_back(walk);
  }
  return walks;
}

Walks WalksOf(const ShortestBasisResult& basis)
{
  Walks walks;
  for (const Cycle& c : basis.Cycles)
  {
    walks.push_back(c.Vertices);
  }
  return walks;
}

double TotalLength(const std::vector<double>& x, const Walks& walks)
{
  double total = 0.0;
  for (const std::vector<Id>& w : walks)
  {
    for (size_t i = 0; i + 1 < w.size(); ++i)
    {
      total += std::sqrt(std::pow(x[3 * w[i + 1]] - x[3 * w[i]], 2) +
        std::pow(x[3 * w[i + 1] + 1] - x[3 * w[i] + 1], 2) +
        std::pow(x[3 * w[i + 1] + 2] - x[3 * w[i] + 2], 2));
    }
    if (w.size() > 1 && w.front() != w.back())
    {
      const Id a = w.back(), b = w.front();
      total += std::sqrt(std::pow(x[3 * b] - x[3 * a], 2) +
        std::pow(x[3 * b + 1] - x[3 * a + 1], 2) + std::pow(x[3 * b + 2] - x[3 * a + 2], 2));
    }
  }
  return total;
}

ChainResult RunSet(vtkPolyData* input, CurvatureFrameOptions::Smoothing field, const char* set)
{
  ChainOptions o;
  o.Frame.FieldSmoothing = field;
  if (std::strcmp(set, "min") == 0)
  {
    o.Weighting = ChainOptions::Field::Minimum;
  }
  else if (std::strcmp(set, "merge") == 0 || std::strcmp(set, "merge-shortest") == 0)
  {
    o.Weighting = ChainOptions::Field::Minimum;
    o.SecondSet = ChainOptions::Second::OtherField;
  }
  else if (std::strcmp(set, "min-shortest") == 0)
  {
    o.Weighting = ChainOptions::Field::Minimum;
  }
  else if (std::strcmp(set, "nearer-cli") == 0)
  {
    o.Weighting = ChainOptions::Field::Nearer;
  }
  if (std::strstr(set, "-shortest") != nullptr || std::strcmp(set, "nearer-cli") == 0)
  {
    // --basis shortest --basis-tolerance 0: the exact shortest basis in the set's metric.
    o.Basis.Method = BasisMethod::Shortest;
    o.Basis.Shortest.Tolerance = 0.0;
  }
  return RunChain(input, o, OptionNames::CommandLine());
}

void Row(const std::string& mesh, const char* field, const char* set, const std::vector<double>& x,
  const CurvatureField& reference, const Walks& walks, double shortest, size_t expected)
{
  const CycleAlignment a = MeasureAlignment(x, reference, walks);
  const double length = TotalLength(x, walks);
  std::printf("| %s | %s | %s | %zu | %.1f | %.1f | %.3g | %.2f |\n", mesh.c_str(), field, set,
    walks.size(), a.Route.Angle, a.Edge.Angle, length, length / shortest);
  Check(walks.size() == expected,
    mesh + " " + field + " " + set + ": " + std::to_string(walks.size()) + " cycles, not " +
      std::to_string(expected));
}

void Measure(const std::string& name, vtkPolyData* input)
{
  const SoupConversion conv = PolyDataToSoup(input);
  const PolygonSoup& soup = conv.Soup;
  const SurfaceMesh mesh = BuildSurfaceMesh(soup);
  long long capped = 0;
  size_t generators = 0;
  for (const ComponentInfo& c : mesh.Components)
  {
    capped += c.Valid() ? 4 * (2 - 2 * c.Genus) : 0;
    generators += c.Valid() ? static_cast<size_t>(2 * c.Genus) : 0;
  }
  if (generators == 0)
  {
    // No cycles to measure; the optimal field must still satisfy Poincare-Hopf.
    CurvatureFrameOptions fo;
    fo.FieldSmoothing = CurvatureFrameOptions::Smoothing::GloballyOptimal;
    const CurvatureField frame = ComputeCurvatureFrame(soup, fo);
    const bool ok = frame.IndexSum + frame.BoundaryIndexSum == capped;
    std::printf("| %s | optimal | (genus 0: no cycles; index sum %lld, Poincare-Hopf %s) |||||\n",
      name.c_str(), frame.IndexSum + frame.BoundaryIndexSum, ok ? "exact" : "FAILED");
    Check(ok, name + ": Poincare-Hopf of the optimal field");
    return;
  }
  CurvatureFrameOptions raw;
  raw.SmoothingIterations = 0;
  const CurvatureField reference = ComputeCurvatureFrame(soup, raw);
  ShortestBasisOptions exact;
  exact.Tolerance = 0.0;
  const ShortestBasisResult euclid = ComputeShortestBasis(mesh, {}, exact);
  const double shortest = TotalLength(soup.Points, WalksOf(euclid));
  Row(name, "-", "default", soup.Points, reference,
    WalksOf(RunSet(input, CurvatureFrameOptions::Smoothing::Laplacian, "default").Result), shortest,
    generators);
  Row(name, "-", "shortest", soup.Points, reference, WalksOf(euclid), shortest, generators);
  for (const auto field : { CurvatureFrameOptions::Smoothing::Laplacian,
         CurvatureFrameOptions::Smoothing::GloballyOptimal })
  {
    const char* fieldName =
      field == CurvatureFrameOptions::Smoothing::Laplacian ? "laplacian" : "optimal";
    for (const char* set : { "min", "merge", "min-shortest", "merge-shortest" })
    {
      Row(name, fieldName, set, soup.Points, reference, WalksOf(RunSet(input, field, set).Result),
        shortest, generators);
    }
    CurvatureFrameOptions fo;
    fo.FieldSmoothing = field;
    const CurvatureField frame = ComputeCurvatureFrame(soup, fo);
    std::vector<double> w(mesh.NumberOfEdges());
    for (Id e = 0; e < mesh.NumberOfEdges(); ++e)
    {
      w[e] = NearerEdgeWeight(soup.Points, frame, mesh.EdgeVertices[e][0], mesh.EdgeVertices[e][1]);
    }
    const ShortestBasisResult nearer = ComputeShortestBasis(mesh, w, exact);
    Row(name, fieldName, "nearer", soup.Points, reference, WalksOf(nearer), shortest, generators);
    // The same set as the command line makes it (--weights nearer --basis shortest): the
    // chain's weights are NearerSideWeights of its own frame, so the totals must agree.
    const Walks cli = WalksOf(RunSet(input, field, "nearer-cli").Result);
    const double a = TotalLength(soup.Points, WalksOf(nearer)), b = TotalLength(soup.Points, cli);
    Check(std::abs(a - b) <= 1e-9 * a,
      name + " " + fieldName + ": --weights nearer --basis shortest length against the core's",
      b - a);
    Check(field != CurvatureFrameOptions::Smoothing::GloballyOptimal ||
        frame.IndexSum + frame.BoundaryIndexSum == capped,
      name + ": Poincare-Hopf, indices sum to " +
        std::to_string(frame.IndexSum + frame.BoundaryIndexSum) + ", not " +
        std::to_string(capped));
  }
}

vtkSmartPointer<vtkPolyData> ToPolyData(const PolygonSoup& soup)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  for (Id p = 0; p < soup.NumberOfPoints(); ++p)
  {
    points->InsertNextPoint(&soup.Points[3 * p]);
  }
  vtkNew<vtkCellArray> polys;
  for (Id f = 0; f < soup.NumberOfFaces(); ++f)
  {
    polys->InsertNextCell(static_cast<vtkIdType>(soup.Offsets[f + 1] - soup.Offsets[f]));
    for (Id k = soup.Offsets[f]; k < soup.Offsets[f + 1]; ++k)
    {
      polys->InsertCellPoint(soup.Connectivity[k]);
    }
  }
  pd->SetPoints(points);
  pd->SetPolys(polys);
  return pd;
}
} // namespace

int main(int argc, char* argv[])
{
  std::printf("| mesh | field | set | cycles | route angle | edge angle | length | x shortest |\n"
              "|---|---|---|---:|---:|---:|---:|---:|\n");
  if (argc < 2 || std::strcmp(argv[1], "--smoke") == 0)
  {
    const testing::MeshCase* animal = testing::FindMeshCase("animal");
    Check(animal != nullptr, "a generated animal");
    if (animal == nullptr)
    {
      return Check.Result("BenchCurvatureBasis");
    }
    Measure("animal", ToPolyData(testing::MakeGeneratedMesh(*animal).Soup));
  }
  for (int i = 1; i < argc; ++i)
  {
    if (std::strcmp(argv[i], "--smoke") == 0)
    {
      continue;
    }
    vtkNew<vtkOFFReader> reader;
    reader->SetFileName(argv[i]);
    reader->Update();
    std::string name = argv[i];
    name = name.substr(name.find_last_of('/') + 1);
    Measure(name.substr(0, name.find_last_of('.')), reader->GetOutput());
  }
  return Check.Result("BenchCurvatureBasis");
}
