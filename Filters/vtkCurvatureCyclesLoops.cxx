// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvatureCyclesLoops.h"

#include "ArrayNames.h"
#include "vtkCurvatureCyclesConversion.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <algorithm>

namespace curvaturecycles
{

void FillLoopInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
}

bool LoopFilterInputs(vtkAlgorithm* self, vtkInformationVector** inputVector, bool cyclesPort,
  const char* noPolygons, LoopInputs& inputs, int& status)
{
  status = 0;
  inputs.Surface = vtkPolyData::GetData(inputVector[0], 0);
  inputs.Cycles = cyclesPort && inputVector[1]->GetNumberOfInformationObjects() > 0
    ? vtkPolyData::GetData(inputVector[1], 0)
    : nullptr;
  if (inputs.Surface == nullptr)
  {
    vtkErrorWithObjectMacro(
      self, << "Connect a surface (vtkPolyData with polygons) to input port 0.");
    return false;
  }
  status = 1;
  if (!UseWholeSurfaces(self, { &inputs.Surface, &inputs.Cycles }, inputs.Gathered, status))
  {
    return false;
  }
  // Cycles name points of the surface they were computed on: repair it the same way.
  inputs.Prepared = PrepareInput(
    inputs.Surface, inputs.Cycles != nullptr ? RepairsOfCycles(inputs.Cycles) : PrepareOptions());
  if (inputs.Prepared.Surface.Soup.NumberOfFaces() == 0)
  {
    vtkErrorWithObjectMacro(self, << noPolygons);
    status = 0;
    return false;
  }
  // Invalid components (non-manifold, non-orientable, non-finite) are errors, as in
  // vtkFundamentalCycles: the others are processed, and the request fails when none is valid.
  ReportMessages(self, SurfaceMessages(inputs.Prepared, OptionNames()));
  const std::vector<ComponentInfo>& components = inputs.Prepared.Surface.Mesh.Components;
  if (std::none_of(
        components.begin(), components.end(), [](const ComponentInfo& c) { return c.Valid(); }))
  {
    status = 0;
    return false;
  }
  return true;
}

void WriteLoops(const PreparedInput& prepared, const std::vector<Cycle>& loops, vtkPolyData* out)
{
  WriteCyclePolylines(prepared.Surface, loops, prepared.Input, false, out);
}

void AddIntMatrix(vtkFieldData* fd, const char* name, const std::vector<int>& m, vtkIdType n)
{
  auto array = NamedArray<vtkIntArray>(name, n > 0 ? static_cast<int>(n) : 1);
  array->SetNumberOfTuples(n);
  for (vtkIdType k = 0; k < n * n; ++k)
  {
    array->SetValue(k, m[k]);
  }
  fd->AddArray(array);
}

void AddStrings(vtkFieldData* fd, const char* name, const std::vector<std::string>& values)
{
  vtkNew<vtkStringArray> array;
  array->SetName(name);
  for (const std::string& v : values)
  {
    if (!v.empty())
    {
      array->InsertNextValue(v);
    }
  }
  fd->AddArray(array);
}

void AddIdValue(vtkFieldData* fd, const char* name, vtkIdType value)
{
  auto array = NamedArray<vtkIdTypeArray>(name);
  array->InsertNextValue(value);
  fd->AddArray(array);
}

void AddDoubleValue(vtkFieldData* fd, const char* name, double value)
{
  auto array = NamedArray<vtkDoubleArray>(name);
  array->InsertNextValue(value);
  fd->AddArray(array);
}

void WriteSurgerySurface(
  const PreparedInput& prepared, const SurgeryResult& surgery, vtkPolyData* out)
{
  vtkPolyData* input = prepared.Input;
  const PreparedSurface& pm = prepared.Surface;
  const PolygonSoup& soup = surgery.Soup;
  const vtkIdType np = soup.NumberOfPoints(), nf = soup.NumberOfFaces();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(np);
  auto origPoints = NamedArray<vtkIdTypeArray>(ArrayNames::OriginalPointIds);
  origPoints->SetNumberOfTuples(np);
  vtkPointData* outPd = out->GetPointData();
  outPd->CopyAllocate(input->GetPointData(), np);
  for (vtkIdType p = 0; p < np; ++p)
  {
    points->SetPoint(p, &soup.Points[3 * static_cast<size_t>(p)]);
    const Id src = surgery.PointSource[p];
    const vtkIdType in = src == NoId ? -1 : pm.InputPoint[src];
    origPoints->SetValue(p, in);
    if (in >= 0)
    {
      outPd->CopyData(input->GetPointData(), in, p);
    }
    else
    {
      outPd->NullData(p);
    }
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(nf, static_cast<vtkIdType>(soup.Connectivity.size()));
  auto origCells = NamedArray<vtkIdTypeArray>(ArrayNames::OriginalCellIds);
  origCells->SetNumberOfTuples(nf);
  vtkCellData* outCd = out->GetCellData();
  outCd->CopyAllocate(input->GetCellData(), nf);
  std::vector<vtkIdType> ids;
  for (vtkIdType f = 0; f < nf; ++f)
  {
    ids.assign(
      soup.Connectivity.begin() + soup.Offsets[f], soup.Connectivity.begin() + soup.Offsets[f + 1]);
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    const Id src = surgery.FaceSource[f];
    const vtkIdType in = src == NoId ? -1 : prepared.Conversion.FaceCell[src];
    origCells->SetValue(f, in);
    if (in >= 0)
    {
      outCd->CopyData(input->GetCellData(), in, f);
    }
    else
    {
      outCd->NullData(f);
    }
  }
  out->SetPoints(points);
  out->SetPolys(polys);
  outPd->AddArray(origPoints);
  outCd->AddArray(origCells);
}

} // namespace curvaturecycles
