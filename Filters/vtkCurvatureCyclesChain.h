// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkCurvatureCyclesChain.h
 * @brief Private helper: the whole chain (frame, weights, cycles, pairing) on a surface
 * prepared once.
 *
 * What vtkCurvatureFrame -> vtkCurvatureEdgeWeights -> vtkFundamentalCycles ->
 * vtkCyclePairing compute in a pipeline, run here on ONE PreparedInput: the surface is
 * converted and repaired once, the frame and the weights (Sec. 5) are computed on the
 * prepared soup and handed to Sec. 3 as core arrays (no round trip through cell arrays),
 * both cycle sets of a merge share the half-edge mesh, and Sec. 4 pairs the core cycles on
 * that same mesh. The outputs are the filters' outputs, array for array. The command line
 * runs it; an all-in-one filter can too.
 */
#ifndef vtkCurvatureCyclesChain_h
#define vtkCurvatureCyclesChain_h

#include "CombinedBasis.h"                // for CombinedBasisOptions
#include "CurvatureCyclesFiltersModule.h" // for export macro
#include "PipelineOptions.h"
#include "vtkCurvatureCyclesStages.h"

#include <vtkSmartPointer.h>

namespace curvaturecycles
{

/** Every parameter of the chain: the core's option structs (their defaults are the
 * filters' defaults) and which sets to compute. These defaults are the command line's (no
 * field, one set); the recommended run, the all-in-one filter's, is PipelineOptions'. */
struct ChainOptions
{
  PrepareOptions Prepare;
  CurvatureFrameOptions Frame;
  EdgeWeightOptions Weights;
  FundamentalCycleOptions Cycles;
  /** The basis method of every set (CycleBasis.h): the paper's or the shortest basis. */
  CycleBasisOptions Basis;
  /** The first set by the greedy over the Euclidean and the nearer-metric candidates
   * (CombinedBasis.h) instead of Basis' method: needs Weighting Nearer, no second set.
   * --curvature runs it; its shortest bases take Basis.Shortest and the Cycles' epsilon. */
  bool CombinedSelection = false;
  CombinedBasisOptions Combined;
  CycleMergeOptions Merge;
  /** The line field that weights the edges (Sec. 5); None: the surface's own EdgeWeights
   * cell array if it has one, else Cycles.Weights, as vtkFundamentalCycles does. */
  using Field = WeightField;
  Field Weighting = Field::None;
  /** A second set merged with the first (Sec. 4.2): the other curvature field (the paper's
   * min + max merge; Weighting must be Minimum or Maximum), or the Euclidean shortest-path
   * tree's cycles (short partners of every class). */
  using Second = SecondSetKind;
  Second SecondSet = Second::None;
  /** Pair the cycles of a single set (Sec. 4.1). */
  bool Pair = false;
  /** Make the decomposition of the first set (vtkFundamentalCycles' port 1: one line per
   * mesh edge, as big as the surface): off when nobody reads it. */
  bool Decomposition = true;
  /** The root as the front end gave it (-1: none), for the message when it names no point;
   * Cycles.RootPoint is set from it. */
  long long RootPoint = -1;
};

/** What the chain made: vtkFundamentalCycles' and vtkCyclePairing's outputs. */
struct ChainResult
{
  /** False when nothing could be computed: no polygons, no usable face, no valid
   * component; Failure then says why (Messages.Errors has it first). */
  bool Computed = false;
  std::string Failure;
  StageMessages Messages;              ///< in the order the pipeline would emit them, each once
  vtkSmartPointer<vtkPolyData> Cycles; ///< the (first) set: vtkFundamentalCycles port 0
  vtkSmartPointer<vtkPolyData> Decomposition; ///< its port 1
  vtkSmartPointer<vtkPolyData> SecondCycles;  ///< the second set, when asked
  /** The final cycles: the paired or merged set (vtkCyclePairing), else Cycles. */
  vtkSmartPointer<vtkPolyData> Result;
  /** Every stage as it ran (StageNames: convert, connectivity, frame, smoothing, weights,
   * tree, cograph, lengths, selection, extraction, output, pairing or merge; the second
   * set's with the suffix " (second set)"). */
  StageTimes Times;
};

/** Runs the chain on `input`; messages name the options as `names` says. The
 * decomposition is made when options.Decomposition is on. */
CURVATURECYCLESFILTERS_EXPORT ChainResult RunChain(
  vtkPolyData* input, const ChainOptions& options, const OptionNames& names);

} // namespace curvaturecycles

#endif
