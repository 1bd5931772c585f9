// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvatureCycles.h"

#include "CombinedBasis.h"
#include "CycleBasis.h"
#include "Parallel/vtkCurvatureCyclesParallel.h"
#include "PipelineOptions.h"
#include "vtkCurvatureCyclesChain.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <cmath>
#include <utility>

vtkStandardNewMacro(vtkCurvatureCycles);

using namespace curvaturecycles;

static_assert(vtkCurvatureCycles::NEARER_ANGLE == static_cast<int>(WeightField::Nearer) &&
    vtkCurvatureCycles::MAXIMUM_CURVATURE == static_cast<int>(WeightField::Maximum),
  "vtkCurvatureCycles::Weightings follows the core's WeightField");
static_assert(vtkCurvatureCycles::SHORTEST == static_cast<int>(BasisMethod::Shortest) &&
    vtkCurvatureCycles::TREE_COTREE == static_cast<int>(BasisMethod::TreeCotree),
  "vtkCurvatureCycles::BasisMethods follows the core's BasisMethod");
static_assert(vtkCurvatureCycles::NORMAL_COVARIANCE ==
      static_cast<int>(CurvatureFrameOptions::Estimator::NormalCovariance) &&
    vtkCurvatureCycles::CURVATURE_TENSOR ==
      static_cast<int>(CurvatureFrameOptions::Estimator::CurvatureTensor),
  "vtkCurvatureCycles::Estimators follows the core's CurvatureFrameOptions::Estimator");
static_assert(
  vtkCurvatureCycles::LAPLACIAN == static_cast<int>(CurvatureFrameOptions::Smoothing::Laplacian) &&
    vtkCurvatureCycles::GLOBALLY_OPTIMAL ==
      static_cast<int>(CurvatureFrameOptions::Smoothing::GloballyOptimal),
  "vtkCurvatureCycles::FieldSmoothings follows the core's CurvatureFrameOptions::Smoothing");

vtkCurvatureCycles::vtkCurvatureCycles()
{
  SetSharedCycleDefaults(this);
  const PipelineOptions pipeline;
  const CurvatureFrameOptions frame;
  const CycleMergeOptions merge;
  const CrossFieldOptions cross;
  const CombinedBasisOptions combined;
  this->AngleWeight = combined.AngleWeight;
  this->MaxLengthRatio = combined.MaxLengthRatio;
  this->RootsPerCycle = combined.RootsPerCycle;
  this->Weighting = static_cast<int>(pipeline.Weighting);
  this->SecondSet = static_cast<int>(pipeline.SecondSet);
  this->Pair = pipeline.Pair;
  this->Estimator = static_cast<int>(frame.Method);
  this->AreaWeighted = frame.AreaWeighted;
  this->NeighborhoodRings = frame.NeighborhoodRings;
  this->FieldSmoothing = static_cast<int>(frame.FieldSmoothing);
  this->FieldAlignment = cross.FieldAlignment;
  this->SmoothingIterations = frame.SmoothingIterations;
  this->TurbulenceThreshold = frame.TurbulenceThreshold;
  this->SearchVerifiedChoice = merge.SearchVerifiedChoice;
  this->SetNumberOfOutputPorts(2);
}

vtkCurvatureCycles::~vtkCurvatureCycles() = default;

int vtkCurvatureCycles::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

namespace
{

/** The chain's options of the filter's parameters; the rest keeps the core defaults. */
ChainOptions OptionsOf(vtkCurvatureCycles* self)
{
  ChainOptions o;
  o.Weighting = static_cast<WeightField>(self->GetWeighting());
  o.SecondSet = static_cast<SecondSetKind>(self->GetSecondSet());
  o.Pair = self->GetPair() && o.SecondSet == SecondSetKind::None;
  o.Frame.Method = static_cast<CurvatureFrameOptions::Estimator>(self->GetEstimator());
  o.Frame.AreaWeighted = self->GetAreaWeighted();
  o.Frame.NeighborhoodRings = self->GetNeighborhoodRings();
  o.Frame.TurbulenceThreshold = self->GetTurbulenceThreshold();
  o.Frame.FieldSmoothing = static_cast<CurvatureFrameOptions::Smoothing>(self->GetFieldSmoothing());
  o.Frame.CrossField.FieldAlignment = self->GetFieldAlignment();
  o.Frame.SmoothingIterations = self->GetSmoothingIterations();
  o.Cycles.Tree = static_cast<TreeKind>(self->GetTreeType());
  o.Cycles.Tighten = self->GetTighten();
  o.RootPoint = self->GetRootPointId();
  o.Prepare = RepairsOf(self);
  o.Merge.SearchVerifiedChoice = self->GetSearchVerifiedChoice();
  // COMBINED: the shortest bases of both metrics and the greedy over them (the chain's
  // CombinedSelection, as --curvature sets it).
  const bool combined = self->GetBasisMethod() == vtkCurvatureCycles::COMBINED;
  o.Basis = BasisOptionsOf(combined ? vtkCurvatureCycles::SHORTEST : self->GetBasisMethod(),
    self->GetShortestBasisTolerance());
  o.CombinedSelection = combined;
  o.Combined.AngleWeight = self->GetAngleWeight();
  o.Combined.MaxLengthRatio = self->GetMaxLengthRatio();
  o.Combined.RootsPerCycle = self->GetRootsPerCycle();
  return o;
}

} // namespace

