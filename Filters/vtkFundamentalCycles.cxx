// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFundamentalCycles.h"

#include "FundamentalCycles.h"
#include "SurfaceMesh.h"
#include "vtkCurvatureCyclesConversion.h"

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

vtkStandardNewMacro(vtkFundamentalCycles);

namespace
{
using namespace curvaturecycles;

const char* TreeTypeName(int t)
{
  return t == vtkFundamentalCycles::BREADTH_FIRST_TREE ? "BreadthFirst"
    : t == vtkFundamentalCycles::SHORTEST_PATH_TREE    ? "ShortestPath"
                                                       : "MinimumSpanningTree";
}

template <typename ArrayT>
vtkNew<ArrayT> NamedArray(const char* name, int components = 1)
{
  vtkNew<ArrayT> a;
  a->SetName(name);
  a->SetNumberOfComponents(components);
  return a;
}

bool ReportProgress(void* self, double fraction)
{
  auto* filter = static_cast<vtkFundamentalCycles*>(self);
  filter->UpdateProgress(0.2 + 0.8 * fraction);
  return !filter->GetAbortExecute();
}

/** Per-component topology as field data. */
void WriteComponentFieldData(const SurfaceMesh& mesh, vtkFieldData* fd)
{
  auto genus = NamedArray<vtkIntArray>("Genus");
  auto loops = NamedArray<vtkIntArray>("BoundaryLoops");
  auto chi = NamedArray<vtkIntArray>("EulerCharacteristic");
  auto valid = NamedArray<vtkCharArray>("ComponentValid");
  for (const ComponentInfo& ci : mesh.Components)
  {
    genus->InsertNextValue(ci.Genus);
    loops->InsertNextValue(ci.BoundaryLoops);
    chi->InsertNextValue(ci.EulerCharacteristic);
    valid->InsertNextValue(ci.Valid() ? 1 : 0);
  }
  fd->AddArray(genus);
  fd->AddArray(loops);
  fd->AddArray(chi);
  fd->AddArray(valid);
}

/** Port 0: one closed polyline per cycle, with its own points. */
void WriteCycles(const SurfaceMesh& mesh, const CycleSet& set, vtkPolyData* input, vtkPolyData* out)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  auto origIds = NamedArray<vtkIdTypeArray>("vtkOriginalPointIds");
  auto cycleId = NamedArray<vtkIntArray>("CycleId");
  auto comp = NamedArray<vtkIntArray>("Component");
  auto count = NamedArray<vtkIntArray>("EdgeCount");
  auto length = NamedArray<vtkDoubleArray>("Length");
  auto gen = NamedArray<vtkIdTypeArray>("GeneratorEdge", 2);
  auto boundary = NamedArray<vtkCharArray>("BoundaryLoop");
  vtkPointData* outPd = out->GetPointData();
  outPd->CopyAllocate(input->GetPointData());
  for (size_t i = 0; i < set.Cycles.size(); ++i)
  {
    const Cycle& c = set.Cycles[i];
    const vtkIdType first = points->GetNumberOfPoints();
    lines->InsertNextCell(static_cast<vtkIdType>(c.Vertices.size()) + 1);
    for (Id v : c.Vertices)
    {
      const vtkIdType p = points->InsertNextPoint(&mesh.Points[3 * static_cast<size_t>(v)]);
      outPd->CopyData(input->GetPointData(), v, p);
      origIds->InsertNextValue(v);
      lines->InsertCellPoint(p);
    }
    lines->InsertCellPoint(first);
    cycleId->InsertNextValue(static_cast<int>(i));
    comp->InsertNextValue(c.Component);
    count->InsertNextValue(static_cast<int>(c.Edges.size()));
    length->InsertNextValue(c.Length);
    const Id e = c.GeneratorEdge;
    gen->InsertNextTuple2(e == NoId ? -1 : mesh.EdgeVertices[e][0], e == NoId ? -1 : mesh.EdgeVertices[e][1]);
    boundary->InsertNextValue(c.IsBoundaryLoop ? 1 : 0);
  }
  out->SetPoints(points);
  out->SetLines(lines);
  outPd->AddArray(origIds);
  vtkCellData* cd = out->GetCellData();
  cd->AddArray(cycleId);
  cd->AddArray(comp);
  cd->AddArray(count);
  cd->AddArray(length);
  cd->AddArray(gen);
  cd->AddArray(boundary);
}

/** Port 1: one line per mesh edge with its role in the decomposition. */
void WriteDecomposition(const SurfaceMesh& mesh, const CycleSet& set, vtkPolyData* input, vtkPolyData* out)
{
  out->SetPoints(input->GetPoints());
  out->GetPointData()->PassData(input->GetPointData());
  vtkNew<vtkCellArray> lines;
  lines->AllocateExact(mesh.NumberOfEdges(), 2 * mesh.NumberOfEdges());
  auto role = NamedArray<vtkUnsignedCharArray>("EdgeRole");
  auto length = NamedArray<vtkDoubleArray>("CandidateLength");
  role->SetNumberOfTuples(mesh.NumberOfEdges());
  length->SetNumberOfTuples(mesh.NumberOfEdges());
  for (Id e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    const vtkIdType ids[2] = { mesh.EdgeVertices[e][0], mesh.EdgeVertices[e][1] };
    lines->InsertNextCell(2, ids);
    role->SetValue(e, static_cast<unsigned char>(set.Roles.empty() ? EdgeRole::Ignored : set.Roles[e]));
    length->SetValue(e, set.CandidateLength.empty() ? 0.0 : set.CandidateLength[e]);
  }
  out->SetLines(lines);
  out->GetCellData()->AddArray(role);
  out->GetCellData()->AddArray(length);
}

} // namespace

