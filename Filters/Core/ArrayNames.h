// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ArrayNames.h
 * @brief The names of every data array the filters read and write, in one place.
 *
 * VTK names shared arrays once (vtkDataSetAttributes::GhostArrayName()); so does this
 * header, for the arrays that connect the filters (EdgeWeights, vtkOriginalPointIds) and
 * those users read (PairId, Genus). VTK-free, so the filters, the command line and the
 * C++ tests all include it. The Python and ParaView scripts keep the literals a user
 * writes; Plugin/Testing/TestServerManagerXML.py checks that every array name they read is
 * one of these, and that no C++ file of the filters, the CLI, the tests or the plugin's
 * Display classes spells one as a literal.
 */
#ifndef curvaturecycles_ArrayNames_h
#define curvaturecycles_ArrayNames_h

namespace curvaturecycles
{
namespace ArrayNames
{

// vtkCurvatureFrame (Sec. 5): point data.
constexpr const char* MinCurvatureDirection = "MinCurvatureDirection";
constexpr const char* MaxCurvatureDirection = "MaxCurvatureDirection";
constexpr const char* Normals = "Normals"; ///< VTK's name of the active normals
constexpr const char* MinCurvature = "MinCurvature";
constexpr const char* MaxCurvature = "MaxCurvature";
constexpr const char* FieldTurbulence = "FieldTurbulence";
constexpr const char* Singular = "Singular"; ///< 0/1; the hubs of vtkCurvatureEdgeWeights
constexpr const char* SingularKind = "SingularKind";
/** Cell data, FieldSmoothing GloballyOptimal only: the cross field's index of each
 * polygon in quarter turns (an integer; a strip sums its triangles). */
constexpr const char* SingularityIndex = "SingularityIndex";

// vtkCurvatureEdgeWeights (Sec. 5).
/** Cell data, one component per polygon side: the contract vtkFundamentalCycles reads. */
constexpr const char* EdgeWeights = "EdgeWeights";
/** Cell data of output port 1, one line per edge. */
constexpr const char* EdgeWeight = "EdgeWeight";

// vtkFundamentalCycles (Sec. 3): point and cell data of the cycles (port 0).
/** Input point id of each output point (VTK's name, as vtkExtractSelection writes it). */
constexpr const char* OriginalPointIds = "vtkOriginalPointIds";
constexpr const char* CycleId = "CycleId";
constexpr const char* Component = "Component";
constexpr const char* EdgeCount = "EdgeCount";
constexpr const char* Length = "Length";
constexpr const char* GeneratorEdge = "GeneratorEdge";
constexpr const char* BoundaryLoop = "BoundaryLoop";
/** Length of each cycle in the basis metric (CycleBasis.h): length * (epsilon + weight)
 * with edge weights, else Euclidean (Uniform: edges). */
constexpr const char* WeightedLength = "WeightedLength";
/** Point id in the repaired mesh, written only when SplitNonManifold made copies (whose
 * vtkOriginalPointIds is the point they copy): vtkCyclePairing reads the walks by it. */
constexpr const char* MeshPointIds = "MeshPointIds";
// Cell data of the decomposition (port 1).
constexpr const char* EdgeRole = "EdgeRole";
constexpr const char* CandidateLength = "CandidateLength";
// Field data of both ports: per component, then the options and the repairs.
constexpr const char* Genus = "Genus";
constexpr const char* BoundaryLoops = "BoundaryLoops";
constexpr const char* EulerCharacteristic = "EulerCharacteristic";
constexpr const char* GeneratorCount = "GeneratorCount";
constexpr const char* ComponentValid = "ComponentValid";
constexpr const char* SelectionMethod = "SelectionMethod";
constexpr const char* TreeType = "TreeType";
/** "TreeCotree" or "Shortest"; with Shortest also BasisOptimal (1 proven optimal, 0
 * certified) and BasisBound (the proved total / optimum ratio bound, 1 when optimal). */
constexpr const char* BasisMethod = "BasisMethod";
constexpr const char* BasisOptimal = "BasisOptimal";
constexpr const char* BasisBound = "BasisBound";
constexpr const char* Repairs = "Repairs";
constexpr const char* MergedPoints = "MergedPoints";
/** The MergeTolerance the points were merged with, written only when some were: the
 * pairing prepares its surface the same way. */
constexpr const char* MergeTolerance = "MergeTolerance";
constexpr const char* SplitPoints = "SplitPoints";
constexpr const char* DroppedFaces = "DroppedFaces";
constexpr const char* FlippedFaces = "FlippedFaces";

// vtkCyclePairing (Sec. 4): cell data of the paired or merged cycles.
constexpr const char* PairId = "PairId";
constexpr const char* PairedCycleId = "PairedCycleId";
constexpr const char* SourceSet = "SourceSet";
constexpr const char* SourceCycleId = "SourceCycleId";
// Field data.
constexpr const char* IntersectionMatrix = "IntersectionMatrix";
constexpr const char* CanonicalSchema = "CanonicalSchema";
constexpr const char* PerfectMatching = "PerfectMatching";
constexpr const char* CompleteBasis = "CompleteBasis";
constexpr const char* Merged = "Merged";
constexpr const char* MergeVerified = "MergeVerified";
constexpr const char* MinimumMatchingVerified = "MinimumMatchingVerified";
constexpr const char* FallbackSet = "FallbackSet";
constexpr const char* MergeReason = "MergeReason";

// --curvature's selection over two metrics (CombinedBasis.h, issue 12).
/** Field data of the cycles, one value per component with genus: the set returned, 0 the
 * combined greedy's, 1 the nearer-metric shortest basis, 2 the Euclidean shortest basis
 * (the fall-back: nothing curvature-aware routed better within the length bound). */
constexpr const char* CurvatureSelection = "CurvatureSelection";
/** Cell data: the pool a cycle came from, 0 the Euclidean candidates, 1 the nearer metric's,
 * 2 the min line's, 3 the max line's (CombinedBasisOptions::LinePools). */
constexpr const char* CandidateMetric = "CandidateMetric";

// vtkHandleTunnelLoops, vtkRemoveSmallHandles, vtkCutToDisk (issue 13).
/** Cell data of the loops: HandleTunnel.h's LoopType (0 handle, 1 tunnel, 2 mixed, 3 trivial,
 * -1 unclassified). */
constexpr const char* LoopType = "LoopType";
/** Field data: lk(c_i-, c_j+) of the output loops, n tuples of n components. */
constexpr const char* LinkingMatrix = "LinkingMatrix";
/** Field data, one string per component that got no labels: why. */
constexpr const char* LoopProblems = "LoopProblems";
/** Field data of the repaired surface: loops cut, total genus before and after. */
constexpr const char* RemovedLoops = "RemovedLoops";
constexpr const char* GenusBefore = "GenusBefore";
constexpr const char* GenusAfter = "GenusAfter";
/** Input cell id of each output cell, -1 for new ones (VTK's name). */
constexpr const char* OriginalCellIds = "vtkOriginalCellIds";
/** Cell data of the seam lines: the branch of the cut graph each seam edge belongs to. */
constexpr const char* SeamId = "SeamId";
/** Field data of the disks: total seam length. */
constexpr const char* SeamLength = "SeamLength";
} // namespace ArrayNames
} // namespace curvaturecycles

#endif
