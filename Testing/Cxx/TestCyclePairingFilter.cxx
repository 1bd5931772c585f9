// SPDX-License-Identifier: BSD-3-Clause
// vtkCyclePairing: pairing of vtkFundamentalCycles outputs on genus 1-3 surfaces (field
// data matrix antisymmetric with determinant 1, consistent PairId/PairedCycleId), canonical
// schema of explicit hole rims and meridians, merging two weightings into a verified mixed
// basis, the Sec. 4.2 torus counterexample falling back with a warning, and bad inputs
// (no vtkOriginalPointIds, a cycle off the surface, a non-orientable surface).
#include "ArrayNames.h"
#include "CurvatureCyclesTestUtilities.h"
#include "CyclePairing.h"
#include "Intersection.h"
#include "PairingTestMeshes.h"
#include "PrepareSurface.h"
#include "SoupPolyData.h"
#include "TestChecker.h"
#include "vtkCyclePairing.h"
#include "vtkFundamentalCycles.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCharArray.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace curvaturecycles;
using vtktesting::Checker;
using vtktesting::EventCounter;
using vtktesting::ToPolyData;

namespace
{

Checker check;

/** Per-side EdgeWeights preferring edges along an axis (vtkFundamentalCycles contract). */
void AddAxisWeights(vtkPolyData* pd, int axis)
{
  vtkNew<vtkDoubleArray> w;
  w->SetName(ArrayNames::EdgeWeights);
  w->SetNumberOfComponents(4);
  w->SetNumberOfTuples(pd->GetNumberOfCells());
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    pd->GetCellPoints(c, n, ids);
    for (int k = 0; k < 4; ++k)
    {
      double a[3], b[3];
      pd->GetPoint(ids[k % n], a);
      pd->GetPoint(ids[(k + 1) % n], b);
      const double d[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      w->SetComponent(c, k, 1.0 - std::abs(d[axis]) / (len + 1e-12));
    }
  }
  pd->GetCellData()->AddArray(w);
}

/** Explicit cycles as a vtkFundamentalCycles-like polyline set. */
vtkSmartPointer<vtkPolyData> CyclesPolyData(
  const SurfaceMesh& mesh, const std::vector<Cycle>& cycles)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIdTypeArray> orig;
  orig->SetName(ArrayNames::OriginalPointIds);
  for (const Cycle& c : cycles)
  {
    lines->InsertNextCell(static_cast<vtkIdType>(c.Vertices.size()) + 1);
    const vtkIdType first = points->GetNumberOfPoints();
    for (Id v : c.Vertices)
    {
      lines->InsertCellPoint(points->InsertNextPoint(&mesh.Points[3 * static_cast<size_t>(v)]));
      orig->InsertNextValue(v);
    }
    lines->InsertCellPoint(first);
  }
  pd->SetPoints(points);
  pd->SetLines(lines);
  pd->GetPointData()->AddArray(orig);
  return pd;
}

/** The output polylines back as core cycles (for an independent matrix); `mesh` is the
 * surface they were computed on (repaired, with the copies of MeshPointIds). */
std::vector<Cycle> OutputCycles(const SurfaceMesh& mesh, vtkPolyData* out)
{
  std::vector<Cycle> cycles;
  vtkDataArray* orig = out->GetPointData()->GetArray(ArrayNames::MeshPointIds);
  orig = orig != nullptr ? orig : out->GetPointData()->GetArray(ArrayNames::OriginalPointIds);
  for (vtkIdType c = 0; orig != nullptr && c < out->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    out->GetCellPoints(c, n, ids);
    std::vector<Id> vertices;
    for (vtkIdType k = 0; k < n; ++k)
    {
      vertices.push_back(static_cast<Id>(orig->GetTuple1(ids[k])));
    }
    Cycle cycle;
    check(CycleFromVertexLoop(mesh, vertices, cycle), "output cycle walks along mesh edges");
    cycles.push_back(cycle);
  }
  return cycles;
}

