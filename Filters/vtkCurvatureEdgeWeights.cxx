// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvatureEdgeWeights.h"
#include "Alignment.h"
#include "ArrayNames.h"

#include "EdgeWeighting.h"
#include "Parallel/vtkCurvatureCyclesParallel.h"
#include "vtkCurvatureCyclesConversion.h"
#include "vtkCurvatureCyclesStages.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace ArrayNames = curvaturecycles::ArrayNames;

vtkStandardNewMacro(vtkCurvatureEdgeWeights);

namespace
{
using namespace curvaturecycles;

const char* FieldName(int direction)
{
  return direction == vtkCurvatureEdgeWeights::MAXIMUM ? ArrayNames::MaxCurvatureDirection
                                                       : ArrayNames::MinCurvatureDirection;
}

std::vector<double> ReadVectors(vtkDataArray* array)
{
  std::vector<double> values(3 * static_cast<size_t>(array->GetNumberOfTuples()));
  for (vtkIdType p = 0; p < array->GetNumberOfTuples(); ++p)
  {
    array->GetTuple(p, &values[3 * static_cast<size_t>(p)]);
  }
  return values;
}

std::vector<std::uint8_t> ReadFlags(vtkDataArray* array, vtkIdType numberOfPoints)
{
  std::vector<std::uint8_t> flags;
  if (array != nullptr && array->GetNumberOfTuples() == numberOfPoints)
  {
    flags.resize(numberOfPoints);
    for (vtkIdType p = 0; p < numberOfPoints; ++p)
    {
      flags[p] = array->GetComponent(p, 0) != 0.0;
    }
  }
  return flags;
}

/** Port 0 contract: component i of cell c weights side i; strips and other cells hold 0. */
vtkSmartPointer<vtkDoubleArray> MakeCellWeights(
  const SoupConversion& conv, vtkIdType numberOfCells, const std::vector<double>& weights)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(ArrayNames::EdgeWeights);
  array->SetNumberOfComponents(static_cast<int>(std::max<vtkIdType>(1, conv.MaxPolygonSize)));
  array->SetNumberOfTuples(numberOfCells);
  array->Fill(0.0);
  for (Id f = 0; f < conv.Soup.NumberOfFaces(); ++f)
  {
    if (conv.FromStrip[f])
    {
      continue;
    }
    for (Id c = conv.Soup.Offsets[f]; c < conv.Soup.Offsets[f + 1]; ++c)
    {
      array->SetComponent(conv.FaceCell[f], c - conv.Soup.Offsets[f], weights[c]);
    }
  }
  return array;
}

/** Port 1: one line per undirected edge with its weight. */
void MakeEdgeLines(vtkPolyData* input, const SoupConversion& conv,
  const std::vector<double>& weights, vtkPolyData* lines)
{
  const UndirectedEdges edges = ListUndirectedEdges(conv.Soup);
  const vtkIdType ne = static_cast<vtkIdType>(edges.Side.size());
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfValues(ne + 1);
  connectivity->SetNumberOfValues(2 * ne);
  auto weight = vtkSmartPointer<vtkDoubleArray>::New();
  weight->SetName(ArrayNames::EdgeWeight);
  weight->SetNumberOfValues(ne);
  for (vtkIdType e = 0; e < ne; ++e)
  {
    offsets->SetValue(e, 2 * e);
    connectivity->SetValue(2 * e, edges.Ends[2 * e]);
    connectivity->SetValue(2 * e + 1, edges.Ends[2 * e + 1]);
    weight->SetValue(e, weights[edges.Side[e]]);
  }
  offsets->SetValue(ne, 2 * ne);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, connectivity);
  lines->SetPoints(input->GetPoints());
  lines->SetLines(cells);
  lines->GetPointData()->PassData(input->GetPointData());
  lines->GetCellData()->AddArray(weight);
}

/** Direction Nearer: the frame of vtkCurvatureFrame's point arrays, read by name (the min
 * direction is input array 0, which DescribeNearerSelection made sure names it); false when
 * one is missing or malformed. */
bool ReadNearerFrame(vtkPolyData* input, vtkDataArray* minDirection, CurvatureField& frame)
{
  vtkPointData* pd = input->GetPointData();
  vtkDataArray* maxDirection = pd->GetArray(ArrayNames::MaxCurvatureDirection);
  vtkDataArray* k1 = pd->GetArray(ArrayNames::MinCurvature);
  vtkDataArray* k2 = pd->GetArray(ArrayNames::MaxCurvature);
  const vtkIdType np = input->GetNumberOfPoints();
  if (maxDirection == nullptr || maxDirection->GetNumberOfComponents() != 3 ||
    maxDirection->GetNumberOfTuples() != np || k1 == nullptr || k1->GetNumberOfTuples() != np ||
    k2 == nullptr || k2->GetNumberOfTuples() != np)
  {
    return false;
  }
  frame.MinDirection = ReadVectors(minDirection);
  frame.MaxDirection = ReadVectors(maxDirection);
  for (vtkIdType p = 0; p < np; ++p)
  {
    frame.MinCurvature.push_back(k1->GetComponent(p, 0));
    frame.MaxCurvature.push_back(k2->GetComponent(p, 0));
  }
  return true;
}

