// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkCurvatureCyclesLoops.h
 * @brief Private helpers of the loop filters (vtkHandleTunnelLoops, vtkRemoveSmallHandles,
 * vtkCutToDisk): their shared input preamble, and loops and surgery results of the core back
 * to vtkPolyData.
 */
#ifndef vtkCurvatureCyclesLoops_h
#define vtkCurvatureCyclesLoops_h

#include "FundamentalCycles.h"
#include "Parallel/vtkCurvatureCyclesParallel.h"
#include "Surgery.h"
#include "vtkCurvatureCyclesStages.h"

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkFieldData;
class vtkInformation;
class vtkInformationVector;
class vtkPolyData;

namespace curvaturecycles
{

/** The inputs of a loop filter, gathered and prepared (LoopFilterInputs). */
struct LoopInputs
{
  vtkPolyData* Surface = nullptr; ///< port 0, the whole surface after the gather
  vtkPolyData* Cycles = nullptr;  ///< optional port 1 (null: none connected, or no port 1)
  GatheredSurfaces Gathered;      ///< keeps the gathered copies alive
  /** Surface prepared (PrepareSurface) as the cycles' surface was (RepairsOfCycles), or
   * with the default repairs when there are no cycles. */
  PreparedInput Prepared;
};

/** Port information of a loop filter: polydata; port 1, when there is one, optional. */
void FillLoopInputPortInformation(int port, vtkInformation* info);

/**
 * The preamble the loop filters share: the surface of port 0 and the optional cycles of
 * port 1 (when `cyclesPort`), the one gather (UseWholeSurfaces), PrepareInput, the
 * preparation's errors (invalid components) and warnings on `self`. False when
 * RequestData should return `status` now: another rank's job (1), no surface or no polygons
 * (0, an error on `self`; `noPolygons` says why a surface is needed), no valid component (0,
 * the error says why).
 */
bool LoopFilterInputs(vtkAlgorithm* self, vtkInformationVector** inputVector, bool cyclesPort,
  const char* noPolygons, LoopInputs& inputs, int& status);

/** Closed polylines of the loops (own points, the first repeated at the end), point data
 * vtkOriginalPointIds and the input's point data, cell data CycleId, Component, EdgeCount,
 * Length. */
void WriteLoops(const PreparedInput& prepared, const std::vector<Cycle>& loops, vtkPolyData* out);

/** n tuples of n components (an int matrix in field data). */
void AddIntMatrix(vtkFieldData* fd, const char* name, const std::vector<int>& m, vtkIdType n);

/** A string array in field data (empty strings skipped). */
void AddStrings(vtkFieldData* fd, const char* name, const std::vector<std::string>& values);

/** One value in field data. */
void AddIdValue(vtkFieldData* fd, const char* name, vtkIdType value);
void AddDoubleValue(vtkFieldData* fd, const char* name, double value);

/**
 * A surface made by surgery from `prepared`: its points (point data copied from the input
 * point each comes from, vtkOriginalPointIds, -1 for new points), its polygons (cell data
 * copied from the input cell, vtkOriginalCellIds, -1 for new cells).
 */
void WriteSurgerySurface(
  const PreparedInput& prepared, const SurgeryResult& surgery, vtkPolyData* out);

} // namespace curvaturecycles

#endif