int FieldValue(vtkPolyData* out, const char* name, vtkIdType k = 0)
{
  vtkAbstractArray* a = out->GetFieldData()->GetAbstractArray(name);
  auto* d = vtkDataArray::SafeDownCast(a);
  check(d != nullptr && k < d->GetNumberOfTuples(), std::string("field data ") + name);
  return d != nullptr && k < d->GetNumberOfTuples() ? static_cast<int>(d->GetTuple1(k)) : -99;
}

/** The matrix in field data equals the push-off matrix of the output polylines, det 1,
 * and PairId/PairedCycleId describe partners crossing oddly. */
void CheckPairedOutput(const SurfaceMesh& mesh, vtkPolyData* out, const std::string& name)
{
  const std::vector<Cycle> cycles = OutputCycles(mesh, out);
  const vtkIdType n = static_cast<vtkIdType>(cycles.size());
  const std::vector<int> exact = IntersectionMatrix(mesh, cycles);
  auto* matrix =
    vtkIntArray::SafeDownCast(out->GetFieldData()->GetArray(ArrayNames::IntersectionMatrix));
  check(matrix != nullptr && matrix->GetNumberOfTuples() == n &&
      (n == 0 || matrix->GetNumberOfComponents() == n),
    name + ": IntersectionMatrix is n x n");
  if (matrix == nullptr || matrix->GetNumberOfTuples() != n)
  {
    return;
  }
  std::vector<int> stored(matrix->GetPointer(0), matrix->GetPointer(0) + n * n);
  check(stored == exact, name + ": field data matrix equals the push-off count");
  check(IntegerDeterminant(stored, static_cast<Id>(n)) == 1, name + ": determinant 1");
  vtkDataArray* pairId = out->GetCellData()->GetArray(ArrayNames::PairId);
  vtkDataArray* paired = out->GetCellData()->GetArray(ArrayNames::PairedCycleId);
  check(pairId != nullptr && paired != nullptr, name + ": PairId and PairedCycleId");
  for (vtkIdType i = 0; pairId != nullptr && paired != nullptr && i < n; ++i)
  {
    const vtkIdType j = static_cast<vtkIdType>(paired->GetTuple1(i));
    check(j >= 0 && j < n && paired->GetTuple1(j) == i &&
        pairId->GetTuple1(j) == pairId->GetTuple1(i) && exact[i * n + j] % 2 != 0,
      name + ": partners are mutual and cross oddly");
  }
}

