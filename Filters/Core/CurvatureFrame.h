// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CurvatureFrame.h
 * @brief Principal curvature line fields on a polygon soup (paper Sec. 5).
 *
 * ComputeCurvatureFrame estimates, at every point of a PolygonSoup, a unit normal and two
 * unit tangent directions of minimum and maximum curvature, smooths them as a line field
 * (a direction and its negative are the same), measures the field's turbulence against the
 * adjacent vertices and marks twirls as Singular so EdgeWeighting can turn them into hubs.
 *
 * Two estimators:
 * - NormalCovariance (the paper, after Garland-Heckbert 97): Q = sum_f w_f N_f N_f^T over
 *   the faces around the vertex. Its eigenvectors, by ascending eigenvalue, are
 *   (1) the direction along which the face normals vary least, i.e. the MINIMUM curvature
 *   direction (on a cylinder: the axis, where Q has a zero eigenvalue), (2) the direction
 *   of largest normal variation, the MAXIMUM curvature direction, (3) the mean normal.
 *   Normal variation along t is about |k(t)| times the ring size, so this ranks directions
 *   by absolute curvature.
 * - CurvatureTensor (Rusinkiewicz 2004): per face, the second fundamental form that best
 *   maps the face's edges to the differences of the vertex normals (least squares, any
 *   polygon size), rotated into each vertex frame and averaged with corner-area weights.
 *   Its eigenpairs give principal directions and curvature values.
 *
 * Conventions. "Minimum" is the principal direction of smaller ABSOLUTE curvature, as in
 * the normal covariance ranking; it does not depend on the orientation of the normals.
 * MinCurvature / MaxCurvature are the signed normal curvatures along the output directions,
 * measured with the per-face tensor for both estimators (positive where the surface bends
 * away from the normal, e.g. 1/r on a sphere with outward normals). The tensor needs
 * consistently oriented faces; the normal covariance does not.
 *
 * Output is finite and tangent everywhere: isolated points, points with non-finite
 * coordinates and points whose faces are all degenerate get the normal (0,0,1) and the
 * frame (1,0,0), (0,1,0); flat and umbilic points (no preferred direction) are counted,
 * given a deterministic tangent frame, and marked Singular.
 */
#ifndef curvaturecycles_CurvatureFrame_h
#define curvaturecycles_CurvatureFrame_h

#include "CoreTypes.h"
#include "ParallelFor.h" // ParallelFor, SerialFor
#include "StageTimes.h"

#include <cstdint>
#include <string>
#include <vector>

