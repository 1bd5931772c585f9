// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHandleTunnelLoops
 * @brief   tell handle loops from tunnel loops by linking numbers; or find g of each
 *
 * The paper (Diaz-Gutierrez, Eppstein, Gopi, Sec. 1 and 4) notes that its cycles cannot be
 * told apart as handles or tunnels without the space around the surface. This filter looks
 * at it (Dey, Li, Sun 2007): on a closed, embedded component with inside I and outside O, a
 * handle loop is trivial in H1(I) and not in H1(O) (a ring around a mug's handle), a tunnel
 * loop the reverse (a loop around a donut's hole), a mixed loop neither. Each loop is
 * pushed off the surface to both sides and its exact integer linking numbers with the
 * push-offs of a homology basis decide (curvaturecycles::ClassifyLoops, HandleTunnel.h).
 *
 * Input port 0: the surface (polygons). Optional port 1: a cycle set of that surface (the
 * Cycles output of vtkFundamentalCycles, or any closed polylines along its edges with point
 * data vtkOriginalPointIds). With port 1 the output is those cycles with cell data LoopType
 * (0 handle, 1 tunnel, 2 mixed, 3 trivial, -1 unclassified); without it the filter computes
 * a short handle-and-tunnel basis, g handle loops and g tunnel loops per closed component
 * (curvaturecycles::ComputeHandleTunnelLoops, Surgery.h: the typed greedy over the sigma(x,
 * e) loops of the reference basis' vertices, classified shortest first, equal in total
 * length to an independent typed greedy over every vertex's loops on the test surfaces,
 * each root keeping only its own typed greedy basis; where that stream is too large, more
 * than about 8 million vertex visits, the same greedy from a net of roots along the
 * shortest basis cycles when it is shorter than the fallback; the fallback, also where no
 * stream has a loop of a type, is the shortest basis filtered by type with the missing
 * types searched directly), output as
 * polylines with point data vtkOriginalPointIds and cell data LoopType, Component, Length.
 * Field data: LinkingMatrix (lk(c_i-, c_j+) of the output loops, n tuples of n values) and
 * LoopProblems (one string per component that got no labels: bounded, self-intersecting,
 * not manifold, or a check that failed). No label is ever guessed.
 *
 * Cost: one pass over the faces for the orientation and the nearby triangles, a
 * self-intersection search over a grid (CheckEmbedding, O(n)), linking numbers of the loops
 * after shortening (typically a few thousand Gauss terms).
 *
 * @sa vtkFundamentalCycles vtkRemoveSmallHandles vtkCutToDisk
 */
#ifndef vtkHandleTunnelLoops_h
#define vtkHandleTunnelLoops_h

#include "CurvatureCyclesFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class CURVATURECYCLESFILTERS_EXPORT vtkHandleTunnelLoops : public vtkPolyDataAlgorithm
{
public:
  static vtkHandleTunnelLoops* New();
  vtkTypeMacro(vtkHandleTunnelLoops, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Convenience: the surface (port 0) and the optional cycle set (port 1). */
  void SetSurfaceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void SetCyclesConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  ///@}

  ///@{
  /** Push-off distance as a fraction of the shortest edge at a vertex (times the margin of
   * its normal over its faces). Default 0.1. */
  vtkSetClampMacro(OffsetFraction, double, 1e-6, 0.5);
  vtkGetMacro(OffsetFraction, double);
  ///@}

  ///@{
  /** At most this fraction of the distance from a cycle edge to the nearest face not
   * adjacent to it, so a push-off never crosses another sheet. Default 0.5. */
  vtkSetClampMacro(ClearanceFraction, double, 1e-6, 0.99);
  vtkGetMacro(ClearanceFraction, double);
  ///@}

  ///@{
  /** Refuse a component whose Gauss sums are further than this from integers. Default 0.1. */
  vtkSetClampMacro(RoundingTolerance, double, 1e-9, 0.49);
  vtkGetMacro(RoundingTolerance, double);
  ///@}

  ///@{
  /** Search every closed component for self-intersections and refuse those that have
   * some (they have no inside). Off trusts the input and saves an O(n) search. Default on. */
  vtkSetMacro(CheckEmbedding, bool);
  vtkGetMacro(CheckEmbedding, bool);
  vtkBooleanMacro(CheckEmbedding, bool);
  ///@}

protected:
  vtkHandleTunnelLoops();
  ~vtkHandleTunnelLoops() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkHandleTunnelLoops(const vtkHandleTunnelLoops&) = delete;
  void operator=(const vtkHandleTunnelLoops&) = delete;

  // Defaults: the constructor copies them from curvaturecycles::LinkingOptions.
  double OffsetFraction;
  double ClearanceFraction;
  double RoundingTolerance;
  bool CheckEmbedding;
};

#endif
