// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvatureCyclesStages.h"

#include "ArrayNames.h"
#include "Intersection.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCharArray.h>
#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <limits>
#include <sstream>

namespace curvaturecycles
{

PreparedInput PrepareInput(vtkPolyData* input, const PrepareOptions& options, StageTimes* times)
{
  StageTimes own;
  StageTimes& into = times != nullptr ? *times : own;
  StageClock clock;
  PreparedInput p;
  p.Input = input;
  p.Conversion = PolyDataToSoup(input);
  clock.Lap(StageNames::Convert, into);
  p.Surface = PrepareSurface(std::move(p.Conversion.Soup), options);
  p.Conversion.Soup = PolygonSoup();
  clock.Lap(StageNames::Connectivity, into);
  return p;
}

namespace
{

/** The error naming the components skipped; the others and the split hint only where true. */
std::string InvalidComponentsError(const PreparedSurface& surface, const RepairAdvice& advice,
  const OptionNames& names, const std::string& invalid)
{
  std::string text = "Skipping components that have no well-defined genus: " + invalid +
    ". Mesh diagnostics: " + DescribeDiagnostics(InputDiagnostics(surface));
  if (advice.Now.ValidComponents > 0)
  {
    text += ". The other components are processed";
    return text +
      (advice.SplitHelps ? "; " + names.SplitNonManifold + " may repair non-manifold ones." : ".");
  }
  return text + (advice.SplitHelps ? ". " + names.SplitNonManifold + " may repair them." : ".");
}

/** The warning for coincident boundary points, with the merge hint only where it helps. */
std::string SeamWarning(
  const PreparedSurface& surface, const RepairAdvice& advice, const OptionNames& names)
{
  std::string ids;
  for (Id v : surface.FirstSeamPoints)
  {
    ids += (ids.empty() ? "" : ", ") + std::to_string(v);
  }
  const std::string head = std::to_string(surface.SeamPoints) +
    " boundary points coincide (within " + names.MergeTolerance +
    ") with other boundary points (first: " + ids + ")";
  if (advice.MergeHelps)
  {
    std::string glued = std::to_string(advice.Merged.BoundaryLoops) +
      " boundary loops instead of " + std::to_string(advice.Now.BoundaryLoops);
    if (advice.Merged.Genus != advice.Now.Genus)
    {
      glued += " and genus " + std::to_string(advice.Merged.Genus) + " instead of " +
        std::to_string(advice.Now.Genus);
    }
    return head + ": probably an unmerged seam; glued, the surface has " + glued + ". " +
      names.MergePoints + " glues them.";
  }
  if (advice.MergeBreaks)
  {
    return head + ", but gluing them would not repair the surface: glued, " +
      std::to_string(advice.Merged.InvalidComponents) + " of its components would be invalid (" +
      std::to_string(advice.Merged.NonManifoldComponents) + " non-manifold) instead of " +
      std::to_string(advice.Now.InvalidComponents) + ". It is processed as given.";
  }
  return ""; // gluing them changes nothing that matters: no seam to report
}

} // namespace

void ReportMessages(vtkAlgorithm* algorithm, const StageMessages& messages)
{
  for (const std::string& error : messages.Errors)
  {
    vtkErrorWithObjectMacro(algorithm, << error);
  }
  ReportWarnings(algorithm, messages);
}

void ReportWarnings(vtkAlgorithm* algorithm, const StageMessages& messages)
{
  for (const std::string& warning : messages.Warnings)
  {
    vtkWarningWithObjectMacro(algorithm, << warning);
  }
}

StageMessages SurfaceMessages(const PreparedInput& prepared, const OptionNames& names)
{
  const PreparedSurface& surface = prepared.Surface;
  RepairAdvice advice;
  advice.Now = Summarize(surface);
  if (NeedsAdvice(surface))
  {
    // Try the repairs not asked for on the input, to suggest only those that help.
    advice = AdviseRepairs(PolyDataToSoup(prepared.Input).Soup, surface);
  }
  StageMessages m;
  const std::string invalid = DescribeInvalidComponents(surface.Mesh);
  const std::string problems = DescribeDiagnostics(InputDiagnostics(surface));
  if (!invalid.empty())
  {
    m.Errors.push_back(InvalidComponentsError(surface, advice, names, invalid));
  }
  else if (!problems.empty())
  {
    m.Warnings.push_back("Input repaired or partly ignored: " + problems + ".");
  }
  const std::string seam = surface.SeamPoints > 0 ? SeamWarning(surface, advice, names) : "";
  if (!seam.empty())
  {
    m.Warnings.push_back(seam);
  }
  return m;
}

std::vector<double> TreeWeightsOfArray(const PreparedInput& prepared, vtkDataArray* array,
  const FundamentalCycleOptions& options, StageMessages& messages)
{
  const SurfaceMesh& mesh = prepared.Surface.Mesh;
  if (array == nullptr)
  {
    return TreeEdgeWeights(mesh, options, nullptr);
  }
  const vtkIdType sides = prepared.Conversion.MaxPolygonSize;
  if (options.Tree != TreeKind::BreadthFirst && array->GetNumberOfComponents() < sides)
  {
    messages.Warnings.push_back(std::string("Edge weight array '") + array->GetName() + "' has " +
      std::to_string(array->GetNumberOfComponents()) + " components but polygons have up to " +
      std::to_string(sides) + " sides; sides without a weight use their length.");
  }
  const std::vector<double> values = options.Tree == TreeKind::BreadthFirst
    ? std::vector<double>()
    : SideValuesFromCellArray(prepared.Conversion, prepared.Surface.Soup, array);
  return TreeEdgeWeights(mesh, options, &values);
}

std::vector<double> MetricWeightsOfArray(const PreparedInput& prepared, vtkDataArray* array)
{
  if (array == nullptr)
  {
    return {};
  }
  return EdgeWeightsFromSides(prepared.Surface.Mesh,
    SideValuesFromCellArray(prepared.Conversion, prepared.Surface.Soup, array));
}

std::string DescribeBasisError(const PreparedInput& prepared, const CycleBasisReport& report)
{
  if (report.Error.empty())
  {
    return "";
  }
  std::string text = "Shortest basis: " + report.Error;
  const SurfaceMesh& mesh = prepared.Surface.Mesh;
  if (report.BadEdge != NoId && report.BadEdge < mesh.NumberOfEdges())
  {
    for (Id h : mesh.EdgeHalfEdges[report.BadEdge])
    {
      const Id f = h == NoId ? NoId : mesh.HalfEdgeFace[h];
      const Id soupFace = f == NoId ? NoId : mesh.FaceSource[f];
      if (soupFace != NoId)
      {
        const auto [a, b] = mesh.EdgeVertices[report.BadEdge];
        text += " (input cell " + std::to_string(prepared.Conversion.FaceCell[soupFace]) +
          ", the side from point " + std::to_string(prepared.Surface.InputPoint[a]) + " to point " +
          std::to_string(prepared.Surface.InputPoint[b]) + ")";
        break;
      }
    }
  }
  return text + ".";
}

Id RootPointOf(long long root)
{
  return root >= 0 && root <= std::numeric_limits<Id>::max() ? static_cast<Id>(root) : NoId;
}

void RootMessage(
  const SurfaceMesh& mesh, long long root, const OptionNames& names, StageMessages& messages)
{
  if (root >= 0 && RootsAtPoint(mesh, RootPointOf(root)).empty())
  {
    messages.Warnings.push_back(names.RootPoint + " " + std::to_string(root) +
      " is not a point of any face; using the default roots.");
  }
}

namespace
{

void DescribePoints(
  std::ostringstream& s, const DiagnosticCount& d, const char* what, const char* id)
{
  if (d.Count > 0)
  {
    s << d.Count << " " << what << " (first " << id << " " << d.FirstId << "); ";
  }
}

void DescribeSides(std::ostringstream& s, const DiagnosticCount& d, const SoupConversion& conv,
  const PolygonSoup& soup, const char* what)
{
  if (d.Count > 0)
  {
    const Id face =
      static_cast<Id>(std::upper_bound(soup.Offsets.begin(), soup.Offsets.end(), d.FirstId) -
        soup.Offsets.begin() - 1);
    s << d.Count << " " << what << " (first: cell " << conv.FaceCell[face] << ", side "
      << d.FirstId - soup.Offsets[face] << "); ";
  }
}

} // namespace

std::string DescribeBadFrameInput(const CurvatureField& field, const SoupConversion& conv)
{
  std::ostringstream bad;
  DescribePoints(bad, field.Isolated, "isolated points", "point");
  DescribePoints(bad, field.NonFinitePoints, "points with non-finite coordinates", "point");
  if (field.DegenerateFaces.Count > 0)
  {
    bad << field.DegenerateFaces.Count
        << " degenerate faces (fewer than 3 points, zero area or a non-finite point; first cell "
        << conv.FaceCell[field.DegenerateFaces.FirstId] << "); ";
  }
  DescribePoints(bad, field.InvalidPoints, "points without a usable face in all", "point");
  return bad.str();
}

std::string DescribeBadSides(
  const EdgeWeights& weights, const SoupConversion& conv, const PolygonSoup& soup)
{
  std::ostringstream bad;
  DescribeSides(bad, weights.ZeroLengthSides, conv, soup, "zero-length sides");
  DescribeSides(
    bad, weights.NonFiniteSides, conv, soup, "sides at non-finite points or field values");
  return bad.str();
}

namespace
{

vtkSmartPointer<vtkDoubleArray> MakeArray(
  const char* name, int components, const std::vector<double>& values)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size() / components));
  std::copy(values.begin(), values.end(), array->GetPointer(0));
  return array;
}

