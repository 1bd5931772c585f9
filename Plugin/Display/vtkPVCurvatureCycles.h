// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPVCurvatureCycles
 * @brief   vtkCurvatureCycles for ParaView: the cycles carry PairId (or CycleId) as active
 * scalars
 *
 * The proxy Curvature Cycles (all steps) of the ParaView plugin creates this class. It
 * computes what vtkCurvatureCycles computes and then marks, on port 0, the cell array PairId
 * as the active scalars (paired or merged cycles), or CycleId when the cycles are a single
 * unpaired set, and EdgeRole on port 1, so that ParaView colours the cycles as it colours
 * those of Cycle Pairing and Fundamental Cycles on Apply (see vtkPVFundamentalCycles for why
 * this cannot be said in the server-manager XML). Nothing else differs.
 *
 * @sa vtkCurvatureCycles vtkPVCyclePairing vtkPVFundamentalCycles
 */
#ifndef vtkPVCurvatureCycles_h
#define vtkPVCurvatureCycles_h

#include "CurvatureCyclesParaViewDisplayModule.h" // for export macro
#include "vtkCurvatureCycles.h"

class CURVATURECYCLESPARAVIEWDISPLAY_EXPORT vtkPVCurvatureCycles : public vtkCurvatureCycles
{
public:
  static vtkPVCurvatureCycles* New();
  vtkTypeMacro(vtkPVCurvatureCycles, vtkCurvatureCycles);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkPVCurvatureCycles() = default;
  ~vtkPVCurvatureCycles() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkPVCurvatureCycles(const vtkPVCurvatureCycles&) = delete;
  void operator=(const vtkPVCurvatureCycles&) = delete;
};

#endif
