// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvatureEdgeWeights
 * @brief   weight every polygon side by its angle to a line field (paper section 5)
 *
 * Input: a vtkPolyData with a 3-component point field, normally the output of
 * vtkCurvatureFrame. The field is input array 0 (SetInputArrayToProcess(0, ...)); SetDirection
 * points it at `MinCurvatureDirection` (Minimum, the default) or `MaxCurvatureDirection`
 * (Maximum); call SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
 * name) after it to use any other field. Points with a non-zero value of input array 1
 * (default the point array `Singular`; absent = none) are hubs.
 *
 * Weight of the side from point a to point b (Sec. 5): the mean over a and b of the angle
 * between the segment and the field there, sign-insensitive, in [0, pi/2]; sides touching a
 * hub get HubWeight (default 0: highest priority, so twirls become hubs of the spanning
 * tree); LengthWeight > 0 adds LengthWeight * length / mean side length. Lower weight =
 * preferred by vtkFundamentalCycles' minimum spanning tree. Sides that cannot be measured
 * (zero length, non-finite data) get pi/2 and one warning with the count and first cell.
 *
 * Output port 0: the input with the cell array `EdgeWeights` that vtkFundamentalCycles
 * reads: as many components as the largest polygon; component i of polygon c weights the
 * side from its point i to point i+1 (the last used component its closing side); unused
 * components, verts, lines and triangle strips hold 0 (a strip has no per-side slot: run
 * vtkTriangleFilter first to weight strips on port 0).
 * Output port 1: one line per undirected edge (strips included) over the input points, with
 * the input point data and the cell data `EdgeWeight`, to show the weights like the
 * paper's Fig. 7 (middle).
 *
 * Cost: O(n) for n corners, plus O(n log n) to list the edges of port 1.
 *
 * Under MPI (more than one process in the global vtkMultiProcessController) each rank
 * weights its own piece: a side needs the field at its two ends, which vtkCurvatureFrame
 * made equal to the serial values at every point of the piece's faces. Port 1 then lists
 * the piece's edges (an edge between two pieces on both ranks). With LengthWeight > 0 the
 * mean side length is that of the whole surface (summed over the ranks, collective).
 * @sa vtkCurvatureFrame vtkFundamentalCycles
 */
#ifndef vtkCurvatureEdgeWeights_h
#define vtkCurvatureEdgeWeights_h

#include "CurvatureCyclesFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for DescribeMissingField

class vtkDataArray;

class CURVATURECYCLESFILTERS_EXPORT vtkCurvatureEdgeWeights : public vtkPolyDataAlgorithm
{
public:
  static vtkCurvatureEdgeWeights* New();
  vtkTypeMacro(vtkCurvatureEdgeWeights, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Directions
  {
    MINIMUM = 0,
    MAXIMUM = 1,
    NEARER = 2
  };

  ///@{
  /**
   * Which curvature field the weights follow: Minimum (MinCurvatureDirection, default) or
   * Maximum (MaxCurvatureDirection); or Nearer, the curvature-aware metric of issue 12: per
   * end a x (angle to the nearer of the two directions, in the tangent plane) + (1 - a) x
   * pi/8, a = | |k2| - |k1| | / (|k1| + |k2|) from the point arrays MinCurvature and
   * MaxCurvature, averaged over the two ends, in [0, pi/4] (no hubs: UseHubs and HubWeight
   * are not used; LengthWeight neither). With vtkFundamentalCycles' shortest basis and its
   * weighted metric length x (0.1 + weight) it gives the curvature-aware shortest basis
   * (Testing/Benchmarks/README.md, "Curvature-aware bases"). Setting it re-selects input
   * array 0 (Nearer: MinCurvatureDirection).
   *
   * Nearer reads both directions by name, MinCurvatureDirection and MaxCurvatureDirection
   * (with MinCurvature and MaxCurvature), and so does not follow a field chosen by
   * SetInputArrayToProcess(0, ...): when input array 0 selects anything but
   * MinCurvatureDirection (say MaxCurvatureDirection, set after SetDirectionToNearer()),
   * the request fails with an error that says so, instead of weights the caller did not ask
   * for. Call SetDirectionToNearer() last.
   */
  void SetDirection(int direction);
  vtkGetMacro(Direction, int);
  void SetDirectionToMinimum() { this->SetDirection(MINIMUM); }
  void SetDirectionToMaximum() { this->SetDirection(MAXIMUM); }
  void SetDirectionToNearer() { this->SetDirection(NEARER); }
  const char* GetDirectionAsString();
  ///@}

  ///@{
  /** Give sides at Singular points HubWeight (Sec. 5 hubs). Default on. */
  vtkSetMacro(UseHubs, bool);
  vtkGetMacro(UseHubs, bool);
  vtkBooleanMacro(UseHubs, bool);
  ///@}

  ///@{
  /** Weight of hub sides, in [0, pi/2]. Default 0 (before every measured side). */
  vtkSetClampMacro(HubWeight, double, 0.0, 1.5707963267948966);
  vtkGetMacro(HubWeight, double);
  ///@}

  ///@{
  /** Factor of the added length term length / mean side length. Default 0 (angle only). */
  vtkSetClampMacro(LengthWeight, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(LengthWeight, double);
  ///@}

protected:
  vtkCurvatureEdgeWeights();
  ~vtkCurvatureEdgeWeights() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /** The error for a missing or malformed field, naming the array input 0 selects. */
  std::string DescribeMissingField(vtkDataArray* field, vtkIdType numberOfPoints);

  /** Direction Nearer: empty when input array 0 selects MinCurvatureDirection (what Nearer
   * reads), else the error that says what it selects and how to fix it. */
  std::string DescribeNearerSelection(vtkPolyData* input);

private:
  vtkCurvatureEdgeWeights(const vtkCurvatureEdgeWeights&) = delete;
  void operator=(const vtkCurvatureEdgeWeights&) = delete;

  int Direction = MINIMUM; // the filter's own: which array of vtkCurvatureFrame to follow
  // Defaults: the constructor copies them from curvaturecycles::EdgeWeightOptions, where
  // they are written once.
  bool UseHubs;
  double HubWeight;
  double LengthWeight;
};

#endif