vtkSmartPointer<vtkUnsignedCharArray> MakeFlags(
  const char* name, const std::vector<std::uint8_t>& flags, bool binary)
{
  auto array = vtkSmartPointer<vtkUnsignedCharArray>::New();
  array->SetName(name);
  array->SetNumberOfTuples(static_cast<vtkIdType>(flags.size()));
  for (size_t p = 0; p < flags.size(); ++p)
  {
    array->SetValue(static_cast<vtkIdType>(p), binary ? (flags[p] != 0) : flags[p]);
  }
  return array;
}

} // namespace

void WriteFrameArrays(const CurvatureField& field, vtkPointData* pd)
{
  pd->AddArray(MakeArray(ArrayNames::MinCurvatureDirection, 3, field.MinDirection));
  pd->AddArray(MakeArray(ArrayNames::MaxCurvatureDirection, 3, field.MaxDirection));
  pd->SetNormals(MakeArray(ArrayNames::Normals, 3, field.Normals));
  pd->AddArray(MakeArray(ArrayNames::MinCurvature, 1, field.MinCurvature));
  pd->AddArray(MakeArray(ArrayNames::MaxCurvature, 1, field.MaxCurvature));
  pd->AddArray(MakeArray(ArrayNames::FieldTurbulence, 1, field.Turbulence));
  pd->AddArray(MakeFlags(ArrayNames::Singular, field.Singular, true));
  pd->AddArray(MakeFlags(ArrayNames::SingularKind, field.Singular, false));
}

