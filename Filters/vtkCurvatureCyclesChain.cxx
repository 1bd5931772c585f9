// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvatureCyclesChain.h"

#include "Alignment.h"
#include "ArrayNames.h"
#include "Intersection.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

namespace curvaturecycles
{

namespace
{

/** Sec. 5 on the prepared soup: the frame once, the weights of each field on demand. */
class FieldWeights
{
public:
  FieldWeights(const PreparedInput& prepared, const ChainOptions& options, StageMessages& messages,
    StageTimes& times, CrossFieldSummary& summary)
    : Prepared(prepared)
    , Options(options)
    , Messages(messages)
    , Times(times)
    , Summary(summary)
  {
  }

  /** Per-corner weights along the minimum or maximum curvature direction. */
  std::vector<double> Sides(ChainOptions::Field field)
  {
    this->ComputeFrame();
    StageClock clock;
    if (field == ChainOptions::Field::Nearer)
    {
      std::vector<double> nearer = NearerSideWeights(this->Prepared.Surface.Soup, this->Frame);
      clock.Lap(StageNames::Weights, this->Times);
      return nearer;
    }
    EdgeWeightOptions weights = this->Options.Weights;
    weights.For = SMPFor;
    EdgeWeights sides = ComputeEdgeWeights(this->Prepared.Surface.Soup,
      field == ChainOptions::Field::Maximum ? this->Frame.MaxDirection : this->Frame.MinDirection,
      this->Frame.Singular, weights);
    const std::string bad =
      DescribeBadSides(sides, this->Prepared.Conversion, this->Prepared.Surface.Soup);
    if (!bad.empty())
    {
      this->Messages.Warnings.push_back("Bad input: " + bad + "those sides get weight pi/2.");
    }
    clock.Lap(StageNames::Weights, this->Times);
    return std::move(sides.Weights);
  }

  /** The frame on the prepared soup's points (computed once). */
  const CurvatureField& Field()
  {
    this->ComputeFrame();
    return this->Frame;
  }

  /** The curvature tensor after `passes` Laplacian passes on the prepared soup's points
   * (the combined selection's scoring frame, CombinedBasisOptions::ScoringPasses; computed
   * once per pass count). */
  const CurvatureField& Tensor(int passes)
  {
    if (this->TensorPasses != passes)
    {
      CurvatureFrameOptions frame = this->Options.Frame;
      frame.For = SMPFor;
      frame.FieldSmoothing = CurvatureFrameOptions::Smoothing::Laplacian;
      frame.SmoothingIterations = passes;
      this->ScoringTensor =
        ComputeCurvatureFrame(this->Prepared.Surface.Soup, frame, &this->Prepared.Surface.Mesh);
      this->TensorPasses = passes;
    }
    return this->ScoringTensor;
  }

  /** The input with vtkCurvatureFrame's point data, as the weighted cycles carry it. */
  vtkPolyData* Framed()
  {
    if (this->FramedInput == nullptr)
    {
      this->ComputeFrame();
      this->FramedInput = vtkSmartPointer<vtkPolyData>::New();
      this->FramedInput->ShallowCopy(this->Prepared.Input);
      WriteFrameArrays(this->AtInputPoints(), this->FramedInput->GetPointData());
    }
    return this->FramedInput;
  }

private:
  void ComputeFrame()
  {
    if (!this->HaveFrame)
    {
      CurvatureFrameOptions frame = this->Options.Frame;
      frame.For = SMPFor;
      // The prepared half-edge mesh serves the cross field too (no second BuildSurfaceMesh).
      this->Frame =
        ComputeCurvatureFrame(this->Prepared.Surface.Soup, frame, &this->Prepared.Surface.Mesh);
      AppendStageTimes(this->Times, this->Frame.Times);
      const size_t stage = this->Times.size() - this->Frame.Times.size(); // StageNames::Frame
      StageClock clock;
      this->HaveFrame = true;
      this->DiscountMergedPoints();
      const std::string bad = DescribeBadFrameInput(this->Frame, this->Prepared.Conversion);
      if (!bad.empty())
      {
        this->Messages.Warnings.push_back(
          "Bad input: " + bad + "those points get the default frame and are marked Singular.");
      }
      for (const std::string& note : this->Frame.FieldNotes) // what vtkCurvatureFrame warns
      {
        this->Messages.Warnings.push_back("Cross field: " + note + ".");
      }
      this->Summary = this->Frame.FieldSummary;
      clock.AddTo(this->Times[stage]);
    }
  }

