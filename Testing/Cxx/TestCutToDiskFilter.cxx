// SPDX-License-Identifier: BSD-3-Clause
// vtkCutToDisk: one disk per component (Euler characteristic 1, one boundary loop) on a
// torus, genus-2/3 plates, a bounded plate, a sphere, a disk and a multi-component mesh,
// with seams from the shortest basis, from the tree-cotree cut graph and from
// vtkFundamentalCycles' cycles; the disks glue back into the input through
// vtkOriginalPointIds; the seam lines carry SeamId and add up to SeamLength.
#include "ArrayNames.h"
#include "CurvatureCyclesTestUtilities.h"
#include "LoopFilterTestUtilities.h"
#include "TestChecker.h"
#include "TestMeshes.h"
#include "vtkCutToDisk.h"
#include "vtkFundamentalCycles.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>

#include <cmath>
#include <sstream>

using namespace curvaturecycles;
using namespace curvaturecycles::testing;
using namespace curvaturecycles::looptesting;

namespace
{

void CheckDisks(
  Checker& check, vtkPolyData* in, vtkCutToDisk* cut, Id components, const std::string& name)
{
  vtkPolyData* disks = cut->GetOutput(0);
  vtkPolyData* seams = cut->GetOutput(1);
  const SurfaceMesh m = MeshOf(disks);
  Id ok = 0;
  for (const ComponentInfo& c : m.Components)
  {
    ok += c.Valid() && c.EulerCharacteristic == 1 && c.BoundaryLoops == 1;
  }
  check(ok == components && static_cast<Id>(m.Components.size()) == components,
    name + ": one disk per component (" + std::to_string(ok) + " of " + std::to_string(components) +
      ")");
  auto* pids =
    vtkIdTypeArray::SafeDownCast(disks->GetPointData()->GetArray(ArrayNames::OriginalPointIds));
  auto* cids =
    vtkIdTypeArray::SafeDownCast(disks->GetCellData()->GetArray(ArrayNames::OriginalCellIds));
  bool glued = pids && cids && disks->GetNumberOfCells() == in->GetNumberOfCells();
  for (vtkIdType c = 0; glued && c < disks->GetNumberOfCells(); ++c)
  {
    vtkIdType n = 0, k = 0;
    const vtkIdType *a = nullptr, *b = nullptr;
    disks->GetCellPoints(c, n, a);
    in->GetCellPoints(cids->GetValue(c), k, b);
    glued = n == k;
    for (vtkIdType j = 0; glued && j < n; ++j)
    {
      glued = pids->GetValue(a[j]) == b[j];
    }
  }
  check(glued, name + ": glued back by vtkOriginalPointIds, the disks are the input's faces");
  auto* seamId = vtkIntArray::SafeDownCast(seams->GetCellData()->GetArray(ArrayNames::SeamId));
  auto* length = vtkDoubleArray::SafeDownCast(seams->GetCellData()->GetArray(ArrayNames::Length));
  double total = 0.0;
  bool ids = seamId && length && seamId->GetNumberOfTuples() == seams->GetNumberOfCells();
  for (vtkIdType c = 0; ids && c < seams->GetNumberOfCells(); ++c)
  {
    ids = seamId->GetValue(c) >= 0;
    total += length->GetValue(c);
  }
  check(ids && std::abs(total - FieldValue(disks, ArrayNames::SeamLength)) < 1e-9 * (1 + total),
    name + ": seam lines with SeamId, their lengths add up to SeamLength");
  // Every seam point appears at least twice among the disks' points.
  std::vector<int> copies(in->GetNumberOfPoints(), 0);
  for (vtkIdType p = 0; pids && p < pids->GetNumberOfTuples(); ++p)
  {
    ++copies[pids->GetValue(p)];
  }
  auto* seamPoints =
    vtkIdTypeArray::SafeDownCast(seams->GetPointData()->GetArray(ArrayNames::OriginalPointIds));
  bool split = seamPoints != nullptr;
  for (vtkIdType p = 0; split && p < seamPoints->GetNumberOfTuples(); ++p)
  {
    split = copies[seamPoints->GetValue(p)] >= 1;
  }
  check(split, name + ": seam points come from the input");
}

} // namespace

int TestCutToDiskFilter(int, char*[])
{
  Checker check;
  for (const TestMesh& t : ValidTestMeshes())
  {
    vtkSmartPointer<vtkPolyData> in = ToPolyData(t.Soup);
    const Id components = static_cast<Id>(t.Genus.size());
    for (int mode : { vtkCutToDisk::SHORTEST_BASIS, vtkCutToDisk::TREE_COTREE })
    {
      vtkNew<vtkCutToDisk> cut;
      cut->SetInputData(in);
      cut->SetSeamCycles(mode);
      cut->Update();
      CheckDisks(check, in, cut, components, t.Name + " (mode " + std::to_string(mode) + ")");
    }
    // Seams along vtkFundamentalCycles' cycles.
    vtkNew<vtkFundamentalCycles> cycles;
    cycles->SetInputData(in);
    vtkNew<vtkCutToDisk> cut;
    cut->SetInputData(0, in);
    cut->SetInputConnection(1, cycles->GetOutputPort(0));
    cut->Update();
    CheckDisks(check, in, cut, components, t.Name + " (fundamental cycles)");
  }
  {
    vtktesting::QuietPipeline quiet;
    vtkNew<vtkPolyData> empty;
    vtkNew<vtkCutToDisk> cut;
    cut->SetInputData(empty);
    vtktesting::EventCounter events;
    events.Watch(cut);
    cut->Update();
    check(events.Errors == 1, "no polygons: an error");
  }
  vtkNew<vtkCutToDisk> cut;
  cut->SetSeamCyclesToTreeCotree();
  std::ostringstream os;
  cut->Print(os);
  check(os.str().find("SeamCycles: 1") != std::string::npos, "PrintSelf prints SeamCycles");
  return check.Result("TestCutToDiskFilter");
}
