// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvatureCyclesParallel.h"

#include <vtkAlgorithm.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <map>
#include <vector>

namespace curvaturecycles
{
namespace
{

bool HasAnything(vtkPolyData* pd)
{
  return pd != nullptr && (pd->GetNumberOfPoints() > 0 || pd->GetNumberOfCells() > 0);
}

/**
 * The key a point is merged by. Pieces of one surface carry bit-identical copies of a shared
 * point (a redistribution copies coordinates, it does not compute them), so identical
 * coordinates are the test; a tolerance would also glue distinct points of a fine mesh, and
 * points that coincide inside one piece (an unmerged seam) stay apart as in a serial run.
 */
using PointKey = std::array<double, 3>;

struct MergedPoints
{
  std::vector<std::vector<vtkIdType>> Map;       ///< per piece: local point id -> merged id
  std::vector<std::pair<int, vtkIdType>> Source; ///< merged id -> (piece, local id) copied
};

MergedPoints MergePoints(const std::vector<vtkPolyData*>& pieces, bool byGlobalIds)
{
  MergedPoints merged;
  merged.Map.resize(pieces.size());
  std::map<vtkIdType, vtkIdType> byId;
  std::map<PointKey, std::pair<vtkIdType, int>> byCoordinates; // merged id, its piece
  for (size_t p = 0; p < pieces.size(); ++p)
  {
    vtkPolyData* pd = pieces[p];
    const vtkIdType n = pd->GetNumberOfPoints();
    vtkDataArray* gids = byGlobalIds ? pd->GetPointData()->GetGlobalIds() : nullptr;
    merged.Map[p].resize(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      const vtkIdType next = static_cast<vtkIdType>(merged.Source.size());
      vtkIdType id = next;
      if (gids != nullptr)
      {
        id = byId.emplace(static_cast<vtkIdType>(gids->GetTuple1(i)), next).first->second;
      }
      else
      {
        PointKey key;
        pd->GetPoint(i, key.data());
        auto found = byCoordinates.find(key);
        if (found == byCoordinates.end())
        {
          byCoordinates.emplace(key, std::make_pair(next, static_cast<int>(p)));
        }
        else if (found->second.second != static_cast<int>(p))
        {
          id = found->second.first;
        }
      }
      if (id == next)
      {
        merged.Source.emplace_back(static_cast<int>(p), i);
      }
      merged.Map[p][i] = id;
    }
  }
  return merged;
}

/** The owned cells of one piece (not DUPLICATECELL ghosts), as polydata cell ids. */
std::vector<vtkIdType> OwnedCells(vtkPolyData* pd)
{
  vtkDataArray* ghosts = pd->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName());
  std::vector<vtkIdType> cells;
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
  {
    if (ghosts == nullptr ||
      (static_cast<int>(ghosts->GetTuple1(c)) & vtkDataSetAttributes::DUPLICATECELL) == 0)
    {
      cells.push_back(c);
    }
  }
  return cells;
}

/** Appends the non-empty pieces into whole, merging shared points. */
void AppendPieces(const std::vector<vtkPolyData*>& pieces, vtkPolyData* whole)
{
  bool byGlobalIds = true;
  vtkDataSetAttributes::FieldList pointFields, cellFields;
  for (vtkPolyData* pd : pieces)
  {
    byGlobalIds = byGlobalIds && pd->GetPointData()->GetGlobalIds() != nullptr;
    pointFields.IntersectFieldList(pd->GetPointData());
    cellFields.IntersectFieldList(pd->GetCellData());
  }
  const MergedPoints merged = MergePoints(pieces, byGlobalIds);

  vtkNew<vtkPoints> points;
  points->SetDataType(pieces[0]->GetPoints()->GetDataType());
  points->SetNumberOfPoints(static_cast<vtkIdType>(merged.Source.size()));
  vtkPointData* outPD = whole->GetPointData();
  outPD->CopyAllocate(pointFields, points->GetNumberOfPoints());
  for (size_t i = 0; i < merged.Source.size(); ++i)
  {
    const auto& src = merged.Source[i];
    vtkPolyData* pd = pieces[src.first];
    points->SetPoint(static_cast<vtkIdType>(i), pd->GetPoint(src.second));
    outPD->CopyData(
      pointFields, pd->GetPointData(), src.first, src.second, static_cast<vtkIdType>(i));
  }
  whole->SetPoints(points);

  // vtkPolyData numbers its cells verts, lines, polygons, strips: append in that order so
  // that the cell data follows its cells.
  std::vector<std::vector<vtkIdType>> owned;
  for (vtkPolyData* pd : pieces)
  {
    owned.push_back(OwnedCells(pd));
  }
  vtkNew<vtkCellArray> arrays[4];
  vtkCellData* outCD = whole->GetCellData();
  outCD->CopyAllocate(cellFields);
  vtkIdType outCell = 0;
  vtkNew<vtkIdList> ids;
  std::map<std::vector<vtkIdType>, size_t> firstPiece; // sorted points + type -> first piece
  for (int type = 0; type < 4; ++type)
  {
    for (size_t p = 0; p < pieces.size(); ++p)
    {
      vtkPolyData* pd = pieces[p];
      // First cell id of each type, and the end of the last.
      const vtkIdType bounds[5] = { 0, pd->GetNumberOfVerts(),
        pd->GetNumberOfVerts() + pd->GetNumberOfLines(),
        pd->GetNumberOfVerts() + pd->GetNumberOfLines() + pd->GetNumberOfPolys(),
        pd->GetNumberOfCells() };
      const vtkIdType begin = bounds[type];
      const vtkIdType end = bounds[type + 1];
      for (vtkIdType c : owned[p])
      {
        if (c < begin || c >= end)
        {
          continue;
        }
        pd->GetCellPoints(c, ids);
        std::vector<vtkIdType> key(ids->GetNumberOfIds());
        for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
        {
          ids->SetId(k, merged.Map[p][ids->GetId(k)]);
          key[k] = ids->GetId(k);
        }
        // A cell that an earlier piece already holds on the same points is a copy (ParaView
        // 5.11's RedistributeDataSet "Assign to all regions" duplicates border cells without
        // marking them as ghosts); copies inside one piece stay, as in a serial run.
        std::sort(key.begin(), key.end());
        key.push_back(type);
        const auto seen = firstPiece.emplace(std::move(key), p).first->second;
        if (seen != p)
        {
          continue;
        }
        arrays[type]->InsertNextCell(ids);
        outCD->CopyData(cellFields, pd->GetCellData(), static_cast<int>(p), c, outCell++);
      }
    }
  }
  whole->SetVerts(arrays[0]);
  whole->SetLines(arrays[1]);
  whole->SetPolys(arrays[2]);
  whole->SetStrips(arrays[3]);
  // The ghosts are gone: the whole surface has none.
  outPD->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  outCD->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  whole->GetFieldData()->ShallowCopy(pieces[0]->GetFieldData());
}

} // namespace