  /** Points merged away are unused by construction: not isolated points of the input. */
  void DiscountMergedPoints()
  {
    const PreparedSurface& surface = this->Prepared.Surface;
    if (surface.MergedPoints == 0)
    {
      return;
    }
    const Id np = surface.Soup.NumberOfPoints();
    std::vector<unsigned char> used(np, 0);
    for (Id p : surface.Soup.Connectivity)
    {
      if (p >= 0 && p < np)
      {
        used[p] = 1;
      }
    }
    this->Frame.Isolated = DiagnosticCount();
    this->Frame.InvalidPoints = DiagnosticCount();
    for (Id p = 0; p < surface.Soup.NumberOfPoints(); ++p)
    {
      const bool merged =
        p < static_cast<Id>(surface.PreparedPoint.size()) && surface.PreparedPoint[p] != p;
      if (!merged && (this->Frame.Singular[p] & SingularInvalid))
      {
        this->Frame.InvalidPoints.Add(p);
        if (!used[p])
        {
          this->Frame.Isolated.Add(p);
        }
      }
    }
  }

  /** The frame at the input's points: a merged point takes its representative's. */
  CurvatureField AtInputPoints() const
  {
    const std::vector<Id>& at = this->Prepared.Surface.PreparedPoint;
    CurvatureField out;
    auto pick = [&at](const auto& values, auto& into, size_t width)
    {
      into.resize(width * at.size());
      for (size_t p = 0; p < at.size(); ++p)
      {
        for (size_t k = 0; k < width; ++k)
        {
          into[width * p + k] = values[width * static_cast<size_t>(at[p]) + k];
        }
      }
    };
    pick(this->Frame.MinDirection, out.MinDirection, 3);
    pick(this->Frame.MaxDirection, out.MaxDirection, 3);
    pick(this->Frame.Normals, out.Normals, 3);
    pick(this->Frame.MinCurvature, out.MinCurvature, 1);
    pick(this->Frame.MaxCurvature, out.MaxCurvature, 1);
    pick(this->Frame.Turbulence, out.Turbulence, 1);
    pick(this->Frame.Singular, out.Singular, 1);
    return out;
  }