const char* TreeTypeName(TreeKind tree)
{
  return tree == TreeKind::BreadthFirst ? "BreadthFirst"
    : tree == TreeKind::ShortestPath    ? "ShortestPath"
                                        : "MinimumSpanningTree";
}

const char* SelectionMethodName(SelectionMethod selection)
{
  return selection == SelectionMethod::Matroid ? "Matroid" : "RepeatedBridges";
}

CycleBasisOptions BasisOptionsOf(int method, double shortestTolerance)
{
  CycleBasisOptions options;
  options.Method = static_cast<BasisMethod>(method);
  options.Shortest.Tolerance = shortestTolerance;
  return options;
}

const char* BasisMethodName(BasisMethod method)
{
  return method == BasisMethod::Shortest ? "Shortest" : "TreeCotree";
}

namespace
{

void AddIntArray(vtkFieldData* fd, const char* name, const std::vector<int>& values)
{
  auto a = NamedArray<vtkIntArray>(name);
  for (int v : values)
  {
    a->InsertNextValue(v);
  }
  fd->AddArray(a);
}

/** Per-component topology, options and repairs as field data. */
void WriteFieldData(
  const PreparedSurface& pm, const char* selection, const char* tree, vtkFieldData* fd)
{
  std::vector<int> genus, loops, chi, gens, valid;
  for (const ComponentInfo& ci : pm.Mesh.Components)
  {
    genus.push_back(ci.Genus);
    loops.push_back(ci.BoundaryLoops);
    chi.push_back(ci.EulerCharacteristic);
    gens.push_back(ci.GeneratorCount);
    valid.push_back(ci.Valid() ? 1 : 0);
  }
  AddIntArray(fd, ArrayNames::Genus, genus);
  AddIntArray(fd, ArrayNames::BoundaryLoops, loops);
  AddIntArray(fd, ArrayNames::EulerCharacteristic, chi);
  AddIntArray(fd, ArrayNames::GeneratorCount, gens);
  AddIntArray(fd, ArrayNames::ComponentValid, valid);
  const MeshDiagnostics& d = pm.Mesh.Diagnostics;
  AddIntArray(fd, ArrayNames::MergedPoints, { static_cast<int>(pm.MergedPoints) });
  if (pm.MergedPoints > 0)
  {
    // So that vtkCyclePairing prepares its surface as these cycles' was (RepairsOfCycles).
    auto tolerance = NamedArray<vtkDoubleArray>(ArrayNames::MergeTolerance);
    tolerance->InsertNextValue(pm.Options.MergeTolerance);
    fd->AddArray(tolerance);
  }
  AddIntArray(fd, ArrayNames::SplitPoints, { static_cast<int>(pm.SplitPoints) });
  AddIntArray(
    fd, ArrayNames::DroppedFaces, { static_cast<int>(d.DegenerateFaces + d.InvalidPointIds) });
  AddIntArray(fd, ArrayNames::FlippedFaces, { static_cast<int>(d.FlippedFaces) });
  vtkNew<vtkStringArray> repairs;
  repairs->SetName(ArrayNames::Repairs);
  for (const std::string& r : pm.Repairs)
  {
    repairs->InsertNextValue(r);
  }
  fd->AddArray(repairs);
  vtkNew<vtkStringArray> method;
  method->SetName(ArrayNames::SelectionMethod);
  method->InsertNextValue(selection);
  fd->AddArray(method);
  vtkNew<vtkStringArray> treeName;
  treeName->SetName(ArrayNames::TreeType);
  treeName->InsertNextValue(tree);
  fd->AddArray(treeName);
}

/** Points of the mesh (copies included) with vtkOriginalPointIds and the input point data. */
void WriteMeshPoint(const PreparedSurface& pm, Id v, vtkPolyData* input, vtkPoints* points,
  vtkIdTypeArray* origIds, vtkPointData* outPd)
{
  const vtkIdType p = points->InsertNextPoint(&pm.Mesh.Points[3 * static_cast<size_t>(v)]);
  outPd->CopyData(input->GetPointData(), pm.InputPoint[v], p);
  origIds->InsertNextValue(pm.InputPoint[v]);
}

} // namespace

