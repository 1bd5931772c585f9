// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ReaderTestUtilities.h
 * @brief Helpers of the reader tests: write a text file, run a reader and capture its one
 * error and the text after its file name, compare two surfaces point by point and polygon
 * by polygon, a mesh of mixed polygon sizes.
 */
#ifndef ReaderTestUtilities_h
#define ReaderTestUtilities_h

#include "CurvatureCyclesTestUtilities.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkExecutive.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <fstream>
#include <string>
#include <vector>

namespace curvaturecycles
{
namespace vtktesting
{

inline std::string WriteTestFile(const std::string& name, const std::string& bytes)
{
  const std::string path = std::string(CURVATURECYCLES_TEST_OUTPUT_DIR) + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

/** What a reader gave: status, error count and last error, and its output. */
struct ReaderRun
{
  int Status = 0;
  int Errors = 0;
  int Warnings = 0;
  std::string Message;
  vtkSmartPointer<vtkPolyData> Output;
};

/** Runs reader (a vtkAbstractPolyDataReader or VTK reader with SetFileName done). */
inline ReaderRun RunReader(vtkAlgorithm* reader)
{
  EventCounter events;
  events.Watch(reader);
  ReaderRun r;
  r.Status = reader->GetExecutive()->Update();
  r.Errors = events.Errors;
  r.Warnings = events.Warnings;
  r.Message = events.LastError;
  r.Output = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  return r;
}

/**
 * "" if a and b have the same points (bit for bit after rounding both to float when
 * asFloat) and the same polygons in the same order, else the first difference.
 */
inline std::string CompareSurfaces(vtkPolyData* a, vtkPolyData* b, bool asFloat = false)
{
  if (!a || !b)
  {
    return "missing output";
  }
  const vtkIdType np = a->GetNumberOfPoints();
  if (np != b->GetNumberOfPoints())
  {
    return std::to_string(np) + " points vs " + std::to_string(b->GetNumberOfPoints());
  }
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    for (int k = 0; k < 3; ++k)
    {
      const bool same = asFloat ? static_cast<float>(p[k]) == static_cast<float>(q[k])
                                : p[k] == q[k] || (p[k] != p[k] && q[k] != q[k]);
      if (!same)
      {
        return "point " + std::to_string(i) + " differs";
      }
    }
  }
  const vtkIdType nc = a->GetNumberOfPolys();
  if (nc != b->GetNumberOfPolys() || a->GetNumberOfStrips() + b->GetNumberOfStrips() != 0)
  {
    return std::to_string(nc) + " polygons vs " + std::to_string(b->GetNumberOfPolys());
  }
  auto ia = vtk::TakeSmartPointer(a->GetPolys()->NewIterator());
  auto ib = vtk::TakeSmartPointer(b->GetPolys()->NewIterator());
  vtkIdType c = 0;
  for (ia->GoToFirstCell(), ib->GoToFirstCell(); !ia->IsDoneWithTraversal();
       ia->GoToNextCell(), ib->GoToNextCell(), ++c)
  {
    vtkIdList* x = ia->GetCurrentCell();
    vtkIdList* y = ib->GetCurrentCell();
    bool same = x->GetNumberOfIds() == y->GetNumberOfIds();
    for (vtkIdType k = 0; same && k < x->GetNumberOfIds(); ++k)
    {
      same = x->GetId(k) == y->GetId(k);
    }
    if (!same)
    {
      return "polygon " + std::to_string(c) + " differs";
    }
  }
  return "";
}

/** The text after "file:" of a reader's error ("LINE: message"), trailing blanks cut. */
inline std::string AfterFileName(const std::string& message, const std::string& path)
{
  const auto at = message.find(path + ":");
  std::string rest = at == std::string::npos ? message : message.substr(at + path.size() + 1);
  while (!rest.empty() && (rest.back() == '\n' || rest.back() == ' '))
  {
    rest.pop_back();
  }
  return rest;
}

/** A 12 x 12 grid of triangles and quads closed by a 12-gon (fan-free n-gons), its z
 * `zScale` * i * j (tiny values try the number formats), and a pentagon over the first
 * row when `pentagon`: every polygon size a reader must keep. */
inline vtkSmartPointer<vtkPolyData> MixedPolygons(double zScale, bool pentagon)
{
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  const int n = 12;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      points->InsertNextPoint(i * 0.1 + 1e-7 * j, j * 0.3 - 1.5e-9 * i, zScale * i * j);
    }
  }
  for (int j = 0; j + 1 < n; ++j)
  {
    for (int i = 0; i + 1 < n; ++i)
    {
      const vtkIdType a = j * n + i, b = a + 1, c = a + n + 1, d = a + n;
      const vtkIdType t0[3] = { a, b, c }, t1[3] = { a, c, d }, q[4] = { a, b, c, d };
      if ((i + j) % 3 == 0)
      {
        polys->InsertNextCell(3, t0);
        polys->InsertNextCell(3, t1);
      }
      else
      {
        polys->InsertNextCell(4, q);
      }
    }
  }
  std::vector<vtkIdType> ring;
  for (int i = 0; i < n; ++i)
  {
    ring.push_back(i);
  }
  polys->InsertNextCell(static_cast<vtkIdType>(ring.size()), ring.data());
  if (pentagon)
  {
    const vtkIdType five[5] = { 0, 1, 2, n + 2, n };
    polys->InsertNextCell(5, five);
  }
  data->SetPoints(points);
  data->SetPolys(polys);
  return data;
}

} // namespace vtktesting
} // namespace curvaturecycles

#endif
