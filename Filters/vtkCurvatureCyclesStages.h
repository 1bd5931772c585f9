// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkCurvatureCyclesStages.h
 * @brief Private helpers: the filters' stages on a surface prepared once.
 *
 * vtkFundamentalCycles and vtkCyclePairing prepare their input with PrepareInput (the
 * core's PrepareSurface on the converted polydata), compute with the core and write their
 * outputs with the functions below. A chained run (the command line, an all-in-one filter)
 * calls the same functions on ONE PreparedInput: the repairs, the half-edge mesh and the
 * side weights are made once and handed to the frame (PreparedSurface::Soup), the weights,
 * the cycles (PreparedSurface::Mesh) and the pairing, which then accepts the cycles of a
 * repaired surface because it works on the same one.
 *
 * The messages are composed here once, in a neutral form; each front end names its own
 * options (OptionNames: the filters their properties, the command line its flags).
 */
#ifndef vtkCurvatureCyclesStages_h
#define vtkCurvatureCyclesStages_h

#include "CurvatureCyclesFiltersModule.h" // for export macro
#include "CurvatureFrame.h"
#include "CycleBasis.h"
#include "CyclePairing.h"
#include "EdgeWeighting.h"
#include "FundamentalCycles.h"
#include "PrepareSurface.h"
#include "vtkCurvatureCyclesConversion.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkPointData;
class vtkPolyData;

namespace curvaturecycles
{

/** A polydata prepared for the core once. */
struct PreparedInput
{
  vtkSmartPointer<vtkPolyData> Input; ///< as given: its point data goes to the outputs
  /** Input cell of each face (its Soup was moved into Surface: use Surface.Soup). */
  SoupConversion Conversion;
  PreparedSurface Surface;
};

/** Converts the polygons and strips of `input` and prepares them (PrepareSurface); the
 * times of both (Convert, Connectivity) are appended to `times` when given. */
CURVATURECYCLESFILTERS_EXPORT PreparedInput PrepareInput(
  vtkPolyData* input, const PrepareOptions& options, StageTimes* times = nullptr);

/** How a front end names the options its messages mention (default: the filters'). */
struct OptionNames
{
  std::string MergePoints = "MergeDuplicatePoints";
  std::string MergeTolerance = "MergeTolerance";
  std::string SplitNonManifold = "SplitNonManifold";
  std::string RootPoint = "RootPointId";
  /** What asked for the merge of two sets ("": the filter, which names its input sets). */
  std::string Merge;
  std::string SetNames[2] = { "min", "max" }; ///< the two sets a named merge merges
  /** The names of the command line: its flags. */
  static OptionNames CommandLine()
  {
    OptionNames n;
    n.MergePoints = "--merge-points";
    n.MergeTolerance = "the --merge-points tolerance";
    n.SplitNonManifold = "--split-non-manifold";
    n.RootPoint = "--root";
    return n;
  }
};

/** Messages of a stage, one sentence each. */
struct StageMessages
{
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
};

/**
 * The messages as `algorithm`'s own: each error with vtkErrorMacro, then each warning with
 * vtkWarningMacro (the class name shown is the algorithm's). The filters forward their
 * stages' messages this way, so the texts are composed once, in this file.
 */
CURVATURECYCLESFILTERS_EXPORT void ReportMessages(
  vtkAlgorithm* algorithm, const StageMessages& messages);

/** The warnings of `messages` only, as ReportMessages does. */
CURVATURECYCLESFILTERS_EXPORT void ReportWarnings(
  vtkAlgorithm* algorithm, const StageMessages& messages);

/**
 * What is wrong with the prepared surface: an error naming the components skipped
 * (non-manifold, non-orientable, non-finite), a warning for what was repaired or
 * ignored, and one for coincident boundary points. A repair is suggested only where
 * trying it on the input shows that it helps (AdviseRepairs): the split where it makes
 * components valid, the merge where it closes boundaries without breaking the surface;
 * "the other components are processed" only when there are others.
 */
CURVATURECYCLESFILTERS_EXPORT StageMessages SurfaceMessages(
  const PreparedInput& prepared, const OptionNames& names);

/**
 * The weights of Sec. 3 from a per-side cell array (the EdgeWeights contract; null: as
 * options.Weights says), with a warning in `messages` when it has fewer components than
 * the largest polygon has sides.
 */
CURVATURECYCLESFILTERS_EXPORT std::vector<double> TreeWeightsOfArray(const PreparedInput& prepared,
  vtkDataArray* array, const FundamentalCycleOptions& options, StageMessages& messages);

/** The per-edge weights of the basis metric (CycleBasis.h) from a per-side cell array (the
 * EdgeWeights contract): each edge the average of its sides; null array: none (empty). */
CURVATURECYCLESFILTERS_EXPORT std::vector<double> MetricWeightsOfArray(
  const PreparedInput& prepared, vtkDataArray* array);

/** The error of a basis computation as a sentence naming the input cell (and its points)
 * of the first offending edge; "" when there is none. */
CURVATURECYCLESFILTERS_EXPORT std::string DescribeBasisError(
  const PreparedInput& prepared, const CycleBasisReport& report);

/** The core's basis options of a filter's BasisMethod (each filter static_asserts its enum
 * against the core's BasisMethod) and ShortestBasisTolerance; the rest keeps the core's
 * defaults. */
CURVATURECYCLESFILTERS_EXPORT CycleBasisOptions BasisOptionsOf(
  int method, double shortestTolerance);

/**
 * The defaults of the parameters vtkFundamentalCycles and vtkCurvatureCycles share (the
 * basis, the tree, tightening, the root, the repairs), from the core structs where they are
 * written once: both constructors call it, so the all-in-one filter's cycles default as the
 * cycle filter's do. Through the public setters: the members must be initialised first.
 */
template<typename Filter>
void SetSharedCycleDefaults(Filter* filter)
{
  const FundamentalCycleOptions cycles;
  const CycleBasisOptions basis;
  const ShortestBasisOptions shortest; // CycleBasisOptions::Shortest, as constructed
  const PrepareOptions prepare;
  filter->SetBasisMethod(static_cast<int>(basis.Method));
  filter->SetShortestBasisTolerance(shortest.Tolerance);
  filter->SetTreeType(static_cast<int>(cycles.Tree));
  filter->SetTighten(cycles.Tighten);
  filter->SetRootPointId(cycles.RootPoint);
  filter->SetMergeDuplicatePoints(prepare.MergePoints);
  filter->SetMergeTolerance(prepare.MergeTolerance);
  filter->SetSplitNonManifold(prepare.SplitNonManifold);
}

/** The repairs a filter's MergeDuplicatePoints, MergeTolerance and SplitNonManifold ask for
 * (vtkFundamentalCycles, vtkCurvatureCycles). */
template<typename Filter>
PrepareOptions RepairsOf(Filter* filter)
{
  PrepareOptions repairs;
  repairs.MergePoints = filter->GetMergeDuplicatePoints();
  repairs.MergeTolerance = filter->GetMergeTolerance();
  repairs.SplitNonManifold = filter->GetSplitNonManifold();
  return repairs;
}

/** The core's RootPoint of a front end's root id (-1: none; beyond the core's ids: NoId). */
CURVATURECYCLESFILTERS_EXPORT Id RootPointOf(long long root);

/** A warning in `messages` when `root` (a front end's root id, -1: none) names no point of
 * a face. */
CURVATURECYCLESFILTERS_EXPORT void RootMessage(
  const SurfaceMesh& mesh, long long root, const OptionNames& names, StageMessages& messages);

/** vtkCurvatureFrame's point data of a field: the directions, Normals (set active), the
 * curvatures, FieldTurbulence, Singular (0/1) and SingularKind (the bits). */
CURVATURECYCLESFILTERS_EXPORT void WriteFrameArrays(const CurvatureField& field, vtkPointData* pd);

/** The frame's bad input (Sec. 5), one clause each with counts and first ids; "" if none. */
CURVATURECYCLESFILTERS_EXPORT std::string DescribeBadFrameInput(
  const CurvatureField& field, const SoupConversion& conv);

/** The sides the weights could not measure, with the first cell and side; "" if none. */
CURVATURECYCLESFILTERS_EXPORT std::string DescribeBadSides(
  const EdgeWeights& weights, const SoupConversion& conv, const PolygonSoup& soup);

/** The names of the field data strings TreeType and SelectionMethod. */
CURVATURECYCLESFILTERS_EXPORT const char* TreeTypeName(TreeKind tree);
CURVATURECYCLESFILTERS_EXPORT const char* SelectionMethodName(SelectionMethod selection);
/** The name of the field data string BasisMethod: "TreeCotree" or "Shortest". */
CURVATURECYCLESFILTERS_EXPORT const char* BasisMethodName(BasisMethod method);

/**
 * vtkFundamentalCycles' outputs of a cycle set computed on `prepared` (its class
 * documentation lists the arrays): port 0 the cycles, port 1 the decomposition (skipped
 * when null). Their points carry the point data of `pointData` (default: the input's),
 * a polydata with the input's points: in a chained run, the input with the frame's arrays.
 * With `basis`: the cell data WeightedLength, the field data string BasisMethod and, for
 * the shortest basis, BasisOptimal (1 proven, 0 certified) and BasisBound (the ratio).
 */
CURVATURECYCLESFILTERS_EXPORT void WriteCycleOutputs(const PreparedInput& prepared,
  const CycleSet& set, const FundamentalCycleOptions& options, vtkPolyData* cycles,
  vtkPolyData* decomposition, vtkPolyData* pointData = nullptr,
  const CycleBasisReport* basis = nullptr);

/**
 * One closed polyline per cycle (its own points, the first repeated at the end), the cycle
 * outputs' common part: point data vtkOriginalPointIds and the point data of `pointData` (a
 * polydata with the input's points), with `meshPointIds` also MeshPointIds when splitting
 * made copies; cell data CycleId, Component, EdgeCount and Length, in this order (a caller
 * adds its own cell arrays after them). vtkFundamentalCycles' cycles and the loop filters'
 * loops are written by it.
 */
CURVATURECYCLESFILTERS_EXPORT void WriteCyclePolylines(const PreparedSurface& pm,
  const std::vector<Cycle>& cycles, vtkPolyData* pointData, bool meshPointIds, vtkPolyData* out);

/** The repairs a vtkFundamentalCycles output was computed with (its field and point data). */
CURVATURECYCLESFILTERS_EXPORT PrepareOptions RepairsOfCycles(vtkPolyData* cycles);

/**
 * The polylines of a vtkFundamentalCycles output as closed edge walks of `mesh`, the
 * surface they were computed on. Returns an error sentence naming input port `port`,
 * empty on success.
 */
CURVATURECYCLESFILTERS_EXPORT std::string ReadCycles(
  const SurfaceMesh& mesh, vtkPolyData* set, int port, std::vector<Cycle>& cycles);

/** vtkCyclePairing's output for one set (Sec. 4.1): the cycles with PairId and the matrix. */
CURVATURECYCLESFILTERS_EXPORT void WritePairing(vtkPolyData* set, const CyclePairing& pairing,
  const std::vector<int>& matrix, vtkPolyData* output);

/** vtkCyclePairing's output for two sets (Sec. 4.2): the chosen cycles of both. */
CURVATURECYCLESFILTERS_EXPORT void WriteMerge(
  vtkPolyData* sets[2], const CycleMerge& merge, vtkPolyData* output);

/** The warning of a pairing with unmatched cycles, "" when every cycle is paired. */
CURVATURECYCLESFILTERS_EXPORT std::string PairingWarning(const CyclePairing& pairing);

/** The warning of a merge that fell back to one set, "" when merged. */
CURVATURECYCLESFILTERS_EXPORT std::string MergeWarning(
  const CycleMerge& merge, const OptionNames& names = OptionNames());

} // namespace curvaturecycles

#endif