void TestComputedSets()
{
  const std::pair<std::string, PolygonSoup> surfaces[] = { { "torus",
                                                             testing::Torus(12, 8, false) },
    { "genus2", testing::GenusPlate(2, true) }, { "genus3", testing::GenusPlate(3, false) },
    { "genus2-bounded", testing::DropFaces(testing::GenusPlate(2, true), { 36, 60, 114 }) } };
  for (const auto& s : surfaces)
  {
    const SurfaceMesh mesh = BuildSurfaceMesh(s.second);
    vtkSmartPointer<vtkPolyData> inputs[2] = { ToPolyData(s.second), ToPolyData(s.second) };
    vtkNew<vtkFundamentalCycles> cycles[2];
    for (int w = 0; w < 2; ++w)
    {
      AddAxisWeights(inputs[w], w);
      cycles[w]->SetInputData(inputs[w]);
      cycles[w]->Update();
    }
    vtkNew<vtkCyclePairing> pairing;
    pairing->SetInputData(0, inputs[0]);
    pairing->SetInputConnection(1, cycles[0]->GetOutputPort(0));
    pairing->Update();
    vtkPolyData* out = pairing->GetOutput();
    CheckPairedOutput(mesh, out, s.first + " pairing");
    check(FieldValue(out, ArrayNames::PerfectMatching) == 1, s.first + ": perfect matching");
    std::printf("%-16s %lld cycles, canonical schema %d, complete basis %d\n", s.first.c_str(),
      static_cast<long long>(out->GetNumberOfCells()), FieldValue(out, ArrayNames::CanonicalSchema),
      FieldValue(out, ArrayNames::CompleteBasis));

    vtkNew<vtkCyclePairing> merge;
    merge->SetInputData(0, inputs[0]);
    merge->SetInputConnection(1, cycles[0]->GetOutputPort(0));
    merge->SetInputConnection(2, cycles[1]->GetOutputPort(0));
    merge->Update();
    vtkPolyData* merged = merge->GetOutput();
    CheckPairedOutput(mesh, merged, s.first + " merge");
    vtkDataArray* source = merged->GetCellData()->GetArray(ArrayNames::SourceSet);
    vtkDataArray* paired = merged->GetCellData()->GetArray(ArrayNames::PairedCycleId);
    bool mixed = source != nullptr && paired != nullptr;
    for (vtkIdType i = 0; mixed && i < merged->GetNumberOfCells(); ++i)
    {
      mixed =
        source->GetTuple1(i) != source->GetTuple1(static_cast<vtkIdType>(paired->GetTuple1(i)));
    }
    check(FieldValue(merged, ArrayNames::Merged) == 1 &&
        FieldValue(merged, ArrayNames::MergeVerified) == 1 && mixed &&
        merged->GetNumberOfCells() == cycles[0]->GetOutput()->GetNumberOfCells() &&
        merged->GetCellData()->GetArray(ArrayNames::CycleId) != nullptr,
      s.first + ": x and y weightings merge into a mixed verified basis (cell data passed)");
    std::printf("%-16s merge: merged %d, paper's matching verified %d\n", s.first.c_str(),
      FieldValue(merged, ArrayNames::Merged),
      FieldValue(merged, ArrayNames::MinimumMatchingVerified));
  }
}

void TestExplicitSets()
{
  // Canonical schema of the genus-3 plate, given as polylines.
  const PolygonSoup plateSoup = testing::GenusPlate(3, true);
  const SurfaceMesh plate = BuildSurfaceMesh(plateSoup);
  vtkSmartPointer<vtkPolyData> surface = ToPolyData(plateSoup);
  vtkNew<vtkCyclePairing> pairing;
  pairing->SetInputData(0, surface);
  pairing->SetInputData(1, CyclesPolyData(plate, testing::PlateCanonicalSchema(plate, 3)));
  pairing->Update();
  vtkPolyData* out = pairing->GetOutput();
  CheckPairedOutput(plate, out, "canonical schema");
  vtkDataArray* paired = out->GetCellData()->GetArray(ArrayNames::PairedCycleId);
  check(FieldValue(out, ArrayNames::CanonicalSchema) == 1 &&
      FieldValue(out, ArrayNames::CompleteBasis) == 1 && paired != nullptr &&
      paired->GetTuple1(0) == 1 && paired->GetTuple1(5) == 4,
    "explicit genus-3 canonical schema detected, rims paired with their meridians");

  // Sec. 4.2 counterexample on a torus: fallback to set 0 with a warning.
  const int n = 12, m = 8;
  const PolygonSoup torusSoup = testing::Torus(n, m, true);
  const SurfaceMesh torus = BuildSurfaceMesh(torusSoup);
  auto walk = [&](int a, int b) { return testing::TorusClassWalk(torus, n, m, a, b); };
  vtkNew<vtkCyclePairing> merge;
  EventCounter events;
  events.Watch(merge);
  merge->SetInputData(0, ToPolyData(torusSoup));
  merge->SetInputData(1, CyclesPolyData(torus, { walk(1, 0), walk(0, 1) }));
  merge->SetInputData(2, CyclesPolyData(torus, { walk(2, 3), walk(3, 4) }));
  merge->Update();
  vtkPolyData* fallback = merge->GetOutput();
  auto* reason = vtkStringArray::SafeDownCast(
    fallback->GetFieldData()->GetAbstractArray(ArrayNames::MergeReason));
  check(FieldValue(fallback, ArrayNames::Merged) == 0 &&
      FieldValue(fallback, ArrayNames::FallbackSet) == 0 &&
      FieldValue(fallback, ArrayNames::MergeVerified) == 1 && fallback->GetNumberOfCells() == 2 &&
      events.Warnings == 1 && events.Errors == 0 && reason != nullptr &&
      reason->GetValue(0).find("no perfect matching") != std::string::npos,
    "Sec. 4.2 torus counterexample: warning, fallback to set 0, reason in field data");
  CheckPairedOutput(torus, fallback, "fallback");
}

