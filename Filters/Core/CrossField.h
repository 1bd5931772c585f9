// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CrossField.h
 * @brief Globally smooth curvature-aligned cross field with exact singularity indices
 * (beyond paper Sec. 5, after Knoppel, Crane, Pinkall, Schroder, "Globally Optimal
 * Direction Fields", SIGGRAPH 2013).
 *
 * Sec. 5 of the paper smooths the principal directions by a few Laplacian passes and finds
 * twirls by a turbulence threshold. Here the 4-direction field is the minimiser of one
 * quadratic energy over the whole surface, and its singularities are counted, not guessed:
 *
 * - Representation: per vertex one complex number u_v in the vertex's tangent frame; the
 *   cross is the four 4th roots of u_v (Knoppel Sec. 4). The frame of v is the plane of its
 *   normal (the tensor's, turned to the mesh orientation) with angle 0 along the projection
 *   of its first outgoing half-edge; phi_ij is the angle of edge ij projected there.
 * - Connection: transport along an edge keeps the angle to the edge, i.e. rotates by
 *   rho_ij = phi_ji - phi_ij + pi; the cross transports by exp(4 i rho_ij). Knoppel use
 *   intrinsic angles scaled to a full turn; measured on the analytic surfaces of
 *   BenchCurvatureAccuracy both give the same accuracy, and tangent-plane angles need no map
 *   between the frame and the 3D tangent plane (such a map cannot send both representatives
 *   of a line, phi and phi + pi, to one 3D line).
 * - Energy: sum_edges w_ij |u_j - exp(4 i rho_ij) u_i|^2 (cotan weights, clamped to be
 *   non-negative; polygons: area / (deg/2 |e|^2)) plus, for FieldAlignment a > 0,
 *   mu(a) sum_v m_v alpha_v |u_v - q_v|^2, where q_v is the curvature tensor's 4-direction
 *   (the minimum direction to the 4th power), m_v the lumped vertex area and alpha_v the
 *   anisotropy | |k2| - |k1| | / (|k1| + |k2|) above IsotropyTolerance (0 on flat points).
 *   One sparse Hermitian solve for all aligned components: a conjugate gradient
 *   preconditioned by the aggregation multigrid of ConnectionMultigrid.h (default), or by
 *   the diagonal, on the ParallelFor (rows and fixed blocks of the sums partitioned: the
 *   same result on any thread count), or a Cholesky factor. At a = 1 the field is the
 *   tensor's own direction wherever alpha > 0. With a = 0, or on a component without
 *   anisotropy anywhere (a sphere, a plane), the field is the smoothest one: the smallest
 *   eigenvector of the connection Laplacian by inverse power iteration, each step one
 *   multigrid solve started from the coarsest level's eigenvector (or one Cholesky factor),
 *   its free global rotation turned to the tensor where there is any.
 * - Indices: per edge the integer jump k = round((psi_j - psi_i - 4 rho_ij) / 2 pi) of the
 *   field's 4-angle psi against the transport, per face
 *   I_f = sum_{h in f} k_h + 4 (C_f - deg_f + 1) in quarter turns, where C_f counts the
 *   corners of f at which a vertex frame wraps around. Pure integer arithmetic: the indices
 *   of a closed component sum to 4 chi exactly (Poincare-Hopf), whatever the rounding.
 * - Boundaries: the virtual faces of SurfaceMesh (one per boundary loop) take part in the
 *   connection and get an index of their own (FaceIndex of the virtual face, summed in
 *   BoundaryIndexSum): the turning of the field along the loop. Real and virtual indices of a
 * bounded component sum to 4 (2 - 2g), the Euler characteristic of the capped surface; the real
 * faces alone sum to 4 chi - sum_loops (index - 4). The field is free at the boundary (natural
 *   boundary condition): curvature, not the boundary, aligns it.
 *
 * Min and max directions come out of the field, unit, tangent to the tensor's normal and
 * orthogonal (max = N x min). Of the two lines of the cross at v, "min" is the one of
 * smaller |normal curvature| under the vertex's tensor: the score
 * (|II(line 1)| - |II(line 0)|) / (|k1| + |k2|), averaged over a few rings by 8 Jacobi
 * sweeps of the field's own energy (the score changes sign across edges whose jump is odd,
 * where line 0 meets line 1), so that a noisy tensor does not flip lines point by point.
 * Where the averaged score is at most IsotropyTolerance (umbilics, flat points, isotropic
 * components) the choice is combed from the neighbours: a breadth-first visit from the
 * decided vertices (lowest id first) gives each undecided vertex the line nearer to its
 * visitor's transported min line; components with no decided vertex start from their
 * lowest vertex id. A cross field with a quarter-turn singularity has no consistent min
 * line around it: there the labels swap along a seam.
 *
 * Input: the SurfaceMesh built once per run (BuildSurfaceMesh, or the shared prepared
 * surface) and a CurvatureField on the same points, preferably raw
 * (CurvatureFrameOptions::SmoothingIterations = 0): its Normals, MinDirection and the
 * signed curvatures MinCurvature / MaxCurvature along MinDirection / MaxDirection define
 * each vertex's tensor. Connectivity is never rebuilt.
 */
#ifndef curvaturecycles_CrossField_h
#define curvaturecycles_CrossField_h

#include "CoreTypes.h"
#include "CurvatureFrame.h" // CurvatureField, DiagnosticCount, ParallelFor
#include "StageTimes.h"
#include "SurfaceMesh.h"

#include <cstdint>
#include <string>
#include <vector>

namespace curvaturecycles
{

/** The stages of ComputeCrossField (CrossFieldDiagnostics::Times). */
namespace CrossFieldStages
{
constexpr const char* Geometry = "rings, areas, frames";      ///< per vertex and face
constexpr const char* Connection = "edge weights, transport"; ///< per edge, and alignment
constexpr const char* Assembly = "matrix assembly";           ///< the sparse matrix
constexpr const char* Hierarchy = "multigrid hierarchy";      ///< aggregation, Galerkin
constexpr const char* Solve = "solve";                        ///< CG, power iteration
constexpr const char* Labels = "min / max labels";            ///< jumps, sweeps, combing
constexpr const char* Indices = "indices, summary";           ///< face indices, sums
} // namespace CrossFieldStages

/** Quarter turns per full turn: the field is a 4-direction (cross) field. */
constexpr int CrossFieldSymmetry = 4;

// CrossFieldOptions is in CurvatureFrame.h: CurvatureFrameOptions holds one (FieldSmoothing).

/** How the field of one SurfaceMesh component was obtained. */
enum class CrossFieldMode : std::uint8_t
{
  Aligned,   ///< the aligned linear solve (FieldAlignment > 0, some anisotropy)
  Smoothest, ///< smallest eigenvector because FieldAlignment = 0
  Isotropic, ///< smallest eigenvector because no point of the component is anisotropic
  Skipped    ///< invalid component (non-manifold, non-orientable, non-finite): no field
};

struct CrossFieldComponent
{
  CrossFieldMode Mode = CrossFieldMode::Skipped;
  /** Sum of the indices of the real faces, in quarter turns. */
  int IndexSum = 0;
  /** Sum of the indices of the virtual (boundary-loop) faces, in quarter turns. */
  int BoundaryIndexSum = 0;
  /** 4 (2 - 2 genus): what IndexSum + BoundaryIndexSum must be (Poincare-Hopf). */
  int ExpectedIndexSum = 0;
  /** Real faces with a non-zero index. */
  Id SingularFaces = 0;
  /** Smoothest field: inverse power iterations run, and whether PowerTolerance was met. */
  int PowerIterations = 0;
  bool Converged = true;
  /** Smoothest field: the Rayleigh quotient (energy per unit M-norm). */
  double Eigenvalue = 0.0;
};

/** Counts and first ids of the inputs the field had to work around. */
struct CrossFieldDiagnostics
{
  DiagnosticCount ZeroAreaFaces;         ///< real faces of (near) zero area: no weight, no mass
  DiagnosticCount IsolatedPoints;        ///< points in no face: the tensor's frame, no index
  DiagnosticCount FlatPoints;            ///< flat: no alignment weight, the smooth field
  DiagnosticCount IsotropicComponents;   ///< no anisotropy anywhere: the smoothest field
  DiagnosticCount SkippedComponents;     ///< invalid components: the tensor's frame, no index
  DiagnosticCount FoldedPoints;          ///< ring folds over in the tangent plane (bad normal)
  DiagnosticCount UnconvergedComponents; ///< power iteration stopped at MaxPowerIterations
  /** Conjugate gradient iterations of the aligned solve (0 with the Cholesky solver), its
   * final relative residual |b - A u| / |b|, whether it reached SolverTolerance, and the
   * multigrid levels of its preconditioner (0: Jacobi or Cholesky). */
  int SolverIterations = 0;
  double SolverResidual = 0.0;
  bool SolverConverged = true;
  int SolverLevels = 0;
  /** Where the time went, in order (CrossFieldStages names them), for benchmarks and
   * --verbose style reports; process CPU, so parallel loops count every thread. */
  StageTimes Times;
  /** Set when the input cannot be used at all (tensor arrays of the wrong size). */
  std::string Problem;
  /** One line per item above that occurred, for warnings. */
  std::vector<std::string> Describe() const;
};

struct CrossField
{
  /** Per point: the field's line of smaller |curvature|, unit, tangent. */
  std::vector<double> MinDirection;
  /** Per point: N x MinDirection, unit, tangent, orthogonal to MinDirection. */
  std::vector<double> MaxDirection;
  /** Per point: |u_v| over the component's root mean square; near 0 at singularities. */
  std::vector<double> FieldStrength;
  /** Per point: the alignment weight alpha_v in [0, 1] (0: flat, umbilic, isolated). */
  std::vector<double> AlignmentWeight;
  /** Per SurfaceMesh face (real faces, then one virtual face per boundary loop): the
   * index in quarter turns. 0 on skipped components. */
  std::vector<int> FaceIndex;
  /** Per point: 1 when the point is a corner of a real face with a non-zero index. */
  std::vector<std::uint8_t> SingularPoints;
  /** Per SurfaceMesh component. */
  std::vector<CrossFieldComponent> Components;
  CrossFieldDiagnostics Diagnostics;

  /** The index of real face f of the mesh (SurfaceMesh::FaceSource maps it to the input). */
  int SingularityIndex(Id f) const { return this->FaceIndex[f]; }
};

/**
 * The cross field of every valid component of `mesh`, aligned with the per-point tensor of
 * `curvature` (arrays of mesh.NumberOfPoints points). Never throws on bad input: degenerate
 * geometry keeps a finite field and is counted in Diagnostics.
 */
CrossField ComputeCrossField(
  const SurfaceMesh& mesh, const CurvatureField& curvature, const CrossFieldOptions& options);

/**
 * The discrete connection the field lives in, exposed for tests and tools: per half-edge h
 * the angle of h's edge in the tangent frame of its origin (FrameAngle, [0, 2 pi), 0 at
 * VertexHalfEdge, measured counter-clockwise about the normal turned to the mesh
 * orientation), and whether the corner of h's face at that origin is the one where the
 * frame wraps (FrameWraps). Transport along h rotates by FrameAngle[twin(h)] -
 * FrameAngle[h] + pi. `normals` has 3 entries per point (CurvatureField::Normals); entries
 * stay 0 on invalid components.
 */
struct CrossFieldFrames
{
  std::vector<double> FrameAngle;
  std::vector<std::uint8_t> FrameWraps;
};
CrossFieldFrames ComputeCrossFieldFrames(
  const SurfaceMesh& mesh, const std::vector<double>& normals, const ParallelFor& parallel);

} // namespace curvaturecycles

#endif
