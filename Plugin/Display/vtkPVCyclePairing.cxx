// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVCyclePairing.h"

#include "ArrayNames.h" // Filters/Core, header only: no link to the core

#include <vtkCellData.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

namespace ArrayNames = curvaturecycles::ArrayNames;

vtkStandardNewMacro(vtkPVCyclePairing);

void vtkPVCyclePairing::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

int vtkPVCyclePairing::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestData(request, inputVector, outputVector))
  {
    return 0;
  }
  // A no-op when the array is missing (an empty output after an error).
  vtkPolyData::GetData(outputVector, 0)->GetCellData()->SetActiveScalars(ArrayNames::PairId);
  return 1;
}
