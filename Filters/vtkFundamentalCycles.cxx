// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFundamentalCycles.h"
#include "ArrayNames.h"

#include "CycleBasis.h"
#include "FundamentalCycles.h"
#include "MeshRepair.h"
#include "Parallel/vtkCurvatureCyclesParallel.h"
#include "PrepareSurface.h"
#include "SurfaceMesh.h"
#include "vtkCurvatureCyclesConversion.h"
#include "vtkCurvatureCyclesStages.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCharArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <numeric>
#include <string>

namespace ArrayNames = curvaturecycles::ArrayNames;

vtkStandardNewMacro(vtkFundamentalCycles);

namespace
{
using namespace curvaturecycles;

bool ReportProgress(void* self, double fraction)
{
  auto* filter = static_cast<vtkFundamentalCycles*>(self);
  filter->UpdateProgress(0.2 + 0.8 * fraction);
  return !filter->GetAbortExecute();
}

} // namespace

// The VTK enums are the core's, value for value (CycleOptions casts between them).
static_assert(
  vtkFundamentalCycles::MINIMUM_SPANNING_TREE == static_cast<int>(TreeKind::MinimumSpanning) &&
  vtkFundamentalCycles::BREADTH_FIRST_TREE == static_cast<int>(TreeKind::BreadthFirst) &&
  vtkFundamentalCycles::SHORTEST_PATH_TREE == static_cast<int>(TreeKind::ShortestPath));
static_assert(vtkFundamentalCycles::UNIFORM_WEIGHTS == static_cast<int>(WeightMode::Uniform) &&
  vtkFundamentalCycles::EDGE_LENGTH_WEIGHTS == static_cast<int>(WeightMode::EdgeLength));
static_assert(vtkFundamentalCycles::HOP_LENGTH == static_cast<int>(CycleLength::Hops) &&
  vtkFundamentalCycles::GEOMETRIC_LENGTH == static_cast<int>(CycleLength::Geometric) &&
  vtkFundamentalCycles::WEIGHTED_LENGTH == static_cast<int>(CycleLength::Weighted));
static_assert(
  vtkFundamentalCycles::MATROID_SELECTION == static_cast<int>(SelectionMethod::Matroid) &&
  vtkFundamentalCycles::REPEATED_BRIDGES_SELECTION ==
    static_cast<int>(SelectionMethod::RepeatedBridges));
static_assert(
  vtkFundamentalCycles::TREE_COTREE_BASIS == static_cast<int>(BasisMethod::TreeCotree) &&
  vtkFundamentalCycles::SHORTEST_BASIS == static_cast<int>(BasisMethod::Shortest));
static_assert(vtkFundamentalCycles::TREE_EDGE == static_cast<int>(EdgeRole::Tree) &&
  vtkFundamentalCycles::COTREE_EDGE == static_cast<int>(EdgeRole::Cotree) &&
  vtkFundamentalCycles::GENERATOR_EDGE == static_cast<int>(EdgeRole::Generator) &&
  vtkFundamentalCycles::DANGLING_BRIDGE == static_cast<int>(EdgeRole::DanglingBridge) &&
  vtkFundamentalCycles::INTERNAL_BRIDGE == static_cast<int>(EdgeRole::InternalBridge) &&
  vtkFundamentalCycles::IGNORED_EDGE == static_cast<int>(EdgeRole::Ignored));

vtkFundamentalCycles::vtkFundamentalCycles()
{
  SetSharedCycleDefaults(this);
  const FundamentalCycleOptions cycles;
  this->WeightMode = static_cast<int>(cycles.Weights);
  this->LengthMeasure = static_cast<int>(cycles.Length);
  this->WeightedLengthEpsilon = cycles.WeightEpsilon;
  this->WeightTolerance = cycles.WeightTolerance;
  this->SelectionMethod = static_cast<int>(cycles.Selection);
  this->WiderTightening = cycles.WiderTightening;
  this->BoundaryGenerators = cycles.BoundaryGenerators;
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, ArrayNames::EdgeWeights);
}

vtkFundamentalCycles::~vtkFundamentalCycles() = default;

namespace
{

FundamentalCycleOptions CycleOptions(vtkFundamentalCycles* self)
{
  FundamentalCycleOptions options;
  options.Tree = static_cast<TreeKind>(self->GetTreeType());
  options.Weights = static_cast<WeightMode>(self->GetWeightMode());
  options.Length = static_cast<CycleLength>(self->GetLengthMeasure());
  options.WeightEpsilon = self->GetWeightedLengthEpsilon();
  options.WeightTolerance = self->GetWeightTolerance();
  options.Selection = static_cast<SelectionMethod>(self->GetSelectionMethod());
  options.Tighten = self->GetTighten();
  options.WiderTightening = self->GetWiderTightening();
  options.BoundaryGenerators = self->GetBoundaryGenerators();
  // The root names an input point; after splitting, its first copy is the point itself.
  options.RootPoint = RootPointOf(self->GetRootPointId());
  options.For = SMPFor;
  return options;
}

} // namespace