void WriteCyclePolylines(const PreparedSurface& pm, const std::vector<Cycle>& cycles,
  vtkPolyData* pointData, bool meshPointIds, vtkPolyData* out)
{
  // Copies made by splitting share their vtkOriginalPointIds: name the mesh point too.
  auto meshIds = NamedArray<vtkIdTypeArray>(ArrayNames::MeshPointIds);
  Polylines poly;
  auto origIds = NamedArray<vtkIdTypeArray>(ArrayNames::OriginalPointIds);
  auto cycleId = NamedArray<vtkIntArray>(ArrayNames::CycleId);
  auto comp = NamedArray<vtkIntArray>(ArrayNames::Component);
  auto count = NamedArray<vtkIntArray>(ArrayNames::EdgeCount);
  auto length = NamedArray<vtkDoubleArray>(ArrayNames::Length);
  vtkPointData* outPd = out->GetPointData();
  outPd->CopyAllocate(pointData->GetPointData());
  for (size_t i = 0; i < cycles.size(); ++i)
  {
    const Cycle& c = cycles[i];
    const vtkIdType first = poly.Points->GetNumberOfPoints();
    poly.Lines->InsertNextCell(static_cast<vtkIdType>(c.Vertices.size()) + 1);
    for (Id v : c.Vertices)
    {
      poly.Lines->InsertCellPoint(poly.Points->GetNumberOfPoints());
      WriteMeshPoint(pm, v, pointData, poly.Points, origIds, outPd);
      meshIds->InsertNextValue(v);
    }
    poly.Lines->InsertCellPoint(first);
    cycleId->InsertNextValue(static_cast<int>(i));
    comp->InsertNextValue(c.Component);
    count->InsertNextValue(static_cast<int>(c.Edges.size()));
    length->InsertNextValue(c.Length);
  }
  poly.SetOn(out);
  outPd->AddArray(origIds);
  if (meshPointIds && pm.SplitPoints > 0)
  {
    outPd->AddArray(meshIds);
  }
  vtkCellData* cd = out->GetCellData();
  for (vtkDataArray* a : std::initializer_list<vtkDataArray*>{ cycleId, comp, count, length })
  {
    cd->AddArray(a);
  }
}

