// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkCurvatureCyclesConversion.h
 * @brief Private helpers shared by the filters: vtkPolyData <-> core arrays.
 *
 * The only place where VTK data meets the VTK-free core (STYLE.md 1): polygons and
 * triangle strips are copied once into a PolygonSoup; per-side cell arrays follow the
 * EdgeWeights contract (component i of a polygon weights the side from its point i to
 * point i+1).
 */
#ifndef vtkCurvatureCyclesConversion_h
#define vtkCurvatureCyclesConversion_h

#include "CoreTypes.h"
#include "CurvatureCyclesFiltersModule.h" // for export macro
#include "SurfaceMesh.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkType.h>

#include <functional>
#include <string>
#include <vector>

class vtkDataArray;
class vtkPolyData;

namespace curvaturecycles
{

/** A polydata's surface as the core sees it. */
struct SoupConversion
{
  PolygonSoup Soup;
  std::vector<vtkIdType> FaceCell;      ///< input cell id of each soup face
  std::vector<unsigned char> FromStrip; ///< 1 if the face is a triangle of a strip
  vtkIdType Verts = 0;                  ///< vertex cells ignored
  vtkIdType Lines = 0;                  ///< line cells ignored
  vtkIdType MaxPolygonSize = 0;
};

/** Copies polygons and strips (as triangles) of input into a soup. */
CURVATURECYCLESFILTERS_EXPORT SoupConversion PolyDataToSoup(vtkPolyData* input);

/** Per corner of `soup` (conv's, or the prepared one: same faces and corners), the value of
 * a per-side cell array (NaN where it has none). */
std::vector<double> SideValuesFromCellArray(
  const SoupConversion& conv, const PolygonSoup& soup, vtkDataArray* array);

/** A new, named data array with the given number of components (output arrays). */
template<typename ArrayT>
vtkNew<ArrayT> NamedArray(const char* name, int components = 1)
{
  vtkNew<ArrayT> a;
  a->SetName(name);
  a->SetNumberOfComponents(components);
  return a;
}

/** A polyline output built cell by cell: its own double points and its lines, then set on
 * the output polydata. */
struct Polylines
{
  vtkNew<vtkPoints> Points;
  vtkNew<vtkCellArray> Lines;
  Polylines() { this->Points->SetDataTypeToDouble(); }
  void SetOn(vtkPolyData* out) const
  {
    out->SetPoints(this->Points);
    out->SetLines(this->Lines);
  }
};

/** The core's parallel loops (ParallelFor) partitioned by vtkSMPTools: the core stays
 * VTK-free, the filters plug this in. */
void SMPFor(Id n, const std::function<void(Id, Id)>& body);

/** Every mesh problem as one warning/error sentence, "" if none. */
std::string DescribeDiagnostics(const MeshDiagnostics& diag);

/** The invalid components, one sentence each, "" if all are valid. */
std::string DescribeInvalidComponents(const SurfaceMesh& mesh);

} // namespace curvaturecycles

#endif