int vtkFundamentalCycles::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData *input, *cycles, *decomposition;
  if (!TwoOutputRequest(this, inputVector, outputVector, input, cycles, decomposition))
  {
    return 0;
  }
  // Under MPI the whole surface is needed: gathered onto rank 0, the other ranks give an
  // empty output (Parallel/vtkCurvatureCyclesParallel.h); one process takes the serial path.
  GatheredSurfaces gathered;
  int status = 1;
  if (!UseWholeSurfaces(this, { &input }, gathered, status))
  {
    return status;
  }
  if (input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
  {
    vtkErrorMacro(<< "The input has no polygons (" << input->GetNumberOfPoints() << " points, "
                  << input->GetNumberOfLines() << " lines, " << input->GetNumberOfVerts()
                  << " verts): fundamental cycles need a surface made of polygons.");
    return 0;
  }
  const PreparedInput pm = PrepareInput(input, RepairsOf(this));
  const SurfaceMesh& mesh = pm.Surface.Mesh;
  this->UpdateProgress(0.2);
  if (mesh.Components.empty())
  {
    vtkErrorMacro(<< "No usable faces: every polygon was dropped ("
                  << DescribeDiagnostics(mesh.Diagnostics) << ").");
    return 0;
  }
  StageMessages messages = SurfaceMessages(pm, OptionNames());
  const FundamentalCycleOptions options = CycleOptions(this);
  const std::vector<double> weights =
    TreeWeightsOfArray(pm, this->GetInputArrayToProcess(0, input), options, messages);
  RootMessage(mesh, this->RootPointId, OptionNames(), messages);
  ReportMessages(this, messages);
  const CycleBasisOptions basis = BasisOptionsOf(this->BasisMethod, this->ShortestBasisTolerance);
  // The basis metric: the same array's weights (its per-edge averages), else WeightMode.
  vtkDataArray* array = this->GetInputArrayToProcess(0, input);
  const std::vector<double> metric = MetricWeightsOfArray(pm, array);
  CycleBasisReport report;
  const CycleSet set =
    ComputeCycleBasis(mesh, weights, metric, options, basis, report, &ReportProgress, this);
  if (this->GetAbortExecute())
  {
    return 1;
  }
  if (!report.Error.empty())
  {
    vtkErrorMacro(<< DescribeBasisError(pm, report));
    return 0;
  }
  WriteCycleOutputs(pm, set, options, cycles, decomposition, nullptr, &report);
  bool anyValid = false;
  for (const ComponentInfo& ci : mesh.Components)
  {
    anyValid = anyValid || ci.Valid();
  }
  return anyValid ? 1 : 0;
}

void vtkFundamentalCycles::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BasisMethod: "
     << BasisMethodName(static_cast<curvaturecycles::BasisMethod>(this->BasisMethod)) << "\n";
  os << indent << "ShortestBasisTolerance: " << this->ShortestBasisTolerance << "\n";
  os << indent << "TreeType: " << TreeTypeName(static_cast<TreeKind>(this->TreeType)) << "\n";
  os << indent << "WeightMode: " << (this->WeightMode == UNIFORM_WEIGHTS ? "Uniform" : "EdgeLength")
     << "\n";
  os << indent << "LengthMeasure: "
     << (this->LengthMeasure == HOP_LENGTH           ? "Hops"
            : this->LengthMeasure == WEIGHTED_LENGTH ? "Weighted"
                                                     : "Geometric")
     << "\n";
  os << indent << "WeightedLengthEpsilon: " << this->WeightedLengthEpsilon << "\n";
  os << indent << "WeightTolerance: " << this->WeightTolerance << "\n";
  os << indent << "SelectionMethod: "
     << SelectionMethodName(static_cast<curvaturecycles::SelectionMethod>(this->SelectionMethod))
     << "\n";
  os << indent << "Tighten: " << this->Tighten << "\n";
  os << indent << "WiderTightening: " << this->WiderTightening << "\n";
  os << indent << "BoundaryGenerators: " << this->BoundaryGenerators << "\n";
  os << indent << "RootPointId: " << this->RootPointId << "\n";
  os << indent << "MergeDuplicatePoints: " << this->MergeDuplicatePoints << "\n";
  os << indent << "MergeTolerance: " << this->MergeTolerance << "\n";
  os << indent << "SplitNonManifold: " << this->SplitNonManifold << "\n";
}