namespace
{

/** Port 0: the cycle polylines, with each cycle's generator edge and boundary flag. */
void WriteCycles(
  const PreparedInput& prepared, const CycleSet& set, vtkPolyData* input, vtkPolyData* out)
{
  const PreparedSurface& pm = prepared.Surface;
  const SurfaceMesh& mesh = pm.Mesh;
  WriteCyclePolylines(pm, set.Cycles, input, true, out);
  auto gen = NamedArray<vtkIdTypeArray>(ArrayNames::GeneratorEdge, 2);
  auto boundary = NamedArray<vtkCharArray>(ArrayNames::BoundaryLoop);
  for (const Cycle& c : set.Cycles)
  {
    const Id e = c.GeneratorEdge;
    gen->InsertNextTuple2(e == NoId ? -1 : pm.InputPoint[mesh.EdgeVertices[e][0]],
      e == NoId ? -1 : pm.InputPoint[mesh.EdgeVertices[e][1]]);
    boundary->InsertNextValue(c.IsBoundaryLoop ? 1 : 0);
  }
  out->GetCellData()->AddArray(gen);
  out->GetCellData()->AddArray(boundary);
}

/** The field data of the basis: its method and, for the shortest basis, its guarantee. */
void WriteBasisFieldData(const CycleBasisReport& basis, vtkFieldData* fd)
{
  vtkNew<vtkStringArray> method;
  method->SetName(ArrayNames::BasisMethod);
  method->InsertNextValue(BasisMethodName(basis.Method));
  fd->AddArray(method);
  if (basis.Method == BasisMethod::Shortest)
  {
    AddIntArray(fd, ArrayNames::BasisOptimal, { basis.Optimal ? 1 : 0 });
    auto bound = NamedArray<vtkDoubleArray>(ArrayNames::BasisBound);
    bound->InsertNextValue(basis.Bound);
    fd->AddArray(bound);
  }
}

/** Port 0's WeightedLength (each cycle in the basis metric) and the basis field data. */
void WriteBasisArrays(const CycleBasisReport& basis, const CycleSet& set, vtkPolyData* cycles)
{
  if (basis.WeightedLength.size() == set.Cycles.size())
  {
    auto weighted = NamedArray<vtkDoubleArray>(ArrayNames::WeightedLength);
    for (double w : basis.WeightedLength)
    {
      weighted->InsertNextValue(w);
    }
    cycles->GetCellData()->AddArray(weighted);
  }
}

/** Port 1: one line per mesh edge with its role in the decomposition. */
void WriteDecomposition(
  const PreparedInput& prepared, const CycleSet& set, vtkPolyData* input, vtkPolyData* out)
{
  const PreparedSurface& pm = prepared.Surface;
  const SurfaceMesh& mesh = pm.Mesh;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  auto origIds = NamedArray<vtkIdTypeArray>(ArrayNames::OriginalPointIds);
  out->GetPointData()->CopyAllocate(input->GetPointData(), mesh.NumberOfPoints);
  for (Id v = 0; v < mesh.NumberOfPoints; ++v)
  {
    WriteMeshPoint(pm, v, input, points, origIds, out->GetPointData());
  }
  out->SetPoints(points);
  out->GetPointData()->AddArray(origIds);
  vtkNew<vtkCellArray> lines;
  lines->AllocateExact(mesh.NumberOfEdges(), 2 * mesh.NumberOfEdges());
  auto role = NamedArray<vtkUnsignedCharArray>(ArrayNames::EdgeRole);
  auto length = NamedArray<vtkDoubleArray>(ArrayNames::CandidateLength);
  role->SetNumberOfTuples(mesh.NumberOfEdges());
  length->SetNumberOfTuples(mesh.NumberOfEdges());
  for (Id e = 0; e < mesh.NumberOfEdges(); ++e)
  {
    const vtkIdType ids[2] = { mesh.EdgeVertices[e][0], mesh.EdgeVertices[e][1] };
    lines->InsertNextCell(2, ids);
    role->SetValue(
      e, static_cast<unsigned char>(set.Roles.empty() ? EdgeRole::Ignored : set.Roles[e]));
    length->SetValue(e, set.CandidateLength.empty() ? 0.0 : set.CandidateLength[e]);
  }
  out->SetLines(lines);
  out->GetCellData()->AddArray(role);
  out->GetCellData()->AddArray(length);
}

} // namespace

