// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCurvatureCyclesParallel.h"

#include <vtkAlgorithm.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommunicator.h>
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
#include <cmath>
#include <cstring>
#include <map>
#include <set>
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

/** Merges by global ids: one point per id, numbered in ascending id (partition-free). */
MergedPoints MergePointsByGlobalIds(const std::vector<vtkPolyData*>& pieces)
{
  MergedPoints merged;
  merged.Map.resize(pieces.size());
  std::map<vtkIdType, vtkIdType> number; // global id -> merged id
  for (size_t p = 0; p < pieces.size(); ++p)
  {
    vtkDataArray* gids = pieces[p]->GetPointData()->GetGlobalIds();
    for (vtkIdType i = 0; i < pieces[p]->GetNumberOfPoints(); ++i)
    {
      if (number.emplace(static_cast<vtkIdType>(gids->GetTuple1(i)), 0).second)
      {
        merged.Source.emplace_back(static_cast<int>(p), i);
      }
    }
  }
  // The first copy of each id, in ascending id: std::map iterates in key order.
  std::vector<std::pair<int, vtkIdType>> firstCopy(merged.Source.size());
  vtkIdType next = 0;
  for (auto& entry : number)
  {
    entry.second = next++;
  }
  for (const auto& src : merged.Source)
  {
    vtkDataArray* gids = pieces[src.first]->GetPointData()->GetGlobalIds();
    firstCopy[number[static_cast<vtkIdType>(gids->GetTuple1(src.second))]] = src;
  }
  merged.Source.swap(firstCopy);
  for (size_t p = 0; p < pieces.size(); ++p)
  {
    vtkDataArray* gids = pieces[p]->GetPointData()->GetGlobalIds();
    merged.Map[p].resize(pieces[p]->GetNumberOfPoints());
    for (vtkIdType i = 0; i < pieces[p]->GetNumberOfPoints(); ++i)
    {
      merged.Map[p][i] = number[static_cast<vtkIdType>(gids->GetTuple1(i))];
    }
  }
  return merged;
}

