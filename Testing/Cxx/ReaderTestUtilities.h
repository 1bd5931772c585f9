// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ReaderTestUtilities.h
 * @brief Helpers of the reader tests: write a text file, run a reader and capture its one
 * error and the text after its file name, a mesh of mixed polygon sizes; and, from
 * SurfaceComparison.h, two surfaces compared point by point and polygon by polygon.
 */
#ifndef ReaderTestUtilities_h
#define ReaderTestUtilities_h

#include "CurvatureCyclesTestUtilities.h"
#include "SurfaceComparison.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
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
