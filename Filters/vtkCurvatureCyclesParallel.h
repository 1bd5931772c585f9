// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkCurvatureCyclesParallel.h
 * @brief Private helper of the filters: the distributed surface gathered onto rank 0.
 *
 * Fundamental cycles and their pairing are global (a spanning tree of the whole surface),
 * and the curvature frame and edge weights must see every neighbour of a vertex to equal a
 * serial run. Under MPI (ParaView's pvbatch/pvserver) each filter therefore gathers the
 * pieces of its input onto rank 0, computes there and leaves the other ranks an empty
 * output. Without a global controller, or with one process, nothing changes.
 */
#ifndef vtkCurvatureCyclesParallel_h
#define vtkCurvatureCyclesParallel_h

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
 * DUPLICATECELL, nor copies of a cell of an earlier rank on the same points) in rank order,
 * verts, lines, polygons and strips in that order, points
 * that are the same on several ranks merged (by point global ids if every non-empty piece
 * has them, else by identical coordinates), point and cell arrays that all non-empty
 * pieces share, the field data of the first non-empty piece. When only one rank holds
 * anything (a serial reader under MPI), `whole` is that piece as it is.
 */
GatheredPiece GatherPiecesToRoot(vtkPolyData* piece, vtkPolyData* whole);

/**
 * The filters' use of GatherPiecesToRoot: points `input` at the surface to compute on
 * (`gathered` on rank 0 under MPI) and returns true, or returns false when this rank is done
 * (another rank: `status` 1, empty output; failed communication: `status` 0, an error on
 * `self`).
 */
bool UseWholeSurface(vtkAlgorithm* self, vtkPolyData*& input, vtkPolyData* gathered, int& status);

} // namespace curvaturecycles

#endif