/** Merges by identical coordinates across pieces, numbered by first appearance. */
MergedPoints MergePointsByCoordinates(const std::vector<vtkPolyData*>& pieces)
{
  MergedPoints merged;
  merged.Map.resize(pieces.size());
  std::map<PointKey, std::pair<vtkIdType, int>> byCoordinates; // merged id, its piece
  for (size_t p = 0; p < pieces.size(); ++p)
  {
    vtkPolyData* pd = pieces[p];
    const vtkIdType n = pd->GetNumberOfPoints();
    merged.Map[p].resize(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      const vtkIdType next = static_cast<vtkIdType>(merged.Source.size());
      vtkIdType id = next;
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
  bool byCellGlobalIds = true;
  vtkDataSetAttributes::FieldList pointFields, cellFields;
  for (vtkPolyData* pd : pieces)
  {
    byGlobalIds = byGlobalIds && pd->GetPointData()->GetGlobalIds() != nullptr;
    byCellGlobalIds = byCellGlobalIds && pd->GetCellData()->GetGlobalIds() != nullptr;
    pointFields.IntersectFieldList(pd->GetPointData());
    cellFields.IntersectFieldList(pd->GetCellData());
  }
  byCellGlobalIds = byCellGlobalIds && byGlobalIds;
  const MergedPoints merged =
    byGlobalIds ? MergePointsByGlobalIds(pieces) : MergePointsByCoordinates(pieces);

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
    // The owned cells of this type as (piece, cell), rank by rank, or in ascending global
    // cell id when every piece has them (the order then does not depend on the partition).
    std::vector<std::pair<size_t, vtkIdType>> order;
    std::vector<double> orderKey;
    for (size_t p = 0; p < pieces.size(); ++p)
    {
      vtkPolyData* pd = pieces[p];
      // First cell id of each type, and the end of the last.
      const vtkIdType bounds[5] = { 0, pd->GetNumberOfVerts(),
        pd->GetNumberOfVerts() + pd->GetNumberOfLines(),
        pd->GetNumberOfVerts() + pd->GetNumberOfLines() + pd->GetNumberOfPolys(),
        pd->GetNumberOfCells() };
      vtkDataArray* cellIds = byCellGlobalIds ? pd->GetCellData()->GetGlobalIds() : nullptr;
      for (vtkIdType c : owned[p])
      {
        if (c >= bounds[type] && c < bounds[type + 1])
        {
          order.emplace_back(p, c);
          orderKey.push_back(cellIds != nullptr ? cellIds->GetTuple1(c) : 0.0);
        }
      }
    }
    std::vector<size_t> rank(order.size());
    for (size_t k = 0; k < rank.size(); ++k)
    {
      rank[k] = k;
    }
    std::stable_sort(rank.begin(), rank.end(),
      [&orderKey](size_t a, size_t b) { return orderKey[a] < orderKey[b]; });
    for (size_t k : rank)
    {
      const size_t p = order[k].first;
      const vtkIdType c = order[k].second;
      vtkPolyData* pd = pieces[p];
      pd->GetCellPoints(c, ids);
      std::vector<vtkIdType> key(ids->GetNumberOfIds());
      for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
      {
        ids->SetId(i, merged.Map[p][ids->GetId(i)]);
        key[i] = ids->GetId(i);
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
  if (pieces.size() == 1 && pieces[0]->GetPointData()->GetGlobalIds() == nullptr)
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

namespace
{

/** True on every rank iff `local` is true on every rank (collective). */
bool OnAllRanks(vtkMultiProcessController* controller, bool local, bool& all)
{
  const int mine = local ? 1 : 0;
  int result = 0;
  if (controller->AllReduce(&mine, &result, 1, vtkCommunicator::MIN_OP) == 0)
  {
    return false;
  }
  all = result != 0;
  return true;
}

/** Every rank's `send`, concatenated in rank order; rank r's part starts at offsets[r]. */
bool AllGatherDoubles(vtkMultiProcessController* controller, const std::vector<double>& send,
  std::vector<double>& received, std::vector<vtkIdType>& offsets)
{
  const int n = controller->GetNumberOfProcesses();
  const vtkIdType length = static_cast<vtkIdType>(send.size());
  std::vector<vtkIdType> lengths(n, 0);
  if (controller->AllGather(&length, lengths.data(), 1) == 0)
  {
    return false;
  }
  offsets.assign(n + 1, 0);
  for (int r = 0; r < n; ++r)
  {
    offsets[r + 1] = offsets[r] + lengths[r];
  }
  received.resize(static_cast<size_t>(offsets[n]));
  double none = 0.0; // MPI wants valid pointers even for empty buffers
  return controller->AllGatherV(send.empty() ? &none : send.data(),
           received.empty() ? &none : received.data(), length, lengths.data(), offsets.data()) != 0;
}

bool IsFinite(const PointKey& key)
{
  return std::isfinite(key[0]) && std::isfinite(key[1]) && std::isfinite(key[2]);
}

/**
 * The extended piece while it grows: points with their keys (global id or coordinates),
 * faces with their sort key (global cell id) and origin, and the sorted point keys of every
 * face, to add each face once.
 */
struct GrowingPiece
{
  std::vector<PointKey> Keys;
  std::vector<double> Coordinates;
  std::map<PointKey, Id> Index; // key -> first point with it
  std::vector<Id> Offsets{ 0 };
  std::vector<Id> Connectivity;
  std::vector<double> FaceKey;
  std::vector<Id> FaceOrigin;
  std::set<std::vector<PointKey>> Faces;

  Id AddPoint(const PointKey& key, const double* x)
  {
    const Id id = static_cast<Id>(this->Keys.size());
    this->Keys.push_back(key);
    this->Coordinates.insert(this->Coordinates.end(), x, x + 3);
    this->Index.emplace(key, id);
    return id;
  }
  /** False (and nothing added) if a face on the same points is there already. */
  bool AddFace(const std::vector<Id>& points, double faceKey, Id origin)
  {
    std::vector<PointKey> sorted;
    for (Id p : points)
    {
      sorted.push_back(this->Keys[p]);
    }
    std::sort(sorted.begin(), sorted.end());
    if (!this->Faces.insert(std::move(sorted)).second)
    {
      return false;
    }
    this->Connectivity.insert(this->Connectivity.end(), points.begin(), points.end());
    this->Offsets.push_back(static_cast<Id>(this->Connectivity.size()));
    this->FaceKey.push_back(faceKey);
    this->FaceOrigin.push_back(origin);
    return true;
  }
};

/**
 * Keys of the points on a side that only one face of the extended piece has: the only
 * points whose ring of faces can be incomplete here (a point inside the piece has all its
 * faces, on a manifold surface).
 */
std::set<PointKey> BorderKeys(const GrowingPiece& g)
{
  std::vector<std::pair<Id, Id>> sides;
  for (size_t f = 0; f + 1 < g.Offsets.size(); ++f)
  {
    const Id begin = g.Offsets[f], n = g.Offsets[f + 1] - begin;
    for (Id i = 0; i < n; ++i)
    {
      const Id a = g.Connectivity[begin + i], b = g.Connectivity[begin + (i + 1) % n];
      if (a != b)
      {
        sides.emplace_back(std::min(a, b), std::max(a, b));
      }
    }
  }
  std::sort(sides.begin(), sides.end());
  std::set<PointKey> border;
  for (size_t i = 0; i < sides.size();)
  {
    size_t j = i;
    while (j < sides.size() && sides[j] == sides[i])
    {
      ++j;
    }
    if (j - i == 1)
    {
      for (Id p : { sides[i].first, sides[i].second })
      {
        if (IsFinite(g.Keys[p]))
        {
          border.insert(g.Keys[p]);
        }
      }
    }
    i = j;
  }
  return border;
}

/** One face for sending: its key, its size, then per point its key and coordinates. */
void EncodeFace(const GrowingPiece& g, Id f, std::vector<double>& out)
{
  const Id begin = g.Offsets[f], n = g.Offsets[f + 1] - begin;
  out.push_back(g.FaceKey[f]);
  out.push_back(static_cast<double>(n));
  for (Id i = 0; i < n; ++i)
  {
    const Id p = g.Connectivity[begin + i];
    out.insert(out.end(), g.Keys[p].begin(), g.Keys[p].end());
    out.insert(out.end(), &g.Coordinates[3 * static_cast<size_t>(p)],
      &g.Coordinates[3 * static_cast<size_t>(p)] + 3);
  }
}

/** The faces in [begin, end) of a received buffer that touch `border` and are new. */
void DecodeFaces(const std::vector<double>& in, vtkIdType begin, vtkIdType end,
  const std::set<PointKey>& border, GrowingPiece& g, vtkIdType& added)
{
  std::vector<PointKey> keys;
  std::vector<Id> points;
  for (vtkIdType k = begin; k < end;)
  {
    const double faceKey = in[k];
    const vtkIdType n = static_cast<vtkIdType>(in[k + 1]);
    const vtkIdType first = k + 2;
    k = first + 6 * n;
    keys.clear();
    bool touches = false;
    for (vtkIdType i = 0; i < n; ++i)
    {
      const double* at = &in[first + 6 * i];
      keys.push_back(PointKey{ at[0], at[1], at[2] });
      touches = touches || border.count(keys.back()) > 0;
    }
    if (!touches)
    {
      continue;
    }
    points.clear();
    for (vtkIdType i = 0; i < n; ++i)
    {
      const auto found = g.Index.find(keys[i]);
      points.push_back(
        found != g.Index.end() ? found->second : g.AddPoint(keys[i], &in[first + 6 * i + 3]));
    }
    added += g.AddFace(points, faceKey, NoId) ? 1 : 0;
  }
}

/** The piece's own points and faces (all of them, ghost cells of the input included). */
GrowingPiece StartPiece(vtkPolyData* piece, const SoupConversion& conv, bool byPointIds,
  bool byCellIds, std::vector<Id>& owned)
{
  GrowingPiece g;
  vtkDataArray* pointIds = byPointIds ? piece->GetPointData()->GetGlobalIds() : nullptr;
  vtkDataArray* cellIds = byCellIds ? piece->GetCellData()->GetGlobalIds() : nullptr;
  vtkDataArray* ghosts = piece->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName());
  const Id np = conv.Soup.NumberOfPoints();
  for (Id p = 0; p < np; ++p)
  {
    const double* x = &conv.Soup.Points[3 * static_cast<size_t>(p)];
    const PointKey key = pointIds != nullptr ? PointKey{ pointIds->GetTuple1(p), 0.0, 0.0 }
                                             : PointKey{ x[0], x[1], x[2] };
    g.AddPoint(key, x);
  }
  std::vector<Id> points;
  for (Id f = 0; f < conv.Soup.NumberOfFaces(); ++f)
  {
    const vtkIdType cell = conv.FaceCell[f];
    points.assign(conv.Soup.Connectivity.begin() + conv.Soup.Offsets[f],
      conv.Soup.Connectivity.begin() + conv.Soup.Offsets[f + 1]);
    // Faces repeated inside the piece stay apart, as in a serial run: only faces of other
    // ranks go through the duplicate test.
    std::vector<PointKey> sorted;
    for (Id p : points)
    {
      sorted.push_back(g.Keys[p]);
    }
    std::sort(sorted.begin(), sorted.end());
    g.Faces.insert(std::move(sorted));
    g.Connectivity.insert(g.Connectivity.end(), points.begin(), points.end());
    g.Offsets.push_back(static_cast<Id>(g.Connectivity.size()));
    g.FaceKey.push_back(cellIds != nullptr ? cellIds->GetTuple1(cell) : 0.0);
    g.FaceOrigin.push_back(f);
    const bool ghost = ghosts != nullptr &&
      (static_cast<int>(ghosts->GetTuple1(cell)) & vtkDataSetAttributes::DUPLICATECELL) != 0;
    bool finite = true;
    for (Id p : points)
    {
      finite = finite && IsFinite(g.Keys[p]);
    }
    if (!ghost && finite)
    {
      owned.push_back(f);
    }
  }
  return g;
}

/** The soup of the grown piece, points by ascending key[0] (global id) if `sortPoints`,
 * faces by ascending global cell id if `sortFaces`. */
void FinishPiece(
  const GrowingPiece& g, Id inputPoints, bool sortPoints, bool sortFaces, GhostedPiece& out)
{
  const Id np = static_cast<Id>(g.Keys.size());
  const Id nf = static_cast<Id>(g.FaceKey.size());
  std::vector<Id> pointOrder(np), faceOrder(nf);
  for (Id p = 0; p < np; ++p)
  {
    pointOrder[p] = p;
  }
  for (Id f = 0; f < nf; ++f)
  {
    faceOrder[f] = f;
  }
  if (sortPoints)
  {
    std::stable_sort(pointOrder.begin(), pointOrder.end(),
      [&g](Id a, Id b) { return g.Keys[a][0] < g.Keys[b][0]; });
  }
  if (sortFaces)
  {
    std::stable_sort(
      faceOrder.begin(), faceOrder.end(), [&g](Id a, Id b) { return g.FaceKey[a] < g.FaceKey[b]; });
  }
  std::vector<Id> newId(np);
  out.Soup = PolygonSoup();
  for (Id k = 0; k < np; ++k)
  {
    const Id p = pointOrder[k];
    newId[p] = k;
    out.Soup.AddPoint(g.Coordinates[3 * static_cast<size_t>(p)],
      g.Coordinates[3 * static_cast<size_t>(p) + 1], g.Coordinates[3 * static_cast<size_t>(p) + 2]);
  }
  out.InputPoint.assign(newId.begin(), newId.begin() + inputPoints);
  out.FaceOrigin.clear();
  std::vector<Id> face;
  for (Id f : faceOrder)
  {
    face.clear();
    for (Id c = g.Offsets[f]; c < g.Offsets[f + 1]; ++c)
    {
      face.push_back(newId[g.Connectivity[c]]);
    }
    out.Soup.AddFace(face);
    out.FaceOrigin.push_back(g.FaceOrigin[f]);
  }
}

} // namespace

int NumberOfProcesses()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller != nullptr ? controller->GetNumberOfProcesses() : 1;
}

bool SumOverRanks(std::vector<double>& values)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (controller == nullptr || controller->GetNumberOfProcesses() <= 1)
  {
    return true;
  }
  std::vector<double> sum(values.size(), 0.0);
  double none = 0.0;
  if (controller->AllReduce(values.empty() ? &none : values.data(),
        sum.empty() ? &none : sum.data(), static_cast<vtkIdType>(values.size()),
        vtkCommunicator::SUM_OP) == 0)
  {
    return false;
  }
  values.swap(sum);
  return true;
}

bool ExtendByGhostLayers(
  vtkPolyData* piece, const SoupConversion& conv, int layers, GhostedPiece& ghosted)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const bool empty = conv.Soup.NumberOfPoints() == 0;
  bool byPointIds = piece->GetPointData()->GetGlobalIds() != nullptr || empty;
  bool byCellIds = piece->GetCellData()->GetGlobalIds() != nullptr || empty;
  const bool parallel = controller != nullptr && controller->GetNumberOfProcesses() > 1;
  if (parallel &&
    (!OnAllRanks(controller, byPointIds, byPointIds) ||
      !OnAllRanks(controller, byCellIds, byCellIds)))
  {
    return false;
  }
  byPointIds = byPointIds && !empty;
  byCellIds = byCellIds && byPointIds;
  std::vector<Id> owned;
  GrowingPiece g = StartPiece(piece, conv, byPointIds, byCellIds, owned);
  const int me = parallel ? controller->GetLocalProcessId() : 0;
  ghosted.GhostFaces = 0;
  for (int ring = 0; parallel && ring < layers; ++ring)
  {
    // 1. Every rank learns the border points of every other rank's extended piece.
    const std::set<PointKey> border = BorderKeys(g);
    std::vector<double> send, received;
    std::vector<vtkIdType> offsets;
    for (const PointKey& key : border)
    {
      send.insert(send.end(), key.begin(), key.end());
    }
    if (!AllGatherDoubles(controller, send, received, offsets))
    {
      return false;
    }
    std::set<PointKey> wanted;
    for (int r = 0; r + 1 < static_cast<int>(offsets.size()); ++r)
    {
      for (vtkIdType k = offsets[r]; r != me && k < offsets[r + 1]; k += 3)
      {
        wanted.insert(PointKey{ received[k], received[k + 1], received[k + 2] });
      }
    }
    // 2. ... and receives the owned faces of the others that touch its border.
    send.clear();
    for (Id f : owned)
    {
      bool touches = false;
      for (Id c = g.Offsets[f]; !touches && c < g.Offsets[f + 1]; ++c)
      {
        touches = wanted.count(g.Keys[g.Connectivity[c]]) > 0;
      }
      if (touches)
      {
        EncodeFace(g, f, send);
      }
    }
    if (!AllGatherDoubles(controller, send, received, offsets))
    {
      return false;
    }
    vtkIdType added = 0;
    for (int r = 0; r + 1 < static_cast<int>(offsets.size()); ++r)
    {
      if (r != me)
      {
        DecodeFaces(received, offsets[r], offsets[r + 1], border, g, added);
      }
    }
    ghosted.GhostFaces += added;
    // Once no rank grows, the rings hold every connected face: further rounds add nothing.
    bool done = false;
    if (!OnAllRanks(controller, added == 0, done))
    {
      return false;
    }
    if (done)
    {
      break;
    }
  }
  FinishPiece(g, conv.Soup.NumberOfPoints(), byPointIds, byCellIds, ghosted);
  return true;
}

} // namespace curvaturecycles
