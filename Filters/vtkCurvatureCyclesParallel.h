// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkCurvatureCyclesParallel.h
 * @brief Private helper of the filters: distributed pieces under MPI.
 *
 * Fundamental cycles and their pairing are global (a spanning tree of the whole surface):
 * vtkFundamentalCycles and vtkCyclePairing gather the pieces of their input onto rank 0,
 * compute there and leave the other ranks an empty output. The curvature frame and the edge
 * weights are per vertex and per side: they compute on their own piece, the frame after
 * fetching enough ghost layers from the other ranks (ExtendByGhostLayers) that the values
 * at the points of the piece's own cells equal a serial run's. Without a global controller,
 * or with one process, nothing changes.
 */
#ifndef vtkCurvatureCyclesParallel_h
#define vtkCurvatureCyclesParallel_h

#include "vtkCurvatureCyclesConversion.h" // for SoupConversion

#include <vector>

class vtkAlgorithm;
class vtkPolyData;

namespace curvaturecycles
{

/** What a filter does with its input after GatherPiecesToRoot. */
enum class GatheredPiece
{
  Serial,  ///< one process: use the input as it is (the serial code path, unchanged)
  Whole,   ///< rank 0 of several: use the gathered surface
  NotRoot, ///< another rank: leave the output empty and succeed
  Failed   ///< the communication failed (the message says why)
};

/**
 * Collective when the global vtkMultiProcessController has more than one process: every
 * rank must call it, in the same order, before it can fail on its own piece. On rank 0,
 * `whole` receives the pieces of all ranks: cells that are not ghosts (vtkGhostType
 * DUPLICATECELL, nor copies of a cell of an earlier rank on the same points), verts,
 * lines, polygons and strips in that order, points that are the same on several ranks
 * merged, point and cell arrays that all non-empty pieces share, the field data of the
 * first non-empty piece.
 *
 * The numbering does not depend on the partition when the pieces carry global ids: with
 * point global ids on every non-empty piece the points are merged by them and numbered in
 * ascending global id, with cell global ids too the cells of each type follow ascending
 * global cell id (vtkGenerateGlobalIds, ParaView's "Global Point And Cell Ids", before the
 * data are split). The cycles then equal the serial run's when the global ids follow the
 * serial numbering. Without global ids points are merged by identical coordinates and
 * numbered piece by piece, rank by rank: a valid result that may differ from the serial one
 * (roots and ties in the weights follow the numbering). When only one rank holds anything and
 * it has no point global ids (a serial reader under MPI), `whole` is that piece as it is.
 */
GatheredPiece GatherPiecesToRoot(vtkPolyData* piece, vtkPolyData* whole);

/**
 * The filters' use of GatherPiecesToRoot: points `input` at the surface to compute on
 * (`gathered` on rank 0 under MPI) and returns true, or returns false when this rank is done
 * (another rank: `status` 1, empty output; failed communication: `status` 0, an error on
 * `self`).
 */
bool UseWholeSurface(vtkAlgorithm* self, vtkPolyData*& input, vtkPolyData* gathered, int& status);

/** Processes of the global vtkMultiProcessController (1 without one): > 1 means MPI pieces. */
int NumberOfProcesses();

/**
 * Collective (every rank, as many values): sums `values` over the ranks in place. False if
 * the communication failed.
 */
bool SumOverRanks(std::vector<double>& values);

/** A piece with ghost layers, as ExtendByGhostLayers returns it. */
struct GhostedPiece
{
  PolygonSoup Soup;           ///< the piece's faces and the ghost faces, points of both
  std::vector<Id> InputPoint; ///< soup point of each input point
  std::vector<Id> FaceOrigin; ///< per soup face: its face in the input's soup, or NoId
  vtkIdType GhostFaces = 0;   ///< faces fetched from other ranks
};

/**
 * Collective when the global controller has more than one process: every rank calls it
 * with the same `layers`, whatever its piece holds. Extends `piece` (as `conv`, its
 * PolyDataToSoup) by `layers` rings of faces of the other ranks: ring k holds the faces of
 * other ranks that touch a point of the piece's faces or of rings 1..k-1, so a value that
 * depends on the faces within `layers` - 1 edges of a point (plus its own ring) equals the
 * serial one at every point of the piece's faces. Only cells that are not DUPLICATECELL
 * ghosts are sent (each cell comes from a rank that owns it); a face already present on the
 * same points (one of the input's ghost cells) is not added again. Points are matched by
 * point global ids if every non-empty piece has them, else by identical coordinates.
 * With point global ids the soup's points follow ascending global id, with cell global ids
 * its faces ascending global cell id, as in the gathered surface: the per-point sums run in
 * the serial order and give bit-identical values when the global ids follow the serial
 * numbering. One round of two all-gathers per ring, of the keys of the points on the border
 * of each rank's extended piece and of the faces that touch them (and a reduction); the
 * rounds stop early when no rank grows any more. False if the communication failed.
 */
bool ExtendByGhostLayers(
  vtkPolyData* piece, const SoupConversion& conv, int layers, GhostedPiece& ghosted);

} // namespace curvaturecycles

#endif
