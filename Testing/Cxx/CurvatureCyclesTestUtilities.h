// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurvatureCyclesTestUtilities.h
 * @brief Helpers of the VTK-level tests: reading bundled meshes, catching VTK errors, and
 * checking the invariants of a vtkFundamentalCycles output against its input.
 */
#ifndef CurvatureCyclesTestUtilities_h
#define CurvatureCyclesTestUtilities_h

#include "ArrayNames.h"
#include "Intersection.h"
#include "SurfaceMesh.h"
#include "TestChecker.h"
#include "vtkCurvatureCyclesConversion.h"
#include "vtkOFFReader.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkOutputWindow.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <cstdio>
#include <string>
#include <vector>

namespace curvaturecycles
{
namespace vtktesting
{

/** Counts error and warning events of the objects it watches. */
struct EventCounter
{
  int Errors = 0;
  int Warnings = 0;
  std::string LastError, LastWarning;
  static void Record(vtkObject*, unsigned long event, void* clientData, void* callData)
  {
    auto* self = static_cast<EventCounter*>(clientData);
    if (event == vtkCommand::ErrorEvent)
    {
      ++self->Errors;
      self->LastError = callData ? static_cast<const char*>(callData) : "";
    }
    else
    {
      ++self->Warnings;
      self->LastWarning = callData ? static_cast<const char*>(callData) : "";
    }
  }
  void Watch(vtkObject* o)
  {
    vtkNew<vtkCallbackCommand> cb;
    cb->SetCallback(&EventCounter::Record);
    cb->SetClientData(this);
    o->AddObserver(vtkCommand::ErrorEvent, cb);
    o->AddObserver(vtkCommand::WarningEvent, cb);
  }
};

/**
 * While alive, VTK messages are not printed (observers still receive them). For tests of
 * expected failures: the pipeline's own "returned failure for request" line would match
 * CTest's error regular expression; the tests count the filters' errors by observers.
 */
struct QuietPipeline
{
  int Mode;
  vtkLogger::Verbosity Verbosity;
  QuietPipeline()
    : Mode(vtkOutputWindow::GetInstance()->GetDisplayMode())
    , Verbosity(vtkLogger::GetCurrentVerbosityCutoff())
  {
    vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  }
  ~QuietPipeline()
  {
    vtkOutputWindow::GetInstance()->SetDisplayMode(this->Mode);
    vtkLogger::SetStderrVerbosity(this->Verbosity);
  }
};

inline std::string DataFile(const char* name)
{
  return std::string(CURVATURECYCLES_TEST_DATA_DIR) + "/" + name;
}

/** The surface in a file, read by VTK's reader for its extension (.off: vtkOFFReader;
 * anything else not .obj, .ply or .stl: the XML PolyData reader). */
inline vtkSmartPointer<vtkPolyData> ReadSurfaceFile(const std::string& path)
{
  const std::string ext = path.substr(path.find_last_of('.') + 1);
  vtkSmartPointer<vtkAbstractPolyDataReader> reader;
  if (ext == "off")
  {
    reader = vtkSmartPointer<vtkOFFReader>::New();
  }
  else if (ext == "obj")
  {
    reader = vtkSmartPointer<vtkOBJReader>::New();
  }
  else if (ext == "ply")
  {
    reader = vtkSmartPointer<vtkPLYReader>::New();
  }
  else if (ext == "stl")
  {
    reader = vtkSmartPointer<vtkSTLReader>::New();
  }
  if (reader)
  {
    reader->SetFileName(path.c_str());
    reader->Update();
    return reader->GetOutput();
  }
  vtkNew<vtkXMLPolyDataReader> xml;
  xml->SetFileName(path.c_str());
  xml->Update();
  return xml->GetOutput();
}

/** The tests' one checker (Testing/Core/TestChecker.h). */
using testing::Checker;

/**
 * The cycles output of vtkFundamentalCycles as core cycles on the input's mesh: checks on
 * the way that each polyline is closed and walks along mesh edges.
 */
inline std::vector<Cycle> CyclesOnMesh(vtkPolyData* cycles, const SurfaceMesh& mesh, Checker& check)
{
  std::vector<Cycle> out;
  auto* orig = vtkIdTypeArray::SafeDownCast(
    cycles->GetPointData()->GetArray(curvaturecycles::ArrayNames::OriginalPointIds));
  vtkDataArray* comp = cycles->GetCellData()->GetArray(curvaturecycles::ArrayNames::Component);
  check(orig != nullptr && comp != nullptr, "cycle arrays present");
  if (orig == nullptr || comp == nullptr)
  {
    return out;
  }
  auto it = vtk::TakeSmartPointer(cycles->GetLines()->NewIterator());
  vtkIdType cell = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cell)
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    check(n >= 3 && ids[0] == ids[n - 1], "polyline repeats its first point at the end");
    Cycle c;
    c.Component = static_cast<Id>(comp->GetTuple1(cell));
    for (vtkIdType k = 0; k + 1 < n; ++k)
    {
      c.Vertices.push_back(static_cast<Id>(orig->GetValue(ids[k])));
    }
    bool walk = true;
    for (size_t k = 0; k < c.Vertices.size() && walk; ++k)
    {
      const Id a = c.Vertices[k], b = c.Vertices[(k + 1) % c.Vertices.size()];
      Id edge = NoId;
      const Id h0 = mesh.VertexHalfEdge[a];
      Id h = h0;
      do
      {
        edge = mesh.Target(h) == b ? mesh.HalfEdgeEdge[h] : edge;
        h = mesh.RotateCcw(h);
      } while (h != h0);
      walk = edge != NoId;
      c.Edges.push_back(edge);
    }
    check(walk, "consecutive cycle points are joined by a mesh edge");
    if (walk)
    {
      out.push_back(std::move(c));
    }
  }
  return out;
}

/** 2g cycles per valid component forming a homology basis (full mod-2 rank). */
inline void CheckHomologyBasis(
  vtkPolyData* input, vtkPolyData* cycles, const std::string& name, Checker& check)
{
  const SurfaceMesh mesh = BuildSurfaceMesh(PolyDataToSoup(input).Soup);
  const std::vector<Cycle> all = CyclesOnMesh(cycles, mesh, check);
  vtkDataArray* genus = cycles->GetFieldData()->GetArray(curvaturecycles::ArrayNames::Genus);
  check(genus != nullptr &&
      genus->GetNumberOfTuples() == static_cast<vtkIdType>(mesh.Components.size()),
    name + ": Genus field data per component");
  for (size_t c = 0; c < mesh.Components.size(); ++c)
  {
    std::vector<Cycle> mine;
    for (const Cycle& cy : all)
    {
      if (cy.Component == static_cast<Id>(c))
      {
        mine.push_back(cy);
      }
    }
    const int g = mesh.Components[c].Valid() ? mesh.Components[c].Genus : 0;
    check(static_cast<int>(mine.size()) == 2 * g,
      name + ": 2g cycles in component " + std::to_string(c));
    if (!mine.empty())
    {
      const int n = static_cast<int>(mine.size());
      check(
        RankMod2(IntersectionMatrix(mesh, mine), n) == n, name + ": full-rank intersection matrix");
    }
  }
}

} // namespace vtktesting
} // namespace curvaturecycles

#endif