void TestBadInput()
{
  const PolygonSoup torusSoup = testing::Torus(8, 6, false);
  const SurfaceMesh torus = BuildSurfaceMesh(torusSoup);
  auto expectError =
    [](vtkPolyData* surface, vtkPolyData* cycles, const char* words, const std::string& what)
  {
    vtkNew<vtkCyclePairing> f;
    EventCounter events, executive; // the executive reports the failed request once more
    events.Watch(f);
    executive.Watch(f->GetExecutive());
    f->SetInputData(0, surface);
    f->SetInputData(1, cycles);
    f->Update();
    check(events.Errors == 1 && events.LastError.find(words) != std::string::npos,
      what + " (got: " + events.LastError + ")");
  };
  vtkSmartPointer<vtkPolyData> surface = ToPolyData(torusSoup);
  vtkSmartPointer<vtkPolyData> noIds =
    CyclesPolyData(torus, { testing::TorusClassWalk(torus, 8, 6, 1, 0) });
  noIds->GetPointData()->RemoveArray(ArrayNames::OriginalPointIds);
  expectError(
    surface, noIds, ArrayNames::OriginalPointIds, "missing vtkOriginalPointIds is an error");

  Cycle jump;
  jump.Vertices = { 0, 2, 4 }; // not adjacent on the grid
  vtkSmartPointer<vtkPolyData> off = CyclesPolyData(torus, { jump });
  expectError(surface, off, "not a closed walk", "a cycle off the mesh edges is an error");

  // Moebius band: the walk along one side and back across the twist.
  const PolygonSoup band = testing::MoebiusBand(12);
  const SurfaceMesh bandMesh = BuildSurfaceMesh(band);
  Cycle core;
  for (Id i = 0; i < 12; ++i)
  {
    core.Vertices.push_back(2 * i);
  }
  core.Vertices.push_back(1);
  expectError(ToPolyData(band), CyclesPolyData(bandMesh, { core }), "non-orientable",
    "a non-orientable surface refuses pairing");
}

/** Two tori touching at one point (a bowtie vertex): the second is the first mirrored. */
PolygonSoup Bowtie()
{
  const PolygonSoup one = testing::Torus(12, 6, true);
  PolygonSoup soup = testing::Concatenate({ one, one });
  const Id np = one.NumberOfPoints();
  for (Id p = np; p < 2 * np; ++p)
  {
    soup.Points[3 * static_cast<size_t>(p)] = 5.4 - soup.Points[3 * static_cast<size_t>(p)];
  }
  for (size_t c = one.Connectivity.size(); c < soup.Connectivity.size(); ++c)
  {
    soup.Connectivity[c] = soup.Connectivity[c] == np ? 0 : soup.Connectivity[c]; // (2.7, 0, 0)
  }
  for (Id f = one.NumberOfFaces(); f < soup.NumberOfFaces(); ++f)
  {
    std::reverse(soup.Connectivity.begin() + soup.Offsets[f],
      soup.Connectivity.begin() + soup.Offsets[f + 1]); // the mirror keeps normals outward
  }
  return soup;
}

/**
 * Cycles of a repaired surface (issue 15): vtkFundamentalCycles merges a seam or splits a
 * bowtie, vtkCyclePairing gets the surface as read and repairs it the same way (from the
 * cycles' MergeTolerance and MeshPointIds), so that pairing and the Sec. 4.2 merge work.
 */
