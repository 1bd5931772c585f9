// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPVCurvatureEdgeWeights.h"

#include "ArrayNames.h" // Filters/Core, header only: no link to the core

#include <vtkDataObject.h>
#include <vtkObjectFactory.h>

namespace ArrayNames = curvaturecycles::ArrayNames;

vtkStandardNewMacro(vtkPVCurvatureEdgeWeights);

void vtkPVCurvatureEdgeWeights::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FieldArray: " << (this->FieldArray.empty() ? "(Direction's)" : this->FieldArray)
     << "\n";
}

void vtkPVCurvatureEdgeWeights::SetInputArrayToProcess(
  int idx, int port, int connection, int fieldAssociation, const char* name)
{
  if (idx == 0)
  {
    this->FieldArray = name != nullptr ? name : "";
  }
  this->Superclass::SetInputArrayToProcess(idx, port, connection, fieldAssociation, name);
}

void vtkPVCurvatureEdgeWeights::SetDirection(int direction)
{
  // The superclass re-selects input array 0 through the (virtual) SetInputArrayToProcess.
  const std::string chosen = this->FieldArray;
  this->Superclass::SetDirection(direction);
  this->FieldArray = chosen;
}

int vtkPVCurvatureEdgeWeights::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Whichever of SetDirection and the Direction Field selection came last: Nearer follows the
  // frame (its minimum direction is input array 0), the other directions the chosen array.
  std::string field = this->FieldArray;
  if (this->GetDirection() == NEARER || field.empty())
  {
    field = this->GetDirection() == MAXIMUM ? ArrayNames::MaxCurvatureDirection
                                            : ArrayNames::MinCurvatureDirection;
  }
  this->Superclass::SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, field.c_str());
  return this->Superclass::RequestData(request, inputVector, outputVector);
}