void WriteCycleOutputs(const PreparedInput& prepared, const CycleSet& set,
  const FundamentalCycleOptions& options, vtkPolyData* cycles, vtkPolyData* decomposition,
  vtkPolyData* pointData, const CycleBasisReport* basis)
{
  vtkPolyData* source = pointData != nullptr ? pointData : prepared.Input.GetPointer();
  WriteCycles(prepared, set, source, cycles);
  if (basis != nullptr)
  {
    WriteBasisArrays(*basis, set, cycles);
  }
  if (decomposition != nullptr)
  {
    WriteDecomposition(prepared, set, source, decomposition);
  }
  for (vtkPolyData* out : { cycles, decomposition })
  {
    if (out != nullptr)
    {
      WriteFieldData(prepared.Surface, SelectionMethodName(options.Selection),
        TreeTypeName(options.Tree), out->GetFieldData());
      if (basis != nullptr)
      {
        WriteBasisFieldData(*basis, out->GetFieldData());
      }
    }
  }
}

PrepareOptions RepairsOfCycles(vtkPolyData* cycles)
{
  PrepareOptions options;
  vtkDataArray* tolerance = cycles->GetFieldData()->GetArray(ArrayNames::MergeTolerance);
  if (tolerance != nullptr && tolerance->GetNumberOfTuples() > 0)
  {
    options.MergePoints = true;
    options.MergeTolerance = tolerance->GetTuple1(0);
  }
  options.SplitNonManifold = cycles->GetPointData()->GetArray(ArrayNames::MeshPointIds) != nullptr;
  return options;
}

std::string ReadCycles(
  const SurfaceMesh& mesh, vtkPolyData* set, int port, std::vector<Cycle>& cycles)
{
  std::ostringstream error;
  // The mesh point of each cycle point: its input id, unless splitting made copies.
  vtkDataArray* ids = set->GetPointData()->GetArray(ArrayNames::MeshPointIds);
  ids = ids != nullptr ? ids : set->GetPointData()->GetArray(ArrayNames::OriginalPointIds);
  if (ids == nullptr)
  {
    error << "Input port " << port << " has no point data 'vtkOriginalPointIds': connect the "
          << "cycles output (port 0) of vtkFundamentalCycles.";
    return error.str();
  }
  if (set->GetNumberOfCells() != set->GetNumberOfLines())
  {
    error << "Input port " << port << " must hold only polylines (one per cycle), it has "
          << set->GetNumberOfCells() - set->GetNumberOfLines() << " other cells.";
    return error.str();
  }
  for (vtkIdType c = 0; c < set->GetNumberOfCells(); ++c)
  {
    vtkIdType n = 0;
    const vtkIdType* pts = nullptr;
    set->GetCellPoints(c, n, pts);
    std::vector<Id> vertices;
    for (vtkIdType k = 0; k < n; ++k)
    {
      const vtkIdType v = static_cast<vtkIdType>(ids->GetTuple1(pts[k]));
      if (v < 0 || v >= mesh.NumberOfPoints || mesh.VertexComponent[v] == NoId)
      {
        error << "Cycle " << c << " on input port " << port << " names point " << v
              << ", which is not a point of a polygon of the surface on port 0.";
        return error.str();
      }
      vertices.push_back(static_cast<Id>(v));
    }
    const ComponentInfo& component = mesh.Components[mesh.VertexComponent[vertices.at(0)]];
    if (!component.Orientable)
    {
      error << "Cycle " << c << " on input port " << port << " lies on a non-orientable "
            << "component: signed crossing numbers are undefined there, so cycles cannot be "
            << "paired. Remove that component or orient the surface.";
      return error.str();
    }
    if (!component.Valid())
    {
      error << "Cycle " << c << " on input port " << port << " lies on an invalid component ("
            << component.Problem << "): crossing numbers are undefined there.";
      return error.str();
    }
    Cycle cycle;
    if (!CycleFromVertexLoop(mesh, vertices, cycle))
    {
      error << "Cycle " << c << " on input port " << port << " is not a closed walk along "
            << "edges of the surface on port 0; compute it with vtkFundamentalCycles on that "
            << "same surface.";
      return error.str();
    }
    cycles.push_back(std::move(cycle));
  }
  return "";
}