GatheredPiece GatherPiecesToRoot(vtkPolyData* piece, vtkPolyData* whole)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (controller == nullptr || controller->GetNumberOfProcesses() <= 1)
  {
    return GatheredPiece::Serial;
  }
  // Send a shallow copy: the gather must not see (or change) the pipeline's information.
  vtkNew<vtkPolyData> send;
  send->ShallowCopy(piece);
  std::vector<vtkSmartPointer<vtkDataObject>> received;
  if (controller->Gather(send, received, 0) == 0)
  {
    return GatheredPiece::Failed;
  }
  if (controller->GetLocalProcessId() != 0)
  {
    return GatheredPiece::NotRoot;
  }
  std::vector<vtkPolyData*> pieces;
  for (const auto& object : received)
  {
    vtkPolyData* pd = vtkPolyData::SafeDownCast(object);
    if (HasAnything(pd))
    {
      pieces.push_back(pd);
    }
  }
  if (pieces.size() == 1)
  {
    whole->ShallowCopy(pieces[0]);
  }
  else if (pieces.size() > 1)
  {
    AppendPieces(pieces, whole);
  }
  return GatheredPiece::Whole;
}

bool UseWholeSurface(vtkAlgorithm* self, vtkPolyData*& input, vtkPolyData* gathered, int& status)
{
  switch (GatherPiecesToRoot(input, gathered))
  {
    case GatheredPiece::Serial:
      return true;
    case GatheredPiece::Whole:
      input = gathered;
      return true;
    case GatheredPiece::NotRoot:
      status = 1;
      return false;
    case GatheredPiece::Failed:
      break;
  }
  vtkErrorWithObjectMacro(self, << "Gathering the distributed input onto rank 0 failed.");
  status = 0;
  return false;
}

} // namespace curvaturecycles
