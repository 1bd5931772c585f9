// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvatureFrame
 * @brief   principal curvature line fields, smoothed, with twirls marked (paper section 5)
 *
 * Input: a vtkPolyData with polygons of any size (triangle strips are used as triangles,
 * verts and lines ignored). Output: the input with the point data
 * - `MinCurvatureDirection`, `MaxCurvatureDirection`: unit, tangent, mutually orthogonal
 *   3-vectors; "minimum" is the principal direction of smaller |curvature|, so the choice
 *   does not depend on the orientation of the faces;
 * - `Normals` (also set as the active normals): unit vertex normals;
 * - `MinCurvature`, `MaxCurvature`: signed normal curvatures along the two directions,
 *   from the per-face curvature tensor (1/r on a sphere with outward normals);
 * - `FieldTurbulence`: mean angle (radians, [0, pi/2]) between a point's minimum line and
 *   its neighbours' (Sec. 5 "vector field distortion with respect to adjacent vertices");
 * - `Singular` (unsigned char 0/1): 1 where FieldTurbulence exceeds TurbulenceThreshold
 *   (twirls), at flat or umbilic points (no preferred direction, if MarkFlatAsSingular)
 *   and at points with no usable face; vtkCurvatureEdgeWeights turns them into hubs;
 * - `SingularKind` (unsigned char): why, as bits 1 twirl, 2 flat/umbilic, 4 invalid,
 *   8 corner of a polygon of non-zero index (GloballyOptimal);
 * - cell data `SingularityIndex` (int, GloballyOptimal only): see below.
 *
 * Estimator:
 * - NormalCovariance (the paper, after Garland-Heckbert 97): Q = sum over incident faces
 *   of N N^T (AreaWeighted: times the face area). Its eigenvector of least eigenvalue is
 *   the direction in which the normals vary least, the minimum curvature direction (on a
 *   cylinder the axis, where Q is singular); the middle one, of largest variation across
 *   the tangent plane, the maximum direction; the largest is the normal.
 * - CurvatureTensor (default; Rusinkiewicz 2004): a least-squares second fundamental
 *   form per face from the vertex normals, rotated into each vertex frame and averaged.
 *   On the torus R=2, r=0.7 with 20k faces its median minimum-direction error is under
 *   0.1 degree, against about 5 for NormalCovariance (Testing/Benchmarks/README.md).
 * Field smoothing:
 * - Laplacian (default, the paper's Sec. 5): SmoothingIterations passes of sign-invariant
 *   Laplacian smoothing of the line field, in the tangent plane, with the maximum direction
 *   rebuilt orthogonal after every pass; twirls by TurbulenceThreshold.
 * - GloballyOptimal: the 4-direction field that minimises one quadratic energy over each
 *   component (Knoppel, Crane, Pinkall, Schroder, "Globally Optimal Direction Fields", 2013):
 *   smoothness (connection Laplacian) against alignment with the raw tensor's direction
 *   weighted by anisotropy, balanced by FieldAlignment. Its singularities are counted, not
 *   guessed: the cell data `SingularityIndex` (int) holds each polygon's index in quarter
 *   turns, exact integers whose sum over a closed component is 4 x its Euler characteristic
 *   (Poincare-Hopf), and `Singular` marks the corners of the polygons of non-zero index
 *   (SingularKind bit 8) and the invalid points, so the hubs of vtkCurvatureEdgeWeights are
 *   the field's singular points. A component without anisotropy anywhere (a sphere, a
 *   plane) gets the smoothest field, a warning, and every point marked flat (bit 2), so
 *   that its direction weights are all hubs. MinCurvature / MaxCurvature are the raw
 *   tensor's normal curvatures along the field's directions. SmoothingIterations,
 *   TurbulenceThreshold and MarkFlatAsSingular are not used. Not available on distributed
 *   pieces (the solve is global): under MPI the request fails. Cost: one multigrid-
 *   preconditioned sparse solve, about 0.3 s of CPU per 100k faces (genus4 and the
 *   486k-face bracket of Testing/Benchmarks/README.md, "Cross field").
 *
 * Sharp features, boundaries and flat regions give finite, tangent frames. Bad input
 * (isolated points, non-finite coordinates, degenerate faces) raises one warning with the
 * counts and first ids; those points get the normal (0,0,1) and frame (1,0,0), (0,1,0).
 *
 * Cost: O(n) for n corners; per-point loops run with vtkSMPTools.
 *
 * Under MPI (more than one process in the global vtkMultiProcessController, e.g.
 * `mpiexec -np 2 pvbatch`), each rank computes on its own piece: it first fetches
 * GetRequiredGhostLevels() rings of faces from the other ranks (points matched by point
 * global ids if the pieces have them, else by identical coordinates), so that the values at
 * every point of the piece's faces equal a serial run's (to rounding; bit-identical when the
 * pieces carry point and cell global ids that follow the serial numbering). The output is
 * the input piece as it came, with the arrays above: the fetched rings are not part of it
 * (ghost cells the input already had stay, marked as they were; their values at the outer
 * rings are not guaranteed). Every rank must execute the filter (collective).
 * @sa vtkCurvatureEdgeWeights vtkFundamentalCycles vtkCurvatures
 */
#ifndef vtkCurvatureFrame_h
#define vtkCurvatureFrame_h