/**
 * Under MPI (collective): the length term's unit is the mean side length of the whole
 * surface, not of the piece (sides of DUPLICATECELL ghosts are counted by their owner).
 */
bool GlobalLengthUnit(vtkPolyData* input, const SoupConversion& conv, double& unit)
{
  vtkDataArray* ghosts = input->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName());
  std::vector<bool> owned(conv.Soup.NumberOfFaces(), true);
  for (Id f = 0; ghosts != nullptr && f < conv.Soup.NumberOfFaces(); ++f)
  {
    owned[f] = (static_cast<int>(ghosts->GetTuple1(conv.FaceCell[f])) &
                 vtkDataSetAttributes::DUPLICATECELL) == 0;
  }
  double sum = 0.0;
  long long count = 0;
  SideLengthSum(conv.Soup, owned, sum, count);
  std::vector<double> global = { sum, static_cast<double>(count) };
  if (!SumOverRanks(global))
  {
    return false;
  }
  unit = global[1] > 0.0 && global[0] > 0.0 ? global[0] / global[1] : 0.0;
  return true;
}
} // namespace

vtkCurvatureEdgeWeights::vtkCurvatureEdgeWeights()
{
  const EdgeWeightOptions weights;
  this->UseHubs = weights.UseHubs;
  this->HubWeight = weights.HubWeight;
  this->LengthWeight = weights.LengthWeight;
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, FieldName(this->Direction));
  this->SetInputArrayToProcess(
    1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, ArrayNames::Singular);
}

vtkCurvatureEdgeWeights::~vtkCurvatureEdgeWeights() = default;

void vtkCurvatureEdgeWeights::SetDirection(int direction)
{
  direction = std::min(std::max(direction, static_cast<int>(MINIMUM)), static_cast<int>(NEARER));
  if (direction != this->Direction)
  {
    this->Direction = direction;
    this->Modified();
  }
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, FieldName(this->Direction));
}

std::string vtkCurvatureEdgeWeights::DescribeMissingField(vtkDataArray* field, vtkIdType np)
{
  // The array input 0 selects: Direction's default, or one chosen by SetInputArrayToProcess.
  vtkInformation* info = this->GetInputArrayInformation(0);
  const char* selected = info != nullptr && info->Has(vtkDataObject::FIELD_NAME())
    ? info->Get(vtkDataObject::FIELD_NAME())
    : nullptr;
  const std::string name = selected != nullptr ? selected : FieldName(this->Direction);
  const bool byDirection = name == FieldName(this->Direction);
  std::ostringstream s;
  s << "The point array '" << name << "' to follow";
  if (byDirection)
  {
    s << " (Direction " << this->GetDirectionAsString() << ")";
  }
  if (field == nullptr)
  {
    s << " is missing";
  }
  else
  {
    s << " has " << field->GetNumberOfComponents() << " components and "
      << field->GetNumberOfTuples() << " tuples; a line field needs 3 per point (" << np
      << " points)";
  }
  s << ": " << (byDirection ? "run vtkCurvatureFrame first, or select" : "select")
    << " a field with SetInputArrayToProcess(0, 0, 0, "
       "vtkDataObject::FIELD_ASSOCIATION_POINTS, name).";
  return s.str();
}

std::string vtkCurvatureEdgeWeights::DescribeNearerSelection(vtkPolyData* input)
{
  // Nearer reads both principal directions of vtkCurvatureFrame by name; input array 0 must
  // still be the minimum direction SetDirectionToNearer() selected. Anything else (most
  // often SetInputArrayToProcess(0, ..., MaxCurvatureDirection) after SetDirectionToNearer())
  // would be ignored, and the weights would not be what the caller asked for.
  vtkInformation* info = this->GetInputArrayInformation(0);
  const char* selected = info != nullptr && info->Has(vtkDataObject::FIELD_NAME())
    ? info->Get(vtkDataObject::FIELD_NAME())
    : nullptr;
  const int association = info != nullptr && info->Has(vtkDataObject::FIELD_ASSOCIATION())
    ? info->Get(vtkDataObject::FIELD_ASSOCIATION())
    : vtkDataObject::FIELD_ASSOCIATION_POINTS;
  vtkDataArray* chosen = this->GetInputArrayToProcess(0, input);
  vtkDataArray* minimum = input->GetPointData()->GetArray(ArrayNames::MinCurvatureDirection);
  const bool byName = selected != nullptr &&
    std::string(selected) == ArrayNames::MinCurvatureDirection &&
    association == vtkDataObject::FIELD_ASSOCIATION_POINTS;
  if (byName || (chosen != nullptr && chosen == minimum))
  {
    return std::string();
  }
  std::ostringstream s;
  s << "Direction Nearer weighs each side by its angle to the nearer of the two principal "
       "directions and reads them by name, the point arrays "
    << ArrayNames::MinCurvatureDirection << " and " << ArrayNames::MaxCurvatureDirection
    << " of vtkCurvatureFrame; but input array 0 selects ";
  if (selected != nullptr)
  {
    s << "'" << selected << "'"
      << (association == vtkDataObject::FIELD_ASSOCIATION_POINTS ? "" : " (not a point array)");
  }
  else
  {
    s << "an array by attribute type"
      << (chosen != nullptr && chosen->GetName() != nullptr
             ? std::string(" ('") + chosen->GetName() + "')"
             : std::string());
  }
  s << ", which Nearer would ignore. To follow that one field, use Direction Minimum "
       "(SetDirectionToMinimum() first, then SetInputArrayToProcess(0, ...)); for Nearer, call "
       "SetDirectionToNearer() last (it selects "
    << ArrayNames::MinCurvatureDirection << ").";
  return s.str();
}

