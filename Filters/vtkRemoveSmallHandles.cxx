// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRemoveSmallHandles.h"

#include "ArrayNames.h"
#include "Parallel/vtkCurvatureCyclesParallel.h"
#include "Surgery.h"
#include "vtkCurvatureCyclesConversion.h"
#include "vtkCurvatureCyclesLoops.h"
#include "vtkCurvatureCyclesStages.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <sstream>

vtkStandardNewMacro(vtkRemoveSmallHandles);

using namespace curvaturecycles;

static_assert(
  vtkRemoveSmallHandles::HANDLES_AND_TUNNELS == static_cast<int>(LoopKinds::HandlesAndTunnels),
  "enum matches the core");
static_assert(
  vtkRemoveSmallHandles::HANDLES == static_cast<int>(LoopKinds::Handles), "enum matches the core");
static_assert(
  vtkRemoveSmallHandles::TUNNELS == static_cast<int>(LoopKinds::Tunnels), "enum matches the core");

namespace
{

/** Port 1: the loops cut, as closed polylines on the input's points. */
void WriteRemovedLoops(
  const PreparedInput& prepared, const std::vector<RemovedLoop>& removed, vtkPolyData* out)
{
  vtkPolyData* input = prepared.Input;
  Polylines poly;
  auto origIds = NamedArray<vtkIdTypeArray>(ArrayNames::OriginalPointIds);
  auto type = NamedArray<vtkIntArray>(ArrayNames::LoopType);
  auto length = NamedArray<vtkDoubleArray>(ArrayNames::Length);
  for (const RemovedLoop& l : removed)
  {
    const vtkIdType first = poly.Points->GetNumberOfPoints();
    poly.Lines->InsertNextCell(static_cast<vtkIdType>(l.InputPoints.size()) + 1);
    for (Id p : l.InputPoints)
    {
      const vtkIdType in = prepared.Surface.InputPoint[p];
      poly.Lines->InsertCellPoint(poly.Points->InsertNextPoint(input->GetPoint(in)));
      origIds->InsertNextValue(in);
    }
    poly.Lines->InsertCellPoint(first);
    type->InsertNextValue(static_cast<int>(l.Type));
    length->InsertNextValue(l.Length);
  }
  poly.SetOn(out);
  out->GetPointData()->AddArray(origIds);
  out->GetCellData()->AddArray(type);
  out->GetCellData()->AddArray(length);
  out->GetCellData()->SetActiveScalars(ArrayNames::LoopType);
}

} // namespace

vtkRemoveSmallHandles::vtkRemoveSmallHandles()
{
  const HandleRemovalOptions defaults;
  const LinkingOptions linking;
  this->MaximumLoopLength = defaults.MaximumLoopLength;
  this->LoopKinds = static_cast<int>(defaults.Kinds);
  this->Separation = defaults.Separation;
  this->CheckEmbedding = linking.CheckEmbedding;
  this->SetNumberOfOutputPorts(2);
}

vtkRemoveSmallHandles::~vtkRemoveSmallHandles() = default;

int vtkRemoveSmallHandles::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* loops = vtkPolyData::GetData(outputVector, 1);
  if (!(this->MaximumLoopLength > 0.0))
  {
    vtkErrorMacro(<< "Set MaximumLoopLength (> 0): loops shorter than it are cut. A tenth of "
                     "the surface's size is a start; the loops of real features are longer.");
    return 0;
  }
  LoopInputs inputs;
  int status = 0;
  if (output == nullptr || loops == nullptr ||
    !LoopFilterInputs(this, inputVector, false, "The input has no polygons.", inputs, status))
  {
    return status;
  }
  const PreparedInput& prepared = inputs.Prepared;
  HandleRemovalOptions options;
  options.MaximumLoopLength = this->MaximumLoopLength;
  options.Kinds = static_cast<curvaturecycles::LoopKinds>(this->LoopKinds);
  options.Separation = this->Separation;
  options.Linking.CheckEmbedding = this->CheckEmbedding;
  options.Linking.For = SMPFor;
  const HandleRemovalResult result = RemoveSmallHandles(prepared.Surface.Soup, options);
  if (!result.Verified)
  {
    std::ostringstream why;
    for (const std::string& p : result.Problems)
    {
      why << " " << p << ".";
    }
    vtkErrorMacro(<< "Handle removal could not be verified (the genus did not drop by the "
                     "number of loops cut):"
                  << why.str());
    return 0;
  }
  WriteSurgerySurface(prepared, result.Surface, output);
  WriteRemovedLoops(prepared, result.Removed, loops);
  vtkFieldData* fd = output->GetFieldData();
  AddIdValue(fd, ArrayNames::RemovedLoops, static_cast<vtkIdType>(result.Removed.size()));
  AddIdValue(fd, ArrayNames::GenusBefore, result.GenusBefore);
  AddIdValue(fd, ArrayNames::GenusAfter, result.GenusAfter);
  AddStrings(fd, ArrayNames::LoopProblems, result.Problems);
  if (!result.Problems.empty())
  {
    std::ostringstream why;
    for (size_t k = 0; k < result.Problems.size(); ++k)
    {
      why << (k ? "; " : "") << result.Problems[k];
    }
    vtkWarningMacro(<< "Some components were left alone: " << why.str() << ".");
  }
  return 1;
}

void vtkRemoveSmallHandles::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumLoopLength: " << this->MaximumLoopLength << "\n";
  os << indent << "LoopKinds: " << this->LoopKinds << "\n";
  os << indent << "Separation: " << this->Separation << "\n";
  os << indent << "CheckEmbedding: " << this->CheckEmbedding << "\n";
}
