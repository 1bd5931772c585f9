// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCurvatureCycles
 * @brief   the paper's whole pipeline in one filter: curvature frame, edge weights,
 * fundamental cycles, pairing or merge (paper sections 3 to 5)
 *
 * What vtkCurvatureFrame -> vtkCurvatureEdgeWeights -> vtkFundamentalCycles (once per set)
 * -> vtkCyclePairing compute, in one request on a surface converted and prepared once (the
 * half-edge mesh is built once and shared by the frame, the weights, both cycle sets and the
 * pairing; no round trip of the frame and the weights through VTK arrays). The outputs are
 * those of the separate filters with the same parameters, array for array.
 *
 * Defaults are the recommended run, the core's PipelineOptions: cycles along the minimum
 * principal curvature directions (Sec. 5) merged with those along the maximum directions
 * into one basis of complementary pairs (Sec. 4.2). The other defaults are the separate
 * filters' (the core option structs). Weighting NO_FIELD uses the input's EdgeWeights cell
 * array when it has one, else edge lengths; SecondSet SHORTEST_PATHS merges with the cycles
 * of the Euclidean shortest-path tree instead of the other field; SecondSet NO_SECOND_SET
 * with Pair pairs the single set (Sec. 4.1).
 *
 * Output port 0: the final cycles (vtkCyclePairing's output: cell data SourceSet,
 * SourceCycleId, PairId, PairedCycleId, field data IntersectionMatrix and the merge flags;
 * without a second set and without Pair, vtkFundamentalCycles' cycles). Output port 1: the
 * tree-cotree decomposition of the first set (vtkFundamentalCycles' port 1).
 *
 * Bad input is refused as the separate filters refuse it (no polygons, no usable face, no
 * valid component: an error and a failed request); skipped components and repairs give the
 * same errors and warnings. SecondSet OTHER_FIELD needs a Weighting field. A NaN in a
 * floating-point parameter (which vtkSetClampMacro lets through) fails the request with an
 * error that names it.
 *
 * @sa vtkCurvatureFrame vtkCurvatureEdgeWeights vtkFundamentalCycles vtkCyclePairing
 */
#ifndef vtkCurvatureCycles_h
#define vtkCurvatureCycles_h

#include "CurvatureCyclesFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class CURVATURECYCLESFILTERS_EXPORT vtkCurvatureCycles : public vtkPolyDataAlgorithm
{
public:
  static vtkCurvatureCycles* New();
  vtkTypeMacro(vtkCurvatureCycles, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Weightings
  {
    NO_FIELD = 0,
    MINIMUM_CURVATURE = 1,
    MAXIMUM_CURVATURE = 2,
    NEARER_ANGLE = 3
  };
  enum SecondSets
  {
    NO_SECOND_SET = 0,
    OTHER_FIELD = 1,
    SHORTEST_PATHS = 2
  };

  ///@{
  /**
   * The line field whose alignment weights the edges (Sec. 5): the minimum (default) or
   * maximum principal curvature directions, the nearer of the two (NEARER_ANGLE, the
   * curvature-aware metric of vtkCurvatureEdgeWeights' Nearer: with BasisMethod COMBINED the
   * recommended curvature-aware cycles, the command line's --curvature; no second set), or
   * none (the input's EdgeWeights cell array if any, else edge lengths).
   */
  vtkSetClampMacro(Weighting, int, NO_FIELD, NEARER_ANGLE);
  vtkGetMacro(Weighting, int);
  void SetWeightingToNoField() { this->SetWeighting(NO_FIELD); }
  void SetWeightingToMinimumCurvature() { this->SetWeighting(MINIMUM_CURVATURE); }
  void SetWeightingToMaximumCurvature() { this->SetWeighting(MAXIMUM_CURVATURE); }
  void SetWeightingToNearerAngle() { this->SetWeighting(NEARER_ANGLE); }
  ///@}

  enum BasisMethods
  {
    TREE_COTREE = 0,
    SHORTEST = 1,
    COMBINED = 2
  };
  ///@{
  /**
   * Which basis each set is (vtkFundamentalCycles' BasisMethod): the paper's best cycles of
   * one spanning tree (TREE_COTREE, default), or the shortest homology basis in the metric
   * of the weights (SHORTEST). COMBINED (Weighting NEARER_ANGLE, no second set only): the
   * greedy over the candidates of the Euclidean, the nearer-metric and the min- and max-line
   * shortest bases, with
   * the guard that keeps it within 1.25x the Euclidean length (CombinedBasis.h; what the
   * command line's --curvature runs; cell data CandidateMetric, field data
   * CurvatureSelection). ShortestBasisTolerance: 0 exact, eps > 0 a total at most (1 + 2 eps)
   * x the optimum (field data BasisOptimal, BasisBound).
   */
  vtkSetClampMacro(BasisMethod, int, TREE_COTREE, COMBINED);
  vtkGetMacro(BasisMethod, int);
  void SetBasisMethodToTreeCotree() { this->SetBasisMethod(TREE_COTREE); }
  void SetBasisMethodToShortest() { this->SetBasisMethod(SHORTEST); }
  void SetBasisMethodToCombined() { this->SetBasisMethod(COMBINED); }
  vtkSetClampMacro(ShortestBasisTolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ShortestBasisTolerance, double);
  ///@}

  ///@{
  /**
   * BasisMethod COMBINED only (CombinedBasisOptions, issue 12; defaults from there).
   * AngleWeight: strength of the route angle in the greedy's score length x (1 +
   * AngleWeight x route angle / 22.5 deg); 0 ranks by length alone (the Euclidean shortest
   * basis's order), larger values prefer better aligned candidates. Default 8.
   * MaxLengthRatio: the guard's bound over the Euclidean shortest basis's total length (and
   * the longest candidate searched, as a multiple of each basis's longest cycle), >= 1:
   * a set longer than this is never returned. Default 1.25 (issue 12's 1.25x).
   * RootsPerCycle: roots of the candidate searches, this many vertices evenly spaced along
   * every cycle of both bases; more roots find more candidates for more searches. Default 16.
   */
  vtkSetClampMacro(AngleWeight, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(AngleWeight, double);
  vtkSetClampMacro(MaxLengthRatio, double, 1.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaxLengthRatio, double);
  vtkSetClampMacro(RootsPerCycle, int, 1, VTK_INT_MAX);
  vtkGetMacro(RootsPerCycle, int);
  ///@}

  ///@{
  /**
   * A second cycle set merged with the first into one basis (Sec. 4.2): the other field's
   * (default: the paper's min + max merge), the Euclidean shortest-path tree's, or none.
   */
  vtkSetClampMacro(SecondSet, int, NO_SECOND_SET, SHORTEST_PATHS);
  vtkGetMacro(SecondSet, int);
  void SetSecondSetToNone() { this->SetSecondSet(NO_SECOND_SET); }
  void SetSecondSetToOtherField() { this->SetSecondSet(OTHER_FIELD); }
  void SetSecondSetToShortestPaths() { this->SetSecondSet(SHORTEST_PATHS); }
  ///@}

  ///@{
  /** Without a second set: pair the cycles of the single set (Sec. 4.1). Default on. */
  vtkSetMacro(Pair, bool);
  vtkGetMacro(Pair, bool);
  vtkBooleanMacro(Pair, bool);
  ///@}

  enum Estimators
  {
    NORMAL_COVARIANCE = 0,
    CURVATURE_TENSOR = 1
  };
  ///@{
  /** The principal direction estimator of the frame (vtkCurvatureFrame's Estimator, Sec. 5):
   * the paper's normal covariance or the per-face curvature tensor (default, Rusinkiewicz
   * 2004). */
  vtkSetClampMacro(Estimator, int, NORMAL_COVARIANCE, CURVATURE_TENSOR);
  vtkGetMacro(Estimator, int);
  void SetEstimatorToNormalCovariance() { this->SetEstimator(NORMAL_COVARIANCE); }
  void SetEstimatorToCurvatureTensor() { this->SetEstimator(CURVATURE_TENSOR); }
  ///@}

  ///@{
  /** NORMAL_COVARIANCE only (vtkCurvatureFrame's, Sec. 5): weight each face normal by the
   * face area (AreaWeighted, default on), and take the faces within 1 (default, the paper)
   * or 2 vertex rings (NeighborhoodRings; 2 smooths the estimate on noisy meshes). */
  vtkSetMacro(AreaWeighted, bool);
  vtkGetMacro(AreaWeighted, bool);
  vtkBooleanMacro(AreaWeighted, bool);
  vtkSetClampMacro(NeighborhoodRings, int, 1, 2);
  vtkGetMacro(NeighborhoodRings, int);
  ///@}

  enum FieldSmoothings
  {
    LAPLACIAN = 0,
    GLOBALLY_OPTIMAL = 1
  };
  ///@{
  /** How the raw directions become the field (vtkCurvatureFrame's FieldSmoothing): the
   * paper's Laplacian passes (default, Sec. 5) or the globally optimal cross field (Knoppel
   * et al. 2013; the corners of its faces of non-zero index are the hubs). Under MPI this
   * filter gathers the surface onto rank 0 first, so both work there. */
  vtkSetClampMacro(FieldSmoothing, int, LAPLACIAN, GLOBALLY_OPTIMAL);
  vtkGetMacro(FieldSmoothing, int);
  void SetFieldSmoothingToLaplacian() { this->SetFieldSmoothing(LAPLACIAN); }
  void SetFieldSmoothingToGloballyOptimal() { this->SetFieldSmoothing(GLOBALLY_OPTIMAL); }
  ///@}

  ///@{
  /** GloballyOptimal: fidelity to the curvature tensor against smoothness, in [0, 1]
   * (vtkCurvatureFrame's FieldAlignment). */
  vtkSetClampMacro(FieldAlignment, double, 0.0, 1.0);
  vtkGetMacro(FieldAlignment, double);
  ///@}

  ///@{
  /** Laplacian: passes of line-field smoothing of the frame (vtkCurvatureFrame's, Sec. 5);
   * GloballyOptimal does not use it. */
  vtkSetClampMacro(SmoothingIterations, int, 0, VTK_INT_MAX);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

  ///@{
  /** Laplacian: FieldTurbulence (radians) above which a point is a twirl, marked Singular
   * and made a hub of the tree by the MINIMUM_CURVATURE and MAXIMUM_CURVATURE weights
   * (vtkCurvatureFrame's, Sec. 5); lower values make more hubs. Default 0.4 (about 23
   * degrees). NEARER_ANGLE has no hubs and GloballyOptimal marks its singularities by index:
   * neither uses it. */
  vtkSetClampMacro(TurbulenceThreshold, double, 0.0, 1.5707963267948966);
  vtkGetMacro(TurbulenceThreshold, double);
  ///@}

  ///@{
  /** The spanning tree of the first set (vtkFundamentalCycles::TreeTypes, Sec. 3.2). */
  vtkSetClampMacro(TreeType, int, 0, 2);
  vtkGetMacro(TreeType, int);
  ///@}

  ///@{
  /** Tighten the cycles without changing their class (vtkFundamentalCycles', Sec. 3.3). */
  vtkSetMacro(Tighten, bool);
  vtkGetMacro(Tighten, bool);
  vtkBooleanMacro(Tighten, bool);
  ///@}

  ///@{
  /** Root of the spanning tree of the component holding this point (-1: lowest ids). */
  vtkSetMacro(RootPointId, vtkIdType);
  vtkGetMacro(RootPointId, vtkIdType);
  ///@}

  ///@{
  /** Repairs, as vtkFundamentalCycles': glue points closer than MergeTolerance (a
   * fraction of the bounding box diagonal), split non-manifold points. */
  vtkSetMacro(MergeDuplicatePoints, bool);
  vtkGetMacro(MergeDuplicatePoints, bool);
  vtkBooleanMacro(MergeDuplicatePoints, bool);
  vtkSetClampMacro(MergeTolerance, double, 0.0, 1.0);
  vtkGetMacro(MergeTolerance, double);
  vtkSetMacro(SplitNonManifold, bool);
  vtkGetMacro(SplitNonManifold, bool);
  vtkBooleanMacro(SplitNonManifold, bool);
  ///@}

  ///@{
  /** When the merge's minimum matching is no complete basis, search for the lightest one
   * that is (vtkCyclePairing's SearchVerifiedChoice). */
  vtkSetMacro(SearchVerifiedChoice, bool);
  vtkGetMacro(SearchVerifiedChoice, bool);
  vtkBooleanMacro(SearchVerifiedChoice, bool);
  ///@}

protected:
  vtkCurvatureCycles();
  ~vtkCurvatureCycles() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkCurvatureCycles(const vtkCurvatureCycles&) = delete;
  void operator=(const vtkCurvatureCycles&) = delete;

  // Defaults: the constructor copies them from the core's PipelineOptions, CurvatureFrame-,
  // CrossField-, FundamentalCycle-, CycleBasis-, ShortestBasis-, CombinedBasis-, Prepare- and
  // CycleMergeOptions, where they are written once (the ones vtkFundamentalCycles has too
  // through its setters, hence the zero initialisers).
  int Weighting{};
  int SecondSet{};
  int BasisMethod{};
  double ShortestBasisTolerance{};
  double AngleWeight{};
  double MaxLengthRatio{};
  int RootsPerCycle{};
  bool Pair{};
  int Estimator{};
  bool AreaWeighted{};
  int NeighborhoodRings{};
  int FieldSmoothing{};
  double FieldAlignment{};
  int SmoothingIterations{};
  double TurbulenceThreshold{};
  int TreeType{};
  bool Tighten{};
  vtkIdType RootPointId{};
  bool MergeDuplicatePoints{};
  double MergeTolerance{};
  bool SplitNonManifold{};
  bool SearchVerifiedChoice{};
};

#endif