vtkFundamentalCycles::vtkFundamentalCycles()
{
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "EdgeWeights");
}

vtkFundamentalCycles::~vtkFundamentalCycles() = default;

int vtkFundamentalCycles::RequestData(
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
  const SoupConversion conv = PolyDataToSoup(input);
  if (conv.Soup.NumberOfFaces() == 0)
  {
    vtkErrorMacro(<< "The input has no polygons (" << input->GetNumberOfPoints() << " points, "
                  << conv.Lines << " lines, " << conv.Verts
                  << " verts): fundamental cycles need a surface made of polygons.");
    return 0;
  }
  const SurfaceMesh mesh = BuildSurfaceMesh(conv.Soup);
  this->UpdateProgress(0.2);
  const std::string problems = DescribeDiagnostics(mesh.Diagnostics);
  const std::string invalid = DescribeInvalidComponents(mesh);
  if (!invalid.empty())
  {
    vtkErrorMacro(<< "Skipping components that have no well-defined genus: " << invalid
                  << ". Mesh diagnostics: " << problems
                  << ". The other components are processed.");
  }
  else if (!problems.empty())
  {
    vtkWarningMacro(<< "Input repaired or partly ignored: " << problems << ".");
  }

  // Edge weights: the EdgeWeights contract if present, else the WeightMode.
  std::vector<double> weights;
  vtkDataArray* array = this->GetInputArrayToProcess(0, inputVector);
  if (this->TreeType == MINIMUM_SPANNING_TREE)
  {
    if (array != nullptr)
    {
      if (array->GetNumberOfComponents() < conv.MaxPolygonSize)
      {
        vtkWarningMacro(<< "Edge weight array '" << array->GetName() << "' has "
                        << array->GetNumberOfComponents() << " components but polygons have up to "
                        << conv.MaxPolygonSize << " sides; sides without a weight use their length.");
      }
      weights = EdgeWeightsFromSides(mesh, SideValuesFromCellArray(conv, array));
    }
    else if (this->WeightMode == EDGE_LENGTH_WEIGHTS)
    {
      weights.resize(mesh.NumberOfEdges());
      for (Id e = 0; e < mesh.NumberOfEdges(); ++e)
      {
        weights[e] = mesh.EdgeLength(e);
      }
    }
  }

  FundamentalCycleOptions options;
  options.Tree = static_cast<TreeKind>(this->TreeType);
  options.Length = this->LengthMeasure == HOP_LENGTH ? CycleLength::Hops : CycleLength::Geometric;
  options.Selection = this->SelectionMethod == MATROID_SELECTION ? SelectionMethod::Matroid
                                                                 : SelectionMethod::RepeatedBridges;
  options.Tighten = this->Tighten;
  options.WiderTightening = this->WiderTightening;
  options.BoundaryGenerators = this->BoundaryGenerators;
  if (this->RootPointId >= 0)
  {
    if (this->RootPointId >= input->GetNumberOfPoints() ||
      mesh.VertexComponent[this->RootPointId] == NoId)
    {
      vtkWarningMacro(<< "RootPointId " << this->RootPointId
                      << " is not a point of any face; using the default roots.");
    }
    else
    {
      options.Roots.assign(mesh.Components.size(), NoId);
      options.Roots[mesh.VertexComponent[this->RootPointId]] = static_cast<Id>(this->RootPointId);
    }
  }
  const CycleSet set = ComputeFundamentalCycles(mesh, weights, options, &ReportProgress, this);
  if (this->GetAbortExecute())
  {
    return 1;
  }
  WriteCycles(mesh, set, input, cycles);
  WriteDecomposition(mesh, set, input, decomposition);
  for (vtkPolyData* out : { cycles, decomposition })
  {
    WriteComponentFieldData(mesh, out->GetFieldData());
    vtkNew<vtkStringArray> method;
    method->SetName("SelectionMethod");
    method->InsertNextValue(this->SelectionMethod == MATROID_SELECTION ? "Matroid" : "RepeatedBridges");
    out->GetFieldData()->AddArray(method);
    vtkNew<vtkStringArray> tree;
    tree->SetName("TreeType");
    tree->InsertNextValue(TreeTypeName(this->TreeType));
    out->GetFieldData()->AddArray(tree);
  }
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
  os << indent << "TreeType: " << TreeTypeName(this->TreeType) << "\n";
  os << indent << "WeightMode: " << (this->WeightMode == UNIFORM_WEIGHTS ? "Uniform" : "EdgeLength")
     << "\n";
  os << indent << "LengthMeasure: " << (this->LengthMeasure == HOP_LENGTH ? "Hops" : "Geometric")
     << "\n";
  os << indent << "SelectionMethod: "
     << (this->SelectionMethod == MATROID_SELECTION ? "Matroid" : "RepeatedBridges") << "\n";
  os << indent << "Tighten: " << this->Tighten << "\n";
  os << indent << "WiderTightening: " << this->WiderTightening << "\n";
  os << indent << "BoundaryGenerators: " << this->BoundaryGenerators << "\n";
  os << indent << "RootPointId: " << this->RootPointId << "\n";
}
