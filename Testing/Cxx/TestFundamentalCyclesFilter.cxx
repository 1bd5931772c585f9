// SPDX-License-Identifier: BSD-3-Clause
// vtkFundamentalCycles on the bundled meshes, read in every format: 2g closed cycles per
// component on mesh edges with a full-rank intersection matrix, field data topology, the
// decomposition (V-1 tree edges and 2g generators per component), boundary generators,
// and bad input (no polygons, a non-orientable component next to a valid one).
#include "ArrayNames.h"
#include "CurvatureCyclesTestUtilities.h"
#include "TestChecker.h"
#include "vtkFundamentalCycles.h"
#include "vtkOFFReader.h"

#include <vtkAppendPolyData.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPoints.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <map>

namespace ArrayNames = curvaturecycles::ArrayNames;

using namespace curvaturecycles::vtktesting;

namespace
{

vtkSmartPointer<vtkPolyData> Read(const std::string& name)
{
  return ReadSurfaceFile(DataFile(name.c_str()));
}

void CheckDecomposition(
  vtkPolyData* input, vtkFundamentalCycles* f, const std::string& name, Checker& check)
{
  vtkPolyData* dec = f->GetOutput(1);
  vtkDataArray* role = dec->GetCellData()->GetArray(ArrayNames::EdgeRole);
  check(role != nullptr, name + ": EdgeRole");
  if (role == nullptr)
  {
    return;
  }
  std::map<int, vtkIdType> count;
  for (vtkIdType i = 0; i < role->GetNumberOfTuples(); ++i)
  {
    ++count[static_cast<int>(role->GetTuple1(i))];
  }
  const curvaturecycles::SurfaceMesh mesh =
    curvaturecycles::BuildSurfaceMesh(curvaturecycles::PolyDataToSoup(input).Soup);
  vtkIdType vertices = 0, components = 0, generators = 0;
  for (const auto& ci : mesh.Components)
  {
    vertices += ci.Vertices;
    components += 1;
    generators += 2 * ci.Genus;
  }
  check(dec->GetNumberOfCells() == mesh.NumberOfEdges(), name + ": one line per edge");
  check(count[vtkFundamentalCycles::TREE_EDGE] == vertices - components, name + ": V-1 tree edges");
  check(count[vtkFundamentalCycles::GENERATOR_EDGE] == generators, name + ": 2g generator edges");
}

void CheckMesh(const std::string& file, const std::vector<int>& genus, Checker& check)
{
  vtkSmartPointer<vtkPolyData> input = Read(file);
  for (int tree : { vtkFundamentalCycles::MINIMUM_SPANNING_TREE,
         vtkFundamentalCycles::BREADTH_FIRST_TREE, vtkFundamentalCycles::SHORTEST_PATH_TREE })
  {
    vtkNew<vtkFundamentalCycles> f;
    EventCounter events;
    events.Watch(f);
    f->SetInputData(input);
    f->SetTreeType(tree);
    f->Update();
    const std::string name = file + " tree " + std::to_string(tree);
    check(events.Errors == 0 && events.Warnings == 0, name + ": no error or warning");
    vtkPolyData* out = f->GetOutput(0);
    vtkDataArray* g = out->GetFieldData()->GetArray(ArrayNames::Genus);
    check(g != nullptr && g->GetNumberOfTuples() == static_cast<vtkIdType>(genus.size()),
      name + ": components");
    int expected = 0;
    for (size_t c = 0; g != nullptr && c < genus.size(); ++c)
    {
      check(static_cast<int>(g->GetTuple1(c)) == genus[c],
        name + ": genus of component " + std::to_string(c));
      expected += 2 * genus[c];
    }
    check(out->GetNumberOfCells() == expected, name + ": 2g cycles in all");
    vtkDataArray* length = out->GetCellData()->GetArray(ArrayNames::Length);
    for (vtkIdType i = 0; length != nullptr && i < length->GetNumberOfTuples(); ++i)
    {
      check(std::isfinite(length->GetTuple1(i)) && length->GetTuple1(i) > 0,
        name + ": positive length");
    }
    CheckHomologyBasis(input, out, name, check);
    CheckDecomposition(input, f, name, check);
  }
}

void CheckBoundaryGenerators(Checker& check)
{
  vtkSmartPointer<vtkPolyData> input = Read("bounded.ply");
  vtkNew<vtkFundamentalCycles> f;
  f->SetInputData(input);
  f->BoundaryGeneratorsOn();
  f->Update();
  vtkPolyData* out = f->GetOutput(0);
  const int g = static_cast<int>(out->GetFieldData()->GetArray(ArrayNames::Genus)->GetTuple1(0));
  const int b =
    static_cast<int>(out->GetFieldData()->GetArray(ArrayNames::BoundaryLoops)->GetTuple1(0));
  check(g == 1 && b == 2, "bounded.ply: genus 1 with 2 boundary loops");
  check(out->GetNumberOfCells() == 2 * g + b - 1,
    "bounded.ply: 2g + b - 1 cycles with boundary generators");
}

void CheckBadInput(Checker& check)
{
  const QuietPipeline quiet; // expected failures: errors are counted by observers
  // No polygons at all: a clear error and a failed request.
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(0, 0, 0);
  empty->SetPoints(pts);
  vtkNew<vtkFundamentalCycles> f;
  EventCounter events;
  events.Watch(f);
  f->SetInputData(empty);
  f->Update();
  check(events.Errors == 1 && events.LastError.find("no polygons") != std::string::npos,
    "points only: error naming the problem");

  // A Moebius band next to a torus: error for the band, cycles for the torus.
  vtkNew<vtkPolyData> band;
  vtkNew<vtkPoints> bp;
  vtkNew<vtkCellArray> bc;
  const int n = 12;
  for (int i = 0; i < n; ++i)
  {
    const double u = 2 * 3.14159265358979 * i / n;
    for (double t : { -0.4, 0.4 })
    {
      bp->InsertNextPoint((1 + t * std::cos(u / 2)) * std::cos(u) + 10,
        (1 + t * std::cos(u / 2)) * std::sin(u), t * std::sin(u / 2));
    }
  }
  for (int i = 0; i < n; ++i)
  {
    const bool wrap = i == n - 1;
    const vtkIdType q[4] = { 2 * i, wrap ? 1 : 2 * i + 2, wrap ? 0 : 2 * i + 3, 2 * i + 1 };
    bc->InsertNextCell(4, q);
  }
  band->SetPoints(bp);
  band->SetPolys(bc);
  vtkNew<vtkAppendPolyData> both;
  both->AddInputData(Read("torus.off"));
  both->AddInputData(band);
  vtkNew<vtkFundamentalCycles> g;
  EventCounter ge;
  ge.Watch(g);
  g->SetInputConnection(both->GetOutputPort());
  g->Update();
  check(ge.Errors == 1 && ge.LastError.find("non-orientable") != std::string::npos,
    "Moebius band: error naming non-orientability");
  check(g->GetOutput()->GetNumberOfCells() == 2, "torus next to the band still gives 2 cycles");
}

} // namespace

int TestFundamentalCyclesFilter(int, char*[])
{
  Checker check;
  CheckMesh("torus.off", { 1 }, check);
  CheckMesh("genus3.off", { 3 }, check);
  CheckMesh("eight.obj", { 2 }, check);
  CheckMesh("bounded.ply", { 1 }, check);
  CheckMesh("sphere.stl", { 0 }, check);
  CheckMesh("quads.vtp", { 1 }, check);
  CheckMesh("multi.vtp", { 1, 0, 2 }, check);
  CheckBoundaryGenerators(check);
  CheckBadInput(check);
  return check.Result("TestFundamentalCyclesFilter");
}