#include "CurvatureCyclesFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class CURVATURECYCLESFILTERS_EXPORT vtkCurvatureFrame : public vtkPolyDataAlgorithm
{
public:
  static vtkCurvatureFrame* New();
  vtkTypeMacro(vtkCurvatureFrame, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Estimators
  {
    NORMAL_COVARIANCE = 0,
    CURVATURE_TENSOR = 1
  };

  ///@{
  /** Principal direction estimator (see the class description). Default CurvatureTensor. */
  vtkSetClampMacro(Estimator, int, NORMAL_COVARIANCE, CURVATURE_TENSOR);
  vtkGetMacro(Estimator, int);
  void SetEstimatorToNormalCovariance() { this->SetEstimator(NORMAL_COVARIANCE); }
  void SetEstimatorToCurvatureTensor() { this->SetEstimator(CURVATURE_TENSOR); }
  const char* GetEstimatorAsString();
  ///@}

  ///@{
  /** NormalCovariance: weight each face normal by the face area. Default on. */
  vtkSetMacro(AreaWeighted, bool);
  vtkGetMacro(AreaWeighted, bool);
  vtkBooleanMacro(AreaWeighted, bool);
  ///@}

  ///@{
  /** NormalCovariance: faces within 1 or 2 vertex rings enter Q. Default 1 (the paper). */
  vtkSetClampMacro(NeighborhoodRings, int, 1, 2);
  vtkGetMacro(NeighborhoodRings, int);
  ///@}

  enum FieldSmoothings
  {
    LAPLACIAN = 0,
    GLOBALLY_OPTIMAL = 1
  };

  ///@{
  /** How the raw directions become the field: Laplacian (default, the paper's Sec. 5
   * passes) or GloballyOptimal (Knoppel et al. 2013 cross field, singularities by index). */
  vtkSetClampMacro(FieldSmoothing, int, LAPLACIAN, GLOBALLY_OPTIMAL);
  vtkGetMacro(FieldSmoothing, int);
  void SetFieldSmoothingToLaplacian() { this->SetFieldSmoothing(LAPLACIAN); }
  void SetFieldSmoothingToGloballyOptimal() { this->SetFieldSmoothing(GLOBALLY_OPTIMAL); }
  const char* GetFieldSmoothingAsString();
  ///@}

  ///@{
  /** GloballyOptimal: fidelity to the curvature tensor against smoothness, in [0, 1]. 0 is
   * the smoothest field (curvature only turns it as a whole), 1 the tensor's own direction
   * wherever it is anisotropic. Default 0.3 (CrossFieldOptions, chosen on the tuning meshes
   * of Testing/Meshes). */
  vtkSetClampMacro(FieldAlignment, double, 0.0, 1.0);
  vtkGetMacro(FieldAlignment, double);
  ///@}

  ///@{
  /** Sec. 5 Laplacian smoothing passes of the line field; 0 keeps the raw estimate.
   * Default 3. */
  vtkSetClampMacro(SmoothingIterations, int, 0, VTK_INT_MAX);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

  ///@{
  /** Weight of a point's own direction against each neighbour's in a pass. Default 1. */
  vtkSetClampMacro(SmoothingSelfWeight, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SmoothingSelfWeight, double);
  ///@}

  ///@{
  /** FieldTurbulence (radians) above which a point is a twirl and Singular. Default 0.4
   * (about 23 degrees). */
  vtkSetClampMacro(TurbulenceThreshold, double, 0.0, 1.5707963267948966);
  vtkGetMacro(TurbulenceThreshold, double);
  ///@}

  ///@{
  /** A point is flat when its normal turns by less than this (radians) across its ring.
   * Default 1e-4. */
  vtkSetClampMacro(FlatTolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(FlatTolerance, double);
  ///@}

  ///@{
  /** A point is umbilic when (|k_max| - |k_min|) <= UmbilicTolerance |k_max|. Default 0.02. */
  vtkSetClampMacro(UmbilicTolerance, double, 0.0, 1.0);
  vtkGetMacro(UmbilicTolerance, double);
  ///@}

  ///@{
  /** Mark flat and umbilic points Singular, so they become hubs. Default on. */
  vtkSetMacro(MarkFlatAsSingular, bool);
  vtkGetMacro(MarkFlatAsSingular, bool);
  vtkBooleanMacro(MarkFlatAsSingular, bool);
  ///@}

  /**
   * Rings of faces around a piece that make its values equal the serial ones under MPI:
   * max(2, NeighborhoodRings) + SmoothingIterations + 1.
   */
  int GetRequiredGhostLevels();

protected:
  vtkCurvatureFrame();
  ~vtkCurvatureFrame() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /** The MPI path: the piece plus its ghost rings (collective). */
  int ComputeOnPiece(vtkPolyData* input, vtkPolyData* output);

private:
  vtkCurvatureFrame(const vtkCurvatureFrame&) = delete;
  void operator=(const vtkCurvatureFrame&) = delete;

  // Defaults: the constructor copies them from curvaturecycles::CurvatureFrameOptions, where
  // they are written once.
  int Estimator;
  bool AreaWeighted;
  int NeighborhoodRings;
  int SmoothingIterations;
  double SmoothingSelfWeight;
  double TurbulenceThreshold;
  double FlatTolerance;
  double UmbilicTolerance;
  bool MarkFlatAsSingular;
  int FieldSmoothing;
  double FieldAlignment;
};

#endif
