// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVCurvatureEdgeWeights
 * @brief   vtkCurvatureEdgeWeights for ParaView: Direction and the Direction Field
 * selection in any order
 *
 * The proxy Curvature Edge Weights of the ParaView plugin creates this class. Its properties
 * Direction (SetDirection: Minimum, Maximum or Nearer) and Direction Field
 * (SetInputArrayToProcess of input array 0) both write input array 0 in the VTK class, so
 * the result would depend on the order ParaView pushes them. Here the field is resolved when
 * the filter runs: with Direction Nearer the frame's MinCurvatureDirection (Nearer reads the
 * four arrays of vtkCurvatureFrame), otherwise the array the Direction Field property names.
 * Nothing else differs: the weights are vtkCurvatureEdgeWeights'.
 *
 * @sa vtkCurvatureEdgeWeights vtkPVFundamentalCycles
 */
#ifndef vtkPVCurvatureEdgeWeights_h
#define vtkPVCurvatureEdgeWeights_h

#include "CurvatureCyclesParaViewDisplayModule.h" // for export macro
#include "vtkCurvatureEdgeWeights.h"

#include <string> // for FieldArray

class CURVATURECYCLESPARAVIEWDISPLAY_EXPORT vtkPVCurvatureEdgeWeights
  : public vtkCurvatureEdgeWeights
{
public:
  static vtkPVCurvatureEdgeWeights* New();
  vtkTypeMacro(vtkPVCurvatureEdgeWeights, vtkCurvatureEdgeWeights);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Records the array of input 0 (the Direction Field property), then selects it. */
  using Superclass::SetInputArrayToProcess;
  void SetInputArrayToProcess(
    int idx, int port, int connection, int fieldAssociation, const char* name) override;

  /** vtkCurvatureEdgeWeights::SetDirection (ParaView calls this one, the proxy's class's),
   * without taking the array it re-selects for the Direction Field property's. */
  void SetDirection(int direction);

protected:
  vtkPVCurvatureEdgeWeights() = default;
  ~vtkPVCurvatureEdgeWeights() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkPVCurvatureEdgeWeights(const vtkPVCurvatureEdgeWeights&) = delete;
  void operator=(const vtkPVCurvatureEdgeWeights&) = delete;

  std::string FieldArray; // the last array named for input 0; empty: Direction's default
};

#endif