namespace curvaturecycles
{

/**
 * Parameters of the globally optimal cross field (CrossField.h, after Knoppel et al. 2013),
 * written once: CurvatureFrameOptions::FieldSmoothing = GloballyOptimal uses them, and
 * ComputeCrossField takes them directly.
 */
struct CrossFieldOptions
{
  /**
   * Fidelity to the curvature tensor against smoothness, in [0, 1]. 0: the smoothest cross
   * field (curvature only turns it as a whole). 1: the tensor's own 4-direction wherever it
   * is anisotropic, interpolated smoothly elsewhere. In between the alignment weight is
   * mu = a / (1 - a) per mean vertex area of the component against the cotan energy, i.e.
   * the tensor is smoothed over about sqrt((1 - a) / a) mean edge lengths. 0.3 was chosen
   * on the Testing/Meshes tuning set (Testing/Benchmarks/README.md, "Cross field"): under
   * 10% normal noise the singularities stay at or near the fewest Poincare-Hopf allows,
   * while clean medians stay within 1.5x of the 3-pass Laplacian field's. Lower values
   * resist more noise (finer meshes need it: the curvature noise grows as 1 / edge length);
   * higher ones follow the tensor closer on clean meshes (0.5 matches the analytic medians).
   */
  double FieldAlignment = 0.3;
  /** Anisotropy | |k2| - |k1| | / (|k1| + |k2|) at or below which a point gets no alignment
   * weight (umbilics; estimator noise on spheres); above it the weight rises linearly to 1. */
  double IsotropyTolerance = 0.01;
  /** A point is flat (no alignment weight) when max(|k1|, |k2|) * h <= FlatTolerance, h the
   * mean length of its edges: the same test as CurvatureFrameOptions::FlatTolerance. */
  double FlatTolerance = 1e-4;
  /** Linear solver of the aligned field. The smoothest field always uses the Cholesky
   * factor (inverse power iteration needs one). */
  enum class SolverType
  {
    Cholesky,          ///< Eigen SimplicialLDLT, AMD ordering
    ConjugateGradient, ///< Jacobi-preconditioned CG (deterministic, parallel), started at q
    Multigrid          ///< CG preconditioned by ConnectionMultigrid.h's V-cycle, started at q
  };
  SolverType Solver = SolverType::Multigrid;
  /** Conjugate gradient: relative residual to reach. 1e-5 moved directions by at most 0.04
   * degrees (99% by < 0.0006) from the exact solve on the 500k-face bench mesh. */
  double SolverTolerance = 1e-5;
  /** Smoothest field: at most this many inverse power iterations ... */
  int MaxPowerIterations = 100;
  /** ... stopping when the field changes by less than this (M-norm, unit field) ... */
  double PowerTolerance = 1e-8;
  /** ... or (multigrid solver) when an iteration lowers the energy (the Rayleigh quotient)
   * by less than this fraction. Where the smallest eigenvalues cluster (surfaces of higher
   * genus, near-symmetric shapes) the eigenvector converges slowly and means little: every
   * field of the cluster is about as smooth. 1e-3 stopped the 500k-face genus-4 bench mesh
   * after a few iterations from the coarsest level's eigenvector. */
  double EnergyTolerance = 1e-3;
  /** Partition of the per-vertex and per-edge loops; SerialFor when empty. */
  ParallelFor For;
};

/**
 * The parameters of Sec. 5's frame with their defaults, written once: vtkCurvatureFrame,
 * the command line and the ParaView XML map onto them.
 */
struct CurvatureFrameOptions
{
  enum class Estimator
  {
    NormalCovariance, ///< the paper's Sec. 5 estimator, after Garland-Heckbert 97
    CurvatureTensor   ///< Rusinkiewicz 2004 per-face tensor, more accurate, gives values
  };
  Estimator Method = Estimator::CurvatureTensor;
  /** Weight the face normals (NormalCovariance) by face area. Default on. */
  bool AreaWeighted = true;
  /** NormalCovariance: faces within this many vertex rings (1 or 2). Default 1. */
  int NeighborhoodRings = 1;
  /** Sec. 5: Laplacian filtering passes of the line field; 0 keeps the raw estimate. */
  int SmoothingIterations = 3;
  /** Weight of a vertex's own direction against each neighbour's in a smoothing pass. */
  double SmoothingSelfWeight = 1.0;
  /** Sec. 5: mean angle (radians) between a vertex's direction and its neighbours' above
   * which the vertex is a twirl and marked Singular. */
  double TurbulenceThreshold = 0.4;
  /** A point is flat when the normal turns by less than this (radians) across its ring:
   * |k_max| * h for CurvatureTensor (h = mean incident side length), the normals' spread
   * sqrt(lambda_mid / lambda_max) for NormalCovariance. */
  double FlatTolerance = 1e-4;
  /** A point is umbilic when (|k_max| - |k_min|) <= UmbilicTolerance * |k_max|. */
  double UmbilicTolerance = 0.02;
  /** Mark flat and umbilic points Singular (they have no preferred direction). Laplacian
   * smoothing only: the globally optimal field is smooth there and marks its singularities
   * by index. */
  bool MarkFlatAsSingular = true;
  /** How the raw principal directions become the output field. */
  enum class Smoothing
  {
    /** Sec. 5: SmoothingIterations Laplacian passes of the line field, twirls by the
     * TurbulenceThreshold (the paper's method). */
    Laplacian,
    /** The globally optimal 4-direction field of CrossField.h (Knoppel et al. 2013) on the
     * raw tensor, aligned by CrossField.FieldAlignment; Singular marks the corners of the
     * faces whose index (quarter turns, exact integers) is not zero. SmoothingIterations,
     * TurbulenceThreshold and MarkFlatAsSingular are not used. */
    GloballyOptimal
  };
  Smoothing FieldSmoothing = Smoothing::Laplacian;
  /** GloballyOptimal: the cross field's parameters (FieldAlignment, solver); its For is
   * replaced by this struct's For. */
  CrossFieldOptions CrossField;
  /** Partition of per-vertex and per-face loops; SerialFor when empty. */
  ParallelFor For;
};

/** Bits of CurvatureField::Singular. */
enum SingularFlags : std::uint8_t
{
  SingularTwirl = 1,   ///< FieldTurbulence above the threshold (Sec. 5)
  SingularFlat = 2,    ///< flat or umbilic: no preferred direction
  SingularInvalid = 4, ///< isolated, non-finite, or only degenerate faces around it
  SingularIndex = 8,   ///< GloballyOptimal: corner of a face of non-zero index
};

/** Count and first id of one kind of trouble, for warnings that name them. */
struct DiagnosticCount
{
  Id Count = 0;
  Id FirstId = NoId;
  void Add(Id id)
  {
    if (this->Count++ == 0)
    {
      this->FirstId = id;
    }
  }
};

/** GloballyOptimal: what the cross field reports, per SurfaceMesh component and for its
 * solves (CrossField.h's CrossFieldComponent and CrossFieldDiagnostics), for reports. */
struct CrossFieldSummary
{
  bool Computed = false;
  std::string Solver; ///< "multigrid", "jacobi" or "cholesky"
  int SolverIterations = 0;
  double SolverResidual = 0.0;
  bool SolverConverged = true;
  int SolverLevels = 0;
  struct Component
  {
    std::string Mode; ///< "aligned", "smoothest", "isotropic" or "skipped"
    int IndexSum = 0, BoundaryIndexSum = 0, ExpectedIndexSum = 0;
    Id SingularFaces = 0;
    int PowerIterations = 0;
    bool Converged = true;
  };
  std::vector<Component> Components;
};

struct CurvatureField
{
  std::vector<double> MinDirection; ///< 3 per point, unit, tangent
  std::vector<double> MaxDirection; ///< 3 per point, unit, tangent, orthogonal to Min
  std::vector<double> Normals;      ///< 3 per point, unit
  std::vector<double> MinCurvature; ///< signed normal curvature along MinDirection
  std::vector<double> MaxCurvature; ///< signed normal curvature along MaxDirection
  std::vector<double> Turbulence;   ///< mean neighbour angle of MinDirection, [0, pi/2]
  /** Non-zero marks a hub for EdgeWeighting; the bits are SingularFlags. */
  std::vector<std::uint8_t> Singular;

