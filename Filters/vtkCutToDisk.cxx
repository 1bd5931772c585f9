// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCutToDisk.h"

#include "ArrayNames.h"
#include "Parallel/vtkCurvatureCyclesParallel.h"
#include "ShortestBasis.h"
#include "Surgery.h"
#include "vtkCurvatureCyclesConversion.h"
#include "vtkCurvatureCyclesLoops.h"
#include "vtkCurvatureCyclesStages.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <sstream>

vtkStandardNewMacro(vtkCutToDisk);

using namespace curvaturecycles;

namespace
{

/** Port 1: one line per seam edge on the input's points, SeamId and Length. */
void WriteSeams(const PreparedInput& prepared, const CutToDiskResult& cut, vtkPolyData* out)
{
  const SurfaceMesh& mesh = prepared.Surface.Mesh;
  vtkPolyData* input = prepared.Input;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  auto origIds = NamedArray<vtkIdTypeArray>(ArrayNames::OriginalPointIds);
  std::vector<vtkIdType> local(mesh.NumberOfPoints, -1);
  const auto point = [&](Id v)
  {
    if (local[v] < 0)
    {
      local[v] = points->InsertNextPoint(&mesh.Points[3 * static_cast<size_t>(v)]);
      origIds->InsertNextValue(prepared.Surface.InputPoint[v]);
    }
    return local[v];
  };
  vtkNew<vtkCellArray> lines;
  auto seamId = NamedArray<vtkIntArray>(ArrayNames::SeamId);
  auto length = NamedArray<vtkDoubleArray>(ArrayNames::Length);
  for (size_t k = 0; k < cut.SeamEdges.size(); ++k)
  {
    const Id e = cut.SeamEdges[k];
    const vtkIdType ids[2] = { point(mesh.EdgeVertices[e][0]), point(mesh.EdgeVertices[e][1]) };
    lines->InsertNextCell(2, ids);
    seamId->InsertNextValue(cut.SeamId[k]);
    length->InsertNextValue(mesh.EdgeLength(e));
  }
  (void)input;
  out->SetPoints(points);
  out->SetLines(lines);
  out->GetPointData()->AddArray(origIds);
  out->GetCellData()->AddArray(seamId);
  out->GetCellData()->AddArray(length);
  out->GetCellData()->SetActiveScalars(ArrayNames::SeamId);
}

} // namespace

vtkCutToDisk::vtkCutToDisk()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

vtkCutToDisk::~vtkCutToDisk() = default;

int vtkCutToDisk::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkCutToDisk::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* surface = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* cycles = inputVector[1]->GetNumberOfInformationObjects() > 0
    ? vtkPolyData::GetData(inputVector[1], 0)
    : nullptr;
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* seams = vtkPolyData::GetData(outputVector, 1);
  if (surface == nullptr || output == nullptr || seams == nullptr)
  {
    vtkErrorMacro(<< "Connect a surface (vtkPolyData with polygons) to input port 0.");
    return 0;
  }
  GatheredSurfaces gathered;
  int status = 1;
  if (!UseWholeSurfaces(this, { &surface, &cycles }, gathered, status))
  {
    return status;
  }
  const PreparedInput prepared =
    PrepareInput(surface, cycles != nullptr ? RepairsOfCycles(cycles) : PrepareOptions());
  const SurfaceMesh& mesh = prepared.Surface.Mesh;
  if (prepared.Surface.Soup.NumberOfFaces() == 0)
  {
    vtkErrorMacro(<< "The input has no polygons.");
    return 0;
  }
  ReportWarnings(this, SurfaceMessages(prepared, OptionNames()));
  CutGraph graph;
  if (cycles != nullptr)
  {
    std::vector<Cycle> walks;
    const std::string error = ReadCycles(mesh, cycles, 1, walks);
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
      return 0;
    }
    graph = CutGraphFromCycles(mesh, walks);
  }
  else if (this->SeamCycles == TREE_COTREE)
  {
    FundamentalCycleOptions fo;
    fo.Tree = TreeKind::BreadthFirst;
    graph = CutGraphFromTreeCotree(mesh, ComputeFundamentalCycles(mesh, {}, fo));
  }
  else
  {
    ShortestBasisOptions so;
    so.For = SMPFor;
    graph = CutGraphFromCycles(mesh, ComputeShortestBasis(mesh, {}, so).Cycles);
  }
  this->UpdateProgress(0.6);
  const CutToDiskResult cut = CutToDisk(prepared.Surface.Soup, mesh, graph);
  if (!cut.Verified)
  {
    vtkErrorMacro(<< "The cut surface is not one disk per component (an internal error).");
    return 0;
  }
  WriteSurgerySurface(prepared, cut.Surface, output);
  AddDoubleValue(output->GetFieldData(), ArrayNames::SeamLength, cut.SeamLength);
  WriteSeams(prepared, cut, seams);
  if (!cut.Problems.empty())
  {
    std::ostringstream why;
    for (size_t k = 0; k < cut.Problems.size(); ++k)
    {
      why << (k ? "; " : "") << cut.Problems[k];
    }
    vtkWarningMacro(<< why.str() << ".");
  }
  return 1;
}

void vtkCutToDisk::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SeamCycles: " << this->SeamCycles << "\n";
}