namespace
{

void AddMatrix(vtkFieldData* fd, const std::vector<int>& matrix, vtkIdType n)
{
  auto array =
    NamedArray<vtkIntArray>(ArrayNames::IntersectionMatrix, n > 0 ? static_cast<int>(n) : 1);
  array->SetNumberOfTuples(n);
  for (vtkIdType k = 0; k < n * n; ++k)
  {
    array->SetValue(k, matrix[k]);
  }
  fd->AddArray(array);
}

/** Per input set: CanonicalSchema, PerfectMatching, CompleteBasis. */
void AddPairingFlags(vtkFieldData* fd, const std::vector<const CyclePairing*>& pairings)
{
  auto canonical = NamedArray<vtkCharArray>(ArrayNames::CanonicalSchema);
  auto perfect = NamedArray<vtkCharArray>(ArrayNames::PerfectMatching);
  auto complete = NamedArray<vtkCharArray>(ArrayNames::CompleteBasis);
  for (const CyclePairing* p : pairings)
  {
    canonical->InsertNextValue(p->CanonicalSchema ? 1 : 0);
    perfect->InsertNextValue(p->PerfectMatching ? 1 : 0);
    complete->InsertNextValue(p->Symplectic ? 1 : 0);
  }
  fd->AddArray(canonical);
  fd->AddArray(perfect);
  fd->AddArray(complete);
}

} // namespace

/** Output of Sec. 4.1: the input cycles plus PairId, PairedCycleId, SourceSet. */
void WritePairing(vtkPolyData* set, const CyclePairing& pairing, const std::vector<int>& matrix,
  vtkPolyData* output)
{
  output->ShallowCopy(set);
  const vtkIdType n = pairing.NumberOfCycles;
  auto pairId = NamedArray<vtkIntArray>(ArrayNames::PairId);
  auto paired = NamedArray<vtkIntArray>(ArrayNames::PairedCycleId);
  auto source = NamedArray<vtkIntArray>(ArrayNames::SourceSet);
  for (vtkIdType i = 0; i < n; ++i)
  {
    pairId->InsertNextValue(pairing.PairId[i]);
    paired->InsertNextValue(pairing.PairedCycleId[i]);
    source->InsertNextValue(0);
  }
  output->GetCellData()->AddArray(pairId);
  output->GetCellData()->AddArray(paired);
  output->GetCellData()->AddArray(source);
  AddMatrix(output->GetFieldData(), matrix, n);
  AddPairingFlags(output->GetFieldData(), { &pairing });
}