void TestRepairedSurfaces()
{
  struct Case
  {
    std::string Name;
    PolygonSoup Soup;
    PrepareOptions Repairs;
    vtkIdType Cycles;
  };
  PrepareOptions merge, split;
  merge.MergePoints = true;
  split.SplitNonManifold = true;
  const Case cases[] = { { "seam torus", testing::SeamTorus(16, 8), merge, 2 },
    { "bowtie", Bowtie(), split, 4 } };
  for (const Case& t : cases)
  {
    const PreparedSurface prepared = PrepareSurface(t.Soup, t.Repairs);
    check(prepared.MergedPoints + prepared.SplitPoints > 0, t.Name + ": something to repair");
    vtkSmartPointer<vtkPolyData> surface = ToPolyData(t.Soup);
    vtkNew<vtkFundamentalCycles> cycles[2];
    for (int k = 0; k < 2; ++k)
    {
      cycles[k]->SetInputData(surface);
      cycles[k]->SetMergeDuplicatePoints(t.Repairs.MergePoints);
      cycles[k]->SetSplitNonManifold(t.Repairs.SplitNonManifold);
      cycles[k]->SetTreeType(k == 0 ? vtkFundamentalCycles::BREADTH_FIRST_TREE
                                    : vtkFundamentalCycles::SHORTEST_PATH_TREE);
      cycles[k]->Update();
    }
    vtkNew<vtkCyclePairing> pairing;
    EventCounter events;
    events.Watch(pairing);
    pairing->SetInputData(0, surface);
    pairing->SetInputConnection(1, cycles[0]->GetOutputPort(0));
    pairing->Update();
    vtkPolyData* out = pairing->GetOutput();
    check(events.Errors == 0 && out->GetNumberOfCells() == t.Cycles &&
        FieldValue(out, ArrayNames::PerfectMatching) == 1,
      t.Name + ": the repaired cycles are paired (" + events.LastError + ")");
    CheckPairedOutput(prepared.Mesh, out, t.Name + " pairing");

    vtkNew<vtkCyclePairing> merged;
    events.Watch(merged);
    merged->SetInputData(0, surface);
    merged->SetInputConnection(1, cycles[0]->GetOutputPort(0));
    merged->SetInputConnection(2, cycles[1]->GetOutputPort(0));
    merged->Update();
    check(events.Errors == 0 && merged->GetOutput()->GetNumberOfCells() == t.Cycles,
      t.Name + ": two repaired sets are merged (Sec. 4.2)");
    CheckPairedOutput(prepared.Mesh, merged->GetOutput(), t.Name + " merge");
  }
  // Two sets of differently repaired surfaces cannot be merged.
  const PolygonSoup seam = testing::SeamTorus(16, 8);
  vtkSmartPointer<vtkPolyData> surface = ToPolyData(seam);
  vtkNew<vtkFundamentalCycles> repaired, asRead;
  repaired->SetInputData(surface);
  repaired->MergeDuplicatePointsOn();
  asRead->SetInputData(surface);
  vtkNew<vtkCyclePairing> mixed;
  const vtktesting::QuietPipeline quiet; // the expected error, counted by the observer
  EventCounter events;
  events.Watch(mixed);
  mixed->SetInputData(0, surface);
  mixed->SetInputConnection(1, repaired->GetOutputPort(0));
  mixed->SetInputConnection(2, asRead->GetOutputPort(0));
  mixed->Update();
  check(events.Errors == 1 && events.LastError.find("differently repaired") != std::string::npos,
    "sets of differently repaired surfaces: an error (got: " + events.LastError + ")");
}

} // namespace

int TestCyclePairingFilter(int, char*[])
{
  TestComputedSets();
  TestExplicitSets();
  TestBadInput();
  TestRepairedSurfaces();
  return check.Result("TestCyclePairingFilter");
}
