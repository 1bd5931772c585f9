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

/** Sec. 4 on the core cycles of the prepared mesh: the merge of two sets, or the pairs. */
void PairOrMerge(const SurfaceMesh& mesh, const ChainOptions& o, const CycleSet& first,
  const CycleSet* second, const OptionNames& names, ChainResult& r)
{
  r.Result = vtkSmartPointer<vtkPolyData>::New();
  std::string warning;
  if (second != nullptr)
  {
    const CycleMerge merge = MergeCycleSets(mesh, first.Cycles, second->Cycles, o.Merge);
    vtkPolyData* sets[2] = { r.Cycles, r.SecondCycles };
    WriteMerge(sets, merge, r.Result);
    warning = MergeWarning(merge, names);
  }
  else
  {
    const std::vector<int> matrix = IntersectionMatrix(mesh, first.Cycles);
    const CyclePairing pairing = PairCycles(matrix, static_cast<Id>(first.Cycles.size()));
    WritePairing(r.Cycles, pairing, matrix, r.Result);
    warning = PairingWarning(pairing);
  }
  if (!warning.empty())
  {
    r.Messages.Warnings.push_back(warning);
  }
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
 * with the cycles replaced by the combined selection's; `choices` gets the guard's choice
 * per component, `sources` each cycle's pool.
 */
CycleSet CombinedFirstSet(const PreparedInput& prepared, const ChainOptions& o,
  const std::vector<double>& treeWeights, const std::vector<double>& metric,
  const FundamentalCycleOptions& cycles, FieldWeights& fields, CycleBasisReport& report,
  std::vector<int>& choices, std::vector<int>& sources)
{
  const SurfaceMesh& mesh = prepared.Surface.Mesh;
  CycleSet set = ComputeCycleBasis(mesh, treeWeights, metric, cycles, o.Basis, report);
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
  CombinedBasisResult combined = ComputeCombinedBasis(mesh, fields.Field(), metric, co);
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

} // namespace

ChainResult RunChain(vtkPolyData* input, const ChainOptions& o, const OptionNames& names)
{
  ChainResult r;
  if (input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
  {
    return Failed(r,
      "The input has no polygons (" + std::to_string(input->GetNumberOfPoints()) + " points, " +
        std::to_string(input->GetNumberOfLines()) + " lines, " +
        std::to_string(input->GetNumberOfVerts()) +
        " verts): fundamental cycles need a surface made of polygons.");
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
  FundamentalCycleOptions cycles = o.Cycles;
  cycles.RootPoint = RootPointOf(o.RootPoint);
  cycles.For = SMPFor;
  // Messages in the pipeline's order: the frame and the weights, then the cycles' (the
  // surface, the weights array, the root); the surface's once, for every set.
  const std::vector<double> firstSides =
    o.Weighting == ChainOptions::Field::None ? std::vector<double>() : fields.Sides(o.Weighting);
  {
    // The surface's messages (and the repairs they may try, to advise): connectivity's time.
    StageClock clock;
    Append(r.Messages, SurfaceMessages(prepared, names));
    for (StageTime& t : r.Times)
    {
      if (t.Name == StageNames::Connectivity)
      {
        clock.AddTo(t);
      }
    }
  }
  const std::vector<double> firstWeights =
    TreeWeights(prepared, o.Weighting, firstSides, cycles, r.Messages, r.Times);
  RootMessage(mesh, o.RootPoint, names, r.Messages);
  bool anyValid = false;
  for (const ComponentInfo& ci : mesh.Components)
  {
    anyValid = anyValid || ci.Valid();
  }
  if (!anyValid)
  {
    r.Failure = r.Messages.Errors.empty() ? "cycle computation failed" : r.Messages.Errors.front();
    return r;
  }
  CycleBasisReport firstBasis;
  StageClock basisClock;
  std::vector<int> choices, sources;
  const bool combined = o.CombinedSelection && o.Weighting == ChainOptions::Field::Nearer &&
    o.SecondSet == ChainOptions::Second::None;
  const CycleSet first = combined
    ? CombinedFirstSet(prepared, o, firstWeights, MetricWeights(prepared, o.Weighting, firstSides),
        cycles, fields, firstBasis, choices, sources)
    : ComputeCycleBasis(mesh, firstWeights, MetricWeights(prepared, o.Weighting, firstSides),
        cycles, o.Basis, firstBasis);
  if (first.Times.empty())
  {
    // The shortest basis is one stage (the tree-cotree reports its own stages).
    basisClock.Lap(StageNames::Basis, r.Times);
  }
  AppendStageTimes(r.Times, first.Times);
  if (!firstBasis.Error.empty())
  {
    return Failed(r, DescribeBasisError(prepared, firstBasis));
  }
  StageClock clock;
  r.Cycles = vtkSmartPointer<vtkPolyData>::New();
  r.Decomposition = o.Decomposition ? vtkSmartPointer<vtkPolyData>::New() : nullptr;
  // The weighted cycles carry the frame's point data, as they do in the pipeline.
  WriteCycleOutputs(prepared, first, cycles, r.Cycles, r.Decomposition,
    o.Weighting == ChainOptions::Field::None ? nullptr : fields.Framed(), &firstBasis);
  if (combined)
  {
    WriteCombinedArrays(choices, sources, r.Cycles);
  }
  clock.Lap(StageNames::Output, r.Times);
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
  clock.Restart();
  if (o.SecondSet != ChainOptions::Second::None || o.Pair)
  {
    PairOrMerge(
      mesh, o, first, o.SecondSet != ChainOptions::Second::None ? &second : nullptr, names, r);
    clock.Lap(
      o.SecondSet != ChainOptions::Second::None ? StageNames::Merge : StageNames::Pairing, r.Times);
  }
  else
  {
    r.Result = r.Cycles;
  }
  r.Computed = true;
  return r;
}

} // namespace curvaturecycles