/** Output of Sec. 4.2: the chosen cycles copied from both inputs, with their arrays. */
void WriteMerge(vtkPolyData* sets[2], const CycleMerge& merge, vtkPolyData* output)
{
  vtkDataSetAttributes::FieldList pointFields(2);
  vtkDataSetAttributes::FieldList cellFields(2);
  pointFields.InitializeFieldList(sets[0]->GetPointData());
  pointFields.IntersectFieldList(sets[1]->GetPointData());
  cellFields.InitializeFieldList(sets[0]->GetCellData());
  cellFields.IntersectFieldList(sets[1]->GetCellData());
  vtkPointData* outPd = output->GetPointData();
  vtkCellData* outCd = output->GetCellData();
  outPd->CopyAllocate(pointFields);
  outCd->CopyAllocate(cellFields);

  Polylines poly;
  auto source = NamedArray<vtkIntArray>(ArrayNames::SourceSet);
  auto sourceCycle = NamedArray<vtkIntArray>(ArrayNames::SourceCycleId);
  auto pairId = NamedArray<vtkIntArray>(ArrayNames::PairId);
  auto paired = NamedArray<vtkIntArray>(ArrayNames::PairedCycleId);
  for (size_t i = 0; i < merge.Cycles.size(); ++i)
  {
    const MergedCycle& c = merge.Cycles[i];
    vtkPolyData* set = sets[c.SourceSet];
    vtkIdType n = 0;
    const vtkIdType* pts = nullptr;
    set->GetCellPoints(c.SourceCycle, n, pts);
    poly.Lines->InsertNextCell(n);
    for (vtkIdType k = 0; k < n; ++k)
    {
      const vtkIdType p = poly.Points->InsertNextPoint(set->GetPoint(pts[k]));
      outPd->CopyData(pointFields, set->GetPointData(), c.SourceSet, pts[k], p);
      poly.Lines->InsertCellPoint(p);
    }
    outCd->CopyData(
      cellFields, set->GetCellData(), c.SourceSet, c.SourceCycle, static_cast<vtkIdType>(i));
    source->InsertNextValue(c.SourceSet);
    sourceCycle->InsertNextValue(c.SourceCycle);
    pairId->InsertNextValue(c.PairId);
    paired->InsertNextValue(c.PairedCycle);
  }
  poly.SetOn(output);
  outCd->AddArray(source);
  outCd->AddArray(sourceCycle);
  outCd->AddArray(pairId);
  outCd->AddArray(paired);

  vtkFieldData* fd = output->GetFieldData();
  AddMatrix(fd, merge.Matrix, static_cast<vtkIdType>(merge.Cycles.size()));
  AddPairingFlags(fd, { &merge.Pairings[0], &merge.Pairings[1] });
  const std::pair<const char*, bool> flags[] = { { ArrayNames::Merged, merge.Merged },
    { ArrayNames::MergeVerified, merge.Verified },
    { ArrayNames::MinimumMatchingVerified, merge.MinimumMatchingVerified } };
  for (const auto& flag : flags)
  {
    auto array = NamedArray<vtkCharArray>(flag.first);
    array->InsertNextValue(flag.second ? 1 : 0);
    fd->AddArray(array);
  }
  auto fallback = NamedArray<vtkIntArray>(ArrayNames::FallbackSet);
  fallback->InsertNextValue(merge.FallbackSet);
  fd->AddArray(fallback);
  vtkNew<vtkStringArray> reason;
  reason->SetName(ArrayNames::MergeReason);
  reason->InsertNextValue(merge.Reason);
  fd->AddArray(reason);
}

std::string PairingWarning(const CyclePairing& pairing)
{
  if (pairing.PerfectMatching)
  {
    return "";
  }
  return std::to_string(pairing.UnmatchedCycles) + " of " + std::to_string(pairing.NumberOfCycles) +
    " cycles have no complementary partner (PairId -1): the set is not a homology basis of "
    "the capped surface (boundary loops, repeated or dependent cycles?).";
}

std::string MergeWarning(const CycleMerge& merge, const OptionNames& names)
{
  if (merge.Merged)
  {
    return "";
  }
  if (!names.Merge.empty())
  {
    // The core names the sets by number; this front end by what they are.
    std::string reason = merge.Reason;
    for (int k = 0; k < 2; ++k)
    {
      const std::string number = "set " + std::to_string(k);
      for (auto at = reason.find(number); at != std::string::npos; at = reason.find(number))
      {
        reason.replace(at, number.size(), "the " + names.SetNames[k] + " set");
      }
    }
    return names.Merge + " found no mixed basis of the " + names.SetNames[0] + " and " +
      names.SetNames[1] + " cycle sets (" + reason + "): the output is the " +
      names.SetNames[merge.FallbackSet == 1 ? 1 : 0] + " set, unchanged.";
  }
  return "The two cycle sets cannot be merged into a mixed basis: " + merge.Reason +
    ". The output is input set " + std::to_string(merge.FallbackSet) + " unchanged.";
}

} // namespace curvaturecycles
