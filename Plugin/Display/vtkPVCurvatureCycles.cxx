// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVCurvatureCycles.h"

#include "ArrayNames.h" // Filters/Core, header only: no link to the core

#include <vtkCellData.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

namespace ArrayNames = curvaturecycles::ArrayNames;

vtkStandardNewMacro(vtkPVCurvatureCycles);

void vtkPVCurvatureCycles::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

int vtkPVCurvatureCycles::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestData(request, inputVector, outputVector))
  {
    return 0;
  }
  // Paired or merged cycles are coloured by pair, a single unpaired set by cycle (as Cycle
  // Pairing's and Fundamental Cycles' outputs). SetActiveScalars is a no-op when the array
  // is missing.
  vtkCellData* cycles = vtkPolyData::GetData(outputVector, 0)->GetCellData();
  cycles->SetActiveScalars(
    cycles->HasArray(ArrayNames::PairId) ? ArrayNames::PairId : ArrayNames::CycleId);
  vtkPolyData::GetData(outputVector, 1)->GetCellData()->SetActiveScalars(ArrayNames::EdgeRole);
  return 1;
}
