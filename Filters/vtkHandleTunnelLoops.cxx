// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHandleTunnelLoops.h"

#include "ArrayNames.h"
#include "HandleTunnel.h"
#include "Parallel/vtkCurvatureCyclesParallel.h"
#include "ShortestBasis.h"
#include "vtkCurvatureCyclesConversion.h"
#include "vtkCurvatureCyclesLoops.h"
#include "vtkCurvatureCyclesStages.h"

#include <vtkCellData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <sstream>

vtkStandardNewMacro(vtkHandleTunnelLoops);

namespace
{
using namespace curvaturecycles;

/** The g + g basis of every closed component: the shortest basis filtered by type. */
std::vector<Cycle> BasisLoops(const LinkingContext& context, std::vector<std::string>& problems)
{
  const SurfaceMesh& mesh = context.Mesh();
  const std::vector<Cycle> reference = ReferenceBasis(mesh);
  ShortestBasisOptions so;
  so.For = SMPFor;
  const ShortestBasisResult shortest = ComputeShortestBasis(mesh, {}, so);
  std::vector<Cycle> loops;
  for (Id c = 0; c < static_cast<Id>(mesh.Components.size()); ++c)
  {
    const ComponentInfo& ci = mesh.Components[c];
    if (!ci.Valid())
    {
      problems.push_back(context.Problem(c)); // "component c is not a valid surface (...)"
      continue;
    }
    if (ci.Genus == 0)
    {
      continue;
    }
    const ReferenceLinking ref = ComputeReferenceLinking(context, c, reference);
    if (!ref.Valid)
    {
      problems.push_back(ref.Problem);
      continue;
    }
    std::vector<Cycle> mine;
    for (const Cycle& cy : shortest.Cycles)
    {
      if (cy.Component == c)
      {
        mine.push_back(cy);
      }
    }
    size_t at = 0;
    const HandleTunnelBasis basis = ComputeHandleTunnelBasis(ref,
      [&](Cycle& next)
      {
        if (at >= mine.size())
        {
          return false;
        }
        next = mine[at++];
        return true;
      });
    if (!basis.Complete)
    {
      problems.push_back(basis.Problem);
    }
    loops.insert(loops.end(), basis.Loops.begin(), basis.Loops.end());
  }
  return loops;
}

} // namespace

vtkHandleTunnelLoops::vtkHandleTunnelLoops()
{
  const LinkingOptions defaults;
  this->OffsetFraction = defaults.OffsetFraction;
  this->ClearanceFraction = defaults.ClearanceFraction;
  this->RoundingTolerance = defaults.RoundingTolerance;
  this->CheckEmbedding = defaults.CheckEmbedding;
  this->SetNumberOfInputPorts(2);
}

vtkHandleTunnelLoops::~vtkHandleTunnelLoops() = default;

int vtkHandleTunnelLoops::FillInputPortInformation(int port, vtkInformation* info)
{
  FillLoopInputPortInformation(port, info);
  return 1;
}

int vtkHandleTunnelLoops::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  LoopInputs inputs;
  int status = 0;
  if (output == nullptr ||
    !LoopFilterInputs(this, inputVector, true,
      "The surface on input port 0 has no polygons: handles and tunnels are loops on a closed "
      "surface.",
      inputs, status))
  {
    return status;
  }
  vtkPolyData* cycles = inputs.Cycles;
  const PreparedInput& prepared = inputs.Prepared;
  const SurfaceMesh& mesh = prepared.Surface.Mesh;
  LinkingOptions options;
  options.OffsetFraction = this->OffsetFraction;
  options.ClearanceFraction = this->ClearanceFraction;
  options.RoundingTolerance = this->RoundingTolerance;
  options.CheckEmbedding = this->CheckEmbedding;
  options.For = SMPFor;
  const LinkingContext context(mesh, options);
  this->UpdateProgress(0.3);
  std::vector<Cycle> loops;
  std::vector<std::string> problems;
  if (cycles != nullptr)
  {
    const std::string error = ReadCycles(mesh, cycles, 1, loops);
    if (!error.empty())
    {
      vtkErrorMacro(<< error);
      return 0;
    }
  }
  else
  {
    loops = BasisLoops(context, problems);
  }
  this->UpdateProgress(0.6);
  const LoopClassification result = ClassifyLoops(context, loops);
  for (const std::string& p : result.ComponentProblems)
  {
    if (!p.empty() && std::find(problems.begin(), problems.end(), p) == problems.end())
    {
      problems.push_back(p);
    }
  }
  if (cycles != nullptr)
  {
    output->ShallowCopy(cycles);
  }
  else
  {
    WriteLoops(prepared, loops, output);
  }
  auto type = NamedArray<vtkIntArray>(ArrayNames::LoopType);
  for (LoopType t : result.Types)
  {
    type->InsertNextValue(static_cast<int>(t));
  }
  output->GetCellData()->AddArray(type);
  output->GetCellData()->SetActiveScalars(ArrayNames::LoopType);
  AddIntMatrix(output->GetFieldData(), ArrayNames::LinkingMatrix, result.LinkingMatrix,
    static_cast<vtkIdType>(loops.size()));
  AddStrings(output->GetFieldData(), ArrayNames::LoopProblems, problems);
  if (!problems.empty())
  {
    std::ostringstream why;
    for (size_t k = 0; k < problems.size(); ++k)
    {
      why << (k ? "; " : "") << problems[k];
    }
    vtkWarningMacro(<< "Some loops have no label (LoopType -1) or the basis is incomplete: "
                    << why.str() << ".");
  }
  return 1;
}

void vtkHandleTunnelLoops::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OffsetFraction: " << this->OffsetFraction << "\n";
  os << indent << "ClearanceFraction: " << this->ClearanceFraction << "\n";
  os << indent << "RoundingTolerance: " << this->RoundingTolerance << "\n";
  os << indent << "CheckEmbedding: " << this->CheckEmbedding << "\n";
}