  const PreparedInput& Prepared;
  const ChainOptions& Options;
  StageMessages& Messages;
  StageTimes& Times;
  CrossFieldSummary& Summary;
  bool HaveFrame = false;
  CurvatureField Frame;
  int TensorPasses = -1;        ///< the passes of ScoringTensor; -1: none yet
  CurvatureField ScoringTensor; ///< Tensor(TensorPasses)
  vtkSmartPointer<vtkPolyData> FramedInput;
};

/** The weights of Sec. 3: of the per-corner `sides` of a field, or without a field the
 * input's EdgeWeights array (else options.Weights), as vtkFundamentalCycles reads them. */
std::vector<double> TreeWeights(const PreparedInput& prepared, ChainOptions::Field field,
  const std::vector<double>& sides, const FundamentalCycleOptions& options, StageMessages& messages,
  StageTimes& times)
{
  StageClock clock;
  std::vector<double> weights = field == ChainOptions::Field::None
    ? TreeWeightsOfArray(prepared, prepared.Input->GetCellData()->GetArray(ArrayNames::EdgeWeights),
        options, messages)
    : TreeEdgeWeights(prepared.Surface.Mesh, options, &sides);
  // Per-edge weights of a field belong to its weights stage (Sides measured the rest).
  if (field != ChainOptions::Field::None && !times.empty() &&
    times.back().Name == StageNames::Weights)
  {
    clock.AddTo(times.back());
  }
  else
  {
    clock.Lap(StageNames::Weights, times);
  }
  return weights;
}

/** The per-edge weights of the basis metric (CycleBasis.h), from the same source. */
std::vector<double> MetricWeights(
  const PreparedInput& prepared, ChainOptions::Field field, const std::vector<double>& sides)
{
  if (field == ChainOptions::Field::None)
  {
    return MetricWeightsOfArray(
      prepared, prepared.Input->GetCellData()->GetArray(ArrayNames::EdgeWeights));
  }
  return EdgeWeightsFromSides(prepared.Surface.Mesh, sides);
}

void Append(StageMessages& to, const StageMessages& from)
{
  to.Errors.insert(to.Errors.end(), from.Errors.begin(), from.Errors.end());
  to.Warnings.insert(to.Warnings.end(), from.Warnings.begin(), from.Warnings.end());
}

ChainResult Failed(ChainResult r, const std::string& why)
{
  r.Failure = why;
  r.Messages.Errors.insert(r.Messages.Errors.begin(), why);
  return r;
}

/** Sec. 4 on the core cycles of the prepared mesh: the merge of two sets, or the pairs,
 * written from r.Cycles (and r.SecondCycles); their warning goes to r.Messages. */
vtkSmartPointer<vtkPolyData> PairOrMerge(const SurfaceMesh& mesh, const ChainOptions& o,
  const CycleSet& first, const CycleSet* second, const OptionNames& names, ChainResult& r)
{
  vtkSmartPointer<vtkPolyData> result = vtkSmartPointer<vtkPolyData>::New();
  std::string warning;
  if (second != nullptr)
  {
    const CycleMerge merge = MergeCycleSets(mesh, first.Cycles, second->Cycles, o.Merge);
    vtkPolyData* sets[2] = { r.Cycles, r.SecondCycles };
    WriteMerge(sets, merge, result);
    warning = MergeWarning(merge, names);
  }
  else
  {
    const std::vector<int> matrix = IntersectionMatrix(mesh, first.Cycles);
    const CyclePairing pairing = PairCycles(matrix, static_cast<Id>(first.Cycles.size()));
    WritePairing(r.Cycles, pairing, matrix, result);
    warning = PairingWarning(pairing);
  }
  if (!warning.empty())
  {
    r.Messages.Warnings.push_back(warning);
  }
  return result;
}

/** The second set of a merge (Sec. 4.2): the other field's cycles, or the Euclidean
 * shortest-path tree's (or shortest basis); its outputs in r.SecondCycles, its stages in
 * r.Times, the basis' report in `basis` (an Error there: no outputs). */
CycleSet SecondSet(const PreparedInput& prepared, const ChainOptions& o,
  const FundamentalCycleOptions& cycles, FieldWeights& fields, ChainResult& r,
  CycleBasisReport& basis)
{
  const std::string suffix = " (second set)";
  StageTimes times;
  FundamentalCycleOptions other = cycles;
  ChainOptions::Field field = o.Weighting == ChainOptions::Field::Minimum
    ? ChainOptions::Field::Maximum
    : ChainOptions::Field::Minimum;
  if (o.SecondSet == ChainOptions::Second::ShortestPaths)
  {
    // Euclidean shortest-path tree, no weights: short cycles of every class, no spirals.
    other.Tree = TreeKind::ShortestPath;
    // The shortest basis reads Uniform as the hop metric: Euclidean partners need lengths.
    other.Weights =
      o.Basis.Method == BasisMethod::Shortest ? WeightMode::EdgeLength : WeightMode::Uniform;
    field = ChainOptions::Field::None;
  }
  const size_t before = r.Times.size();
  const std::vector<double> sides =
    field == ChainOptions::Field::None ? std::vector<double>() : fields.Sides(field);
  // Sides appended its weights stage to r.Times: it is the second set's.
  times.assign(r.Times.begin() + before, r.Times.end());
  r.Times.resize(before);
  const std::vector<double> weights = TreeWeights(prepared, field, sides, other, r.Messages, times);
  // The Euclidean partners ignore the input's EdgeWeights array: their metric is length.
  const std::vector<double> metric = o.SecondSet == ChainOptions::Second::ShortestPaths
    ? std::vector<double>()
    : MetricWeights(prepared, field, sides);
  StageClock basisClock;
  CycleSet second =
    ComputeCycleBasis(prepared.Surface.Mesh, weights, metric, other, o.Basis, basis);
  if (second.Times.empty())
  {
    basisClock.Lap(StageNames::Basis, times);
  }
  AppendStageTimes(times, second.Times);
  if (!basis.Error.empty())
  {
    return second;
  }
  StageClock clock;
  r.SecondCycles = vtkSmartPointer<vtkPolyData>::New();
  WriteCycleOutputs(prepared, second, other, r.SecondCycles, nullptr,
    field == ChainOptions::Field::None ? nullptr : fields.Framed(), &basis);
  clock.Lap(StageNames::Output, times);
  AppendStageTimes(r.Times, times, suffix);
  return second;
}

/**
 * The first set as --curvature makes it (CombinedBasis.h): the nearer-metric shortest basis
 * as ComputeCycleBasis gives it (its tree and roles for the decomposition, its report),
 * with the cycles replaced by the combined selection's, which reuses that basis instead of
 * computing it again; `choices` gets the guard's choice
 * per component, `sources` each cycle's pool.
 */
CycleSet CombinedFirstSet(const PreparedInput& prepared, const ChainOptions& o,
  const std::vector<double>& metric, const FundamentalCycleOptions& cycles, FieldWeights& fields,
  CycleBasisReport& report, std::vector<int>& choices, std::vector<int>& sources)
{
  const SurfaceMesh& mesh = prepared.Surface.Mesh;
  ShortestBasisResult curved; // the nearer-metric basis, computed once for both
  CycleSet set = ComputeShortestCycleBasis(mesh, metric, cycles, o.Basis, report, curved);
  if (!report.Error.empty() || report.Aborted)
  {
    return set;
  }
  CombinedBasisOptions co = o.Combined;
  co.Shortest = o.Basis.Shortest;
  co.Shortest.WeightEpsilon = cycles.WeightEpsilon;
  co.Shortest.Tighten = cycles.Tighten;
  co.Shortest.WiderTightening = cycles.WiderTightening;
  co.Shortest.For = cycles.For;
  CombinedBasisResult combined = co.ScoringPasses < 0
    ? ComputeCombinedBasis(mesh, fields.Field(), metric, co, curved)
    : ComputeCombinedBasisScored(
        mesh, fields.Field(), fields.Tensor(co.ScoringPasses), metric, co, &curved);
  if (!combined.Error.empty() || combined.Aborted)
  {
    report.Error = combined.Error;
    report.BadEdge = combined.BadEdge;
    report.Aborted = combined.Aborted;
    return CycleSet();
  }
  set.Cycles = std::move(combined.Cycles);
  report.WeightedLength = std::move(combined.WeightedLength);
  report.Optimal = combined.BasisOptimal;
  report.Bound = combined.BasisBound;
  for (const CombinedBasisComponent& c : combined.Components)
  {
    choices.push_back(static_cast<int>(c.Choice));
  }
  sources = std::move(combined.Source);
  return set;
}

/** The combined selection's choices (field data) and pools (cell data) on its cycles. */
void WriteCombinedArrays(
  const std::vector<int>& choices, const std::vector<int>& sources, vtkPolyData* cycles)
{
  vtkNew<vtkIntArray> choice;
  choice->SetName(ArrayNames::CurvatureSelection);
  for (int c : choices)
  {
    choice->InsertNextValue(c);
  }
  cycles->GetFieldData()->AddArray(choice);
  // Not one metric's shortest basis: no optimality or certified bound to claim.
  vtkNew<vtkStringArray> method;
  method->SetName(ArrayNames::BasisMethod);
  method->InsertNextValue("Combined");
  cycles->GetFieldData()->AddArray(method);
  cycles->GetFieldData()->RemoveArray(ArrayNames::BasisOptimal);
  cycles->GetFieldData()->RemoveArray(ArrayNames::BasisBound);
  if (static_cast<vtkIdType>(sources.size()) == cycles->GetNumberOfCells())
  {
    vtkNew<vtkIntArray> source;
    source->SetName(ArrayNames::CandidateMetric);
    for (int s : sources)
    {
      source->InsertNextValue(s);
    }
    cycles->GetCellData()->AddArray(source);
  }
}

/** Why `input` cannot be a surface (it has no polygons), or empty when it has some. */
std::string NoPolygons(vtkPolyData* input)
{
  if (input->GetNumberOfPolys() + input->GetNumberOfStrips() != 0)
  {
    return std::string();
  }
  return "The input has no polygons (" + std::to_string(input->GetNumberOfPoints()) + " points, " +
    std::to_string(input->GetNumberOfLines()) + " lines, " +
    std::to_string(input->GetNumberOfVerts()) +
    " verts): fundamental cycles need a surface made of polygons.";
}

/** The first set's cycle options: the root as the front end named it, SMP threads. */
FundamentalCycleOptions FirstCycleOptions(const ChainOptions& o)
{
  FundamentalCycleOptions cycles = o.Cycles;
  cycles.RootPoint = RootPointOf(o.RootPoint);
  cycles.For = SMPFor;
  return cycles;
}

/** The surface's messages (and the repairs they may try, to advise), their time added to
 * the connectivity stage in `times`. */
StageMessages TimedSurfaceMessages(
  const PreparedInput& prepared, const OptionNames& names, StageTimes& times)
{
  StageClock clock;
  StageMessages messages = SurfaceMessages(prepared, names);
  for (StageTime& t : times)
  {
    if (t.Name == StageNames::Connectivity)
    {
      clock.AddTo(t);
    }
  }
  return messages;
}

/** The weights of one set: the field's per-corner sides (empty without a field) and the
 * tree's per-edge weights (Sec. 3). */
struct SetWeights
{
  std::vector<double> Sides;
  std::vector<double> Tree;
};

/** The first set's weights, with the messages in the pipeline's order: the frame and the
 * weights, then the cycles' (the surface, the weights array, the root); the surface's
 * once, for every set. */
SetWeights FirstSetWeights(const PreparedInput& prepared, const ChainOptions& o,
  const FundamentalCycleOptions& cycles, const OptionNames& names, FieldWeights& fields,
  ChainResult& r)
{
  SetWeights weights;
  if (o.Weighting != ChainOptions::Field::None)
  {
    weights.Sides = fields.Sides(o.Weighting);
  }
  Append(r.Messages, TimedSurfaceMessages(prepared, names, r.Times));
  weights.Tree = TreeWeights(prepared, o.Weighting, weights.Sides, cycles, r.Messages, r.Times);
  RootMessage(prepared.Surface.Mesh, o.RootPoint, names, r.Messages);
  return weights;
}

/** Whether some component of `mesh` is a valid closed orientable surface. */
bool AnyValidComponent(const SurfaceMesh& mesh)
{
  for (const ComponentInfo& ci : mesh.Components)
  {
    if (ci.Valid())
    {
      return true;
    }
  }
  return false;
}

/** Whether the first set is the combined selection (--curvature, CombinedBasis.h). */
bool UsesCombinedSelection(const ChainOptions& o)
{
  return o.CombinedSelection && o.Weighting == ChainOptions::Field::Nearer &&
    o.SecondSet == ChainOptions::Second::None;
}

/** What the combined selection adds to its cycles: the guard's choice per component and
 * each cycle's pool (WriteCombinedArrays). */
struct CombinedChoices
{
  std::vector<int> Choices;
  std::vector<int> Sources;
};

/** The first set (Sec. 3, or the combined selection), its stages appended to `times`
 * (the shortest basis is one stage, the tree-cotree reports its own), its report in
 * `report`, the combined selection's choices in `combined`. */
CycleSet FirstSet(const PreparedInput& prepared, const ChainOptions& o,
  const FundamentalCycleOptions& cycles, const SetWeights& weights, FieldWeights& fields,
  CycleBasisReport& report, CombinedChoices& combined, StageTimes& times)
{
  StageClock basisClock;
  const CycleSet first = UsesCombinedSelection(o)
    ? CombinedFirstSet(prepared, o, MetricWeights(prepared, o.Weighting, weights.Sides), cycles,
        fields, report, combined.Choices, combined.Sources)
    : ComputeCycleBasis(prepared.Surface.Mesh, weights.Tree,
        MetricWeights(prepared, o.Weighting, weights.Sides), cycles, o.Basis, report);
  if (first.Times.empty())
  {
    basisClock.Lap(StageNames::Basis, times);
  }
  AppendStageTimes(times, first.Times);
  return first;
}

/** vtkFundamentalCycles' outputs of the first set in r.Cycles and (when asked)
 * r.Decomposition; the weighted cycles carry the frame's point data, as they do in the
 * pipeline. */
void WriteFirstSet(const PreparedInput& prepared, const ChainOptions& o, const CycleSet& first,
  const FundamentalCycleOptions& cycles, const CycleBasisReport& report,
  const CombinedChoices& combined, FieldWeights& fields, ChainResult& r)
{
  StageClock clock;
  r.Cycles = vtkSmartPointer<vtkPolyData>::New();
  r.Decomposition = o.Decomposition ? vtkSmartPointer<vtkPolyData>::New() : nullptr;
  WriteCycleOutputs(prepared, first, cycles, r.Cycles, r.Decomposition,
    o.Weighting == ChainOptions::Field::None ? nullptr : fields.Framed(), &report);
  if (UsesCombinedSelection(o))
  {
    WriteCombinedArrays(combined.Choices, combined.Sources, r.Cycles);
  }
  clock.Lap(StageNames::Output, r.Times);
}

/** The final cycles (ChainResult::Result): the merge with `second` or the pairs of
 * `first` (Sec. 4, its stage in r.Times), else the first set's own outputs. */
vtkSmartPointer<vtkPolyData> FinalCycles(const SurfaceMesh& mesh, const ChainOptions& o,
  const CycleSet& first, const CycleSet& second, const OptionNames& names, ChainResult& r)
{
  const bool merge = o.SecondSet != ChainOptions::Second::None;
  if (!merge && !o.Pair)
  {
    return r.Cycles;
  }
  StageClock clock;
  vtkSmartPointer<vtkPolyData> result =
    PairOrMerge(mesh, o, first, merge ? &second : nullptr, names, r);
  clock.Lap(merge ? StageNames::Merge : StageNames::Pairing, r.Times);
  return result;
}

} // namespace

ChainResult RunChain(vtkPolyData* input, const ChainOptions& o, const OptionNames& names)
{
  ChainResult r;
  const std::string noPolygons = NoPolygons(input);
  if (!noPolygons.empty())
  {
    return Failed(r, noPolygons);
  }
  const PreparedInput prepared = PrepareInput(input, o.Prepare, &r.Times);
  const SurfaceMesh& mesh = prepared.Surface.Mesh;
  if (mesh.Components.empty())
  {
    return Failed(r,
      "No usable faces: every polygon was dropped (" + DescribeDiagnostics(mesh.Diagnostics) +
        ").");
  }
  FieldWeights fields(prepared, o, r.Messages, r.Times, r.Field);
  const FundamentalCycleOptions cycles = FirstCycleOptions(o);
  const SetWeights weights = FirstSetWeights(prepared, o, cycles, names, fields, r);
  if (!AnyValidComponent(mesh))
  {
    r.Failure = r.Messages.Errors.empty() ? "cycle computation failed" : r.Messages.Errors.front();
    return r;
  }
  CycleBasisReport firstBasis;
  CombinedChoices combined;
  const CycleSet first =
    FirstSet(prepared, o, cycles, weights, fields, firstBasis, combined, r.Times);
  if (!firstBasis.Error.empty())
  {
    return Failed(r, DescribeBasisError(prepared, firstBasis));
  }
  WriteFirstSet(prepared, o, first, cycles, firstBasis, combined, fields, r);
  CycleSet second;
  if (o.SecondSet != ChainOptions::Second::None)
  {
    CycleBasisReport secondBasis;
    second = SecondSet(prepared, o, cycles, fields, r, secondBasis);
    if (!secondBasis.Error.empty())
    {
      return Failed(r, DescribeBasisError(prepared, secondBasis));
    }
  }
  r.Result = FinalCycles(mesh, o, first, second, names, r);
  r.Computed = true;
  return r;
}

} // namespace curvaturecycles