const char* vtkCurvatureEdgeWeights::GetDirectionAsString()
{
  return this->Direction == MAXIMUM ? "Maximum" : this->Direction == NEARER ? "Nearer" : "Minimum";
}

int vtkCurvatureEdgeWeights::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData *input, *output, *lines;
  if (!TwoOutputRequest(this, inputVector, outputVector, input, output, lines))
  {
    return 0;
  }
  // Under MPI each rank weights the sides of its own piece: a side needs the field at its
  // two ends only, which the piece has (the frame made them equal to the serial values).
  const bool pieces = NumberOfProcesses() > 1;
  const SoupConversion conv = PolyDataToSoup(input);
  double lengthUnit = 0.0; // the core's default: the mean side length of this soup
  // The same property on every rank: all skip the collective together.
  if (pieces && this->LengthWeight != 0.0 && !GlobalLengthUnit(input, conv, lengthUnit))
  {
    vtkErrorMacro(<< "Summing the side lengths over the ranks failed.");
    return 0;
  }
  if (pieces && input->GetNumberOfPoints() == 0)
  {
    output->ShallowCopy(input);
    return 1;
  }
  output->ShallowCopy(input);
  if (this->Direction == NEARER)
  {
    const std::string misread = this->DescribeNearerSelection(input);
    if (!misread.empty())
    {
      vtkErrorMacro(<< misread);
      return 0;
    }
  }
  vtkDataArray* field = this->GetInputArrayToProcess(0, input);
  const vtkIdType np = input->GetNumberOfPoints();
  if (field == nullptr || field->GetNumberOfComponents() != 3 || field->GetNumberOfTuples() != np)
  {
    vtkErrorMacro(<< this->DescribeMissingField(field, np));
    return 0;
  }
  if (this->Direction == NEARER)
  {
    CurvatureField frame;
    if (!ReadNearerFrame(input, field, frame))
    {
      vtkErrorMacro(<< "Direction Nearer needs the point arrays "
                    << ArrayNames::MinCurvatureDirection << ", "
                    << ArrayNames::MaxCurvatureDirection << " (3 components), "
                    << ArrayNames::MinCurvature << " and " << ArrayNames::MaxCurvature
                    << " (1 component), one tuple per point: run vtkCurvatureFrame first.");
      return 0;
    }
    const std::vector<double> nearer = NearerSideWeights(conv.Soup, frame);
    output->GetCellData()->AddArray(MakeCellWeights(conv, input->GetNumberOfCells(), nearer));
    MakeEdgeLines(input, conv, nearer, lines);
    this->UpdateProgress(1.0);
    return 1;
  }
  EdgeWeightOptions options;
  options.UseHubs = this->UseHubs;
  options.HubWeight = this->HubWeight;
  options.LengthWeight = this->LengthWeight;
  options.LengthUnit = lengthUnit;
  options.For = SMPFor;
  const EdgeWeights weights = ComputeEdgeWeights(
    conv.Soup, ReadVectors(field), ReadFlags(this->GetInputArrayToProcess(1, input), np), options);
  this->UpdateProgress(0.7);

  const std::string bad = DescribeBadSides(weights, conv, conv.Soup);
  if (!bad.empty())
  {
    vtkWarningMacro(<< "Bad input: " << bad << "those sides get weight pi/2.");
  }
  if (input->GetNumberOfStrips() > 0)
  {
    vtkWarningMacro(<< input->GetNumberOfStrips()
                    << " triangle strips: their sides are weighted on output port 1 only "
                       "(EdgeWeights holds 0 there); run vtkTriangleFilter first.");
  }
  output->GetCellData()->AddArray(
    MakeCellWeights(conv, input->GetNumberOfCells(), weights.Weights));
  MakeEdgeLines(input, conv, weights.Weights, lines);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkCurvatureEdgeWeights::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Direction: " << this->GetDirectionAsString() << "\n";
  os << indent << "UseHubs: " << (this->UseHubs ? "On" : "Off") << "\n";
  os << indent << "HubWeight: " << this->HubWeight << "\n";
  os << indent << "LengthWeight: " << this->LengthWeight << "\n";
}