  DiagnosticCount FlatOrUmbilic;   ///< points
  DiagnosticCount Twirls;          ///< points above TurbulenceThreshold
  DiagnosticCount Isolated;        ///< points used by no face
  DiagnosticCount NonFinitePoints; ///< points with NaN or infinite coordinates
  DiagnosticCount DegenerateFaces; ///< faces with < 3 points, zero area or a bad point
  DiagnosticCount InvalidPoints;   ///< points with no usable face (includes the above)

  // GloballyOptimal only (empty or zero with Laplacian smoothing).
  /** Per soup face: the field's index in quarter turns (CrossField::FaceIndex); 0 on faces
   * the half-edge mesh dropped and on invalid components. On a closed valid component the
   * indices sum to 4 chi (Poincare-Hopf). */
  std::vector<int> SingularityIndex;
  DiagnosticCount IndexSingular; ///< points marked SingularIndex
  /** Sum of SingularityIndex over all faces, and of the boundary loops' indices (virtual
   * faces): together 4 sum_components (2 - 2 genus) on valid components. */
  long long IndexSum = 0;
  long long BoundaryIndexSum = 0;
  /** The cross field's diagnostics (CrossFieldDiagnostics::Describe), for warnings. */
  std::vector<std::string> FieldNotes;
  CrossFieldSummary FieldSummary;
  /** Frame (estimate, turbulence, marks) and Smoothing (StageNames), as they ran. */
  StageTimes Times;
};

class SurfaceMesh;

/**
 * Sec. 5: principal curvature frame, smoothed line field, turbulence and twirls.
 * GloballyOptimal solves the cross field on a half-edge mesh of `soup`: pass `mesh` when the
 * caller already has it (BuildSurfaceMesh(soup), e.g. PrepareSurface's Mesh, as the chain
 * does) so that it is not built a second time; without it (or when it does not have the
 * soup's points and faces) the mesh is built here. The result is the same either way.
 */
CurvatureField ComputeCurvatureFrame(
  const PolygonSoup& soup, const CurvatureFrameOptions& options, const SurfaceMesh* mesh = nullptr);

/**
 * Vertex -> face incidence in compressed rows: the faces of point p are
 * Faces[Offsets[p]] .. Faces[Offsets[p+1]-1], ascending. A face listing a point twice
 * appears twice.
 */
struct VertexFaces
{
  std::vector<Id> Offsets;
  std::vector<Id> Faces;
};
VertexFaces BuildVertexFaces(const PolygonSoup& soup);

/** Vertex -> adjacent vertices (polygon sides) in compressed rows, ascending, unique. */
struct VertexNeighbors
{
  std::vector<Id> Offsets;
  std::vector<Id> Neighbors;
};
VertexNeighbors BuildVertexNeighbors(const PolygonSoup& soup);

} // namespace curvaturecycles

#endif