int vtkCurvatureCycles::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* cycles = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* decomposition = vtkPolyData::GetData(outputVector, 1);
  if (input == nullptr || cycles == nullptr || decomposition == nullptr)
  {
    vtkErrorMacro(<< "Input and outputs must be vtkPolyData.");
    return 0;
  }
  if (this->SecondSet == OTHER_FIELD &&
    (this->Weighting == NO_FIELD || this->Weighting == NEARER_ANGLE))
  {
    vtkErrorMacro(<< "SecondSet OTHER_FIELD merges the minimum and maximum curvature sets: set "
                     "Weighting to MINIMUM_CURVATURE or MAXIMUM_CURVATURE, or choose another "
                     "SecondSet (NEARER_ANGLE follows both fields in one set: SecondSet "
                     "NO_SECOND_SET).");
    return 0;
  }
  if (this->BasisMethod == COMBINED &&
    (this->Weighting != NEARER_ANGLE || this->SecondSet != NO_SECOND_SET))
  {
    vtkErrorMacro(<< "BasisMethod COMBINED selects from the Euclidean and the nearer-metric "
                     "shortest bases: set Weighting to NEARER_ANGLE and SecondSet to "
                     "NO_SECOND_SET, or choose another BasisMethod.");
    return 0;
  }
  // vtkSetClampMacro lets NaN through; a NaN weight or bound would make the rankings of the
  // stages meaningless (and their sorts undefined), so it is refused by name.
  const std::pair<const char*, double> numbers[] = { { "AngleWeight", this->AngleWeight },
    { "MaxLengthRatio", this->MaxLengthRatio },
    { "TurbulenceThreshold", this->TurbulenceThreshold },
    { "FieldAlignment", this->FieldAlignment },
    { "ShortestBasisTolerance", this->ShortestBasisTolerance } };
  for (const auto& number : numbers)
  {
    if (std::isnan(number.second))
    {
      vtkErrorMacro(<< number.first
                    << " is NaN: set it to a number (see the class documentation "
                       "for its range and default).");
      return 0;
    }
  }
  // Under MPI the whole surface is gathered onto rank 0, as vtkFundamentalCycles does; the
  // other ranks give an empty output.
  GatheredSurfaces gathered;
  int status = 1;
  if (!UseWholeSurfaces(this, { &input }, gathered, status))
  {
    return status;
  }
  OptionNames names;
  names.Merge = this->SecondSet == NO_SECOND_SET ? "" : "SecondSet";
  names.SetNames[0] = this->Weighting == MAXIMUM_CURVATURE ? "max" : "min";
  names.SetNames[1] = this->SecondSet == SHORTEST_PATHS ? "shortest-path"
    : this->Weighting == MAXIMUM_CURVATURE              ? "min"
                                                        : "max";
  const ChainResult run = RunChain(input, OptionsOf(this), names);
  ReportMessages(this, run.Messages);
  if (!run.Computed)
  {
    return 0;
  }
  cycles->ShallowCopy(run.Result);
  decomposition->ShallowCopy(run.Decomposition);
  return 1;
}

void vtkCurvatureCycles::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Weighting: " << this->Weighting << "\n";
  os << indent << "SecondSet: " << this->SecondSet << "\n";
  os << indent << "BasisMethod: " << this->BasisMethod << "\n";
  os << indent << "ShortestBasisTolerance: " << this->ShortestBasisTolerance << "\n";
  os << indent << "AngleWeight: " << this->AngleWeight << "\n";
  os << indent << "MaxLengthRatio: " << this->MaxLengthRatio << "\n";
  os << indent << "RootsPerCycle: " << this->RootsPerCycle << "\n";
  os << indent << "Pair: " << this->Pair << "\n";
  os << indent << "Estimator: "
     << (this->Estimator == NORMAL_COVARIANCE ? "NormalCovariance" : "CurvatureTensor") << "\n";
  os << indent << "AreaWeighted: " << (this->AreaWeighted ? "On" : "Off") << "\n";
  os << indent << "NeighborhoodRings: " << this->NeighborhoodRings << "\n";
  os << indent << "FieldSmoothing: "
     << (this->FieldSmoothing == GLOBALLY_OPTIMAL ? "GloballyOptimal" : "Laplacian") << "\n";
  os << indent << "FieldAlignment: " << this->FieldAlignment << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "TurbulenceThreshold: " << this->TurbulenceThreshold << "\n";
  os << indent << "TreeType: " << this->TreeType << "\n";
  os << indent << "Tighten: " << this->Tighten << "\n";
  os << indent << "RootPointId: " << this->RootPointId << "\n";
  os << indent << "MergeDuplicatePoints: " << this->MergeDuplicatePoints << "\n";
  os << indent << "MergeTolerance: " << this->MergeTolerance << "\n";
  os << indent << "SplitNonManifold: " << this->SplitNonManifold << "\n";
  os << indent << "SearchVerifiedChoice: " << this->SearchVerifiedChoice << "\n";
}
