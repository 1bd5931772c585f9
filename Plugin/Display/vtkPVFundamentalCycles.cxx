// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVFundamentalCycles.h"

#include "ArrayNames.h" // Filters/Core, header only: no link to the core

#include <vtkCellData.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

namespace ArrayNames = curvaturecycles::ArrayNames;

vtkStandardNewMacro(vtkPVFundamentalCycles);

void vtkPVFundamentalCycles::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

int vtkPVFundamentalCycles::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestData(request, inputVector, outputVector))
  {
    return 0;
  }
  // SetActiveScalars is a no-op when the array is missing (an empty output after an error).
  vtkPolyData::GetData(outputVector, 0)->GetCellData()->SetActiveScalars(ArrayNames::CycleId);
  vtkPolyData::GetData(outputVector, 1)->GetCellData()->SetActiveScalars(ArrayNames::EdgeRole);
  return 1;
}
