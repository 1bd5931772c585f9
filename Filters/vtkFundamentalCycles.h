// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFundamentalCycles
 * @brief   compute the 2g non-trivial cycles of a surface, guided by edge weights
 *
 * Implements Sec. 3 of Diaz-Gutierrez, Eppstein and Gopi, "Curvature Aware Fundamental
 * Cycles": a spanning tree T of the mesh (minimum spanning tree on the edge weights,
 * breadth-first, or shortest-path), the cograph (dual graph minus the duals of T) and its
 * bridges, the length of every candidate cycle by lowest common ancestors in T, and the
 * greedy choice of the 2g shortest independent cycles. Cycles are then tightened (a walk
 * through two edges of a triangle takes the third; optionally shorter arcs around
 * vertices) without changing their homotopy class.
 *
 * Input: a vtkPolyData with polygons of any size (strips are triangulated, verts and lines
 * ignored), prepared by the core's PrepareSurface (the optional repairs below, orientation,
 * virtual faces). Boundary loops are closed by virtual faces, so bounded surfaces need no
 * preprocessing; faces oriented inconsistently are reoriented internally. Each connected
 * component is processed on its own: a component of genus g gives 2g cycles, a sphere
 * none. Non-manifold, non-orientable or non-finite components are reported with
 * vtkErrorMacro and skipped; the other components are still processed.
 *
 * Edge weights (the contract filled by vtkCurvatureEdgeWeights): a cell-data array,
 * by default named "EdgeWeights" and selectable with SetInputArrayToProcess(0, ...), with
 * one component per polygon side: component i of a polygon weights the edge from the
 * polygon's point i to point i+1 (the last component its closing edge). An edge used by
 * two polygons takes the average of its two values. Lower weight = preferred by the
 * minimum spanning tree. Without that array WeightMode decides (Uniform or EdgeLength).
 *
 * Output port 0: one closed vtkPolyLine per cycle (first point repeated at the end); point
 * data vtkOriginalPointIds (input point ids) plus the input point data; cell data CycleId,
 * Component, EdgeCount, Length (Euclidean), GeneratorEdge (2 input point ids of the
 * leftover edge; -1 -1 for boundary loops) and BoundaryLoop (0/1). Field data per
 * component: Genus, BoundaryLoops, EulerCharacteristic, GeneratorCount (2 - chi - b, the
 * rank of H1 of the capped surface, also for non-orientable components), ComponentValid;
 * the strings SelectionMethod and TreeType; and what was repaired: Repairs (one sentence
 * each), MergedPoints, SplitPoints, DroppedFaces, FlippedFaces, and when points were merged
 * the MergeTolerance used (double); when SplitNonManifold made copies, the point data
 * MeshPointIds (the copies' ids in the repaired mesh). vtkCyclePairing reads those to
 * repair its surface the same way, so the cycles of a repaired mesh can be paired.
 *
 * Output port 1: the tree-cotree decomposition, one line per mesh edge (points with
 * vtkOriginalPointIds), with cell data EdgeRole (0 tree, 1 cotree, 2 generator, 3 dangling
 * bridge, 4 internal bridge, 5 ignored) and CandidateLength, for pictures like the paper's
 * Fig. 2 and 4.
 *
 * Cost: O(n log n) for n faces with the default matroid selection (the paper's repeated
 * bridge removal, O(gn), is kept as SelectionMethod RepeatedBridges).
 *
 * BasisMethod Shortest (beyond the paper, issue 11) replaces the cycles of one tree by the
 * shortest homology basis of each component (Erickson and Whittlesey's greedy,
 * Filters/Core/ShortestBasis.h) in the filter's metric: length * (WeightedLengthEpsilon +
 * weight) with the edge-weight array (vtkCurvatureEdgeWeights -> this filter gives the
 * shortest basis under a curvature metric), else Euclidean length (WeightMode Uniform: one
 * per edge). It is exact with ShortestBasisTolerance 0, else within a certified ratio. The
 * outputs gain the field data BasisOptimal (1 proven optimal, 0 certified within the bound)
 * and BasisBound (the proved ratio total / optimum); port 1 then shows the shortest-path
 * tree every search shares (Tree), its greedy loops' edges (Generator) and the rest
 * (Cotree), with CandidateLength each loop's length in the metric. TreeType, WeightMode
 * (with an array), WeightTolerance, LengthMeasure, SelectionMethod and RootPointId are
 * options of the tree-cotree method only. With either method the cycles carry WeightedLength
 * (their length in that metric) and the field data BasisMethod names the method.
 *
 * @sa vtkCurvatureFrame vtkCurvatureEdgeWeights vtkCyclePairing vtkOFFReader
 */
#ifndef vtkFundamentalCycles_h
#define vtkFundamentalCycles_h

#include "CurvatureCyclesFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class CURVATURECYCLESFILTERS_EXPORT vtkFundamentalCycles : public vtkPolyDataAlgorithm
{
public:
  static vtkFundamentalCycles* New();
  vtkTypeMacro(vtkFundamentalCycles, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum TreeTypes
  {
    MINIMUM_SPANNING_TREE = 0,
    BREADTH_FIRST_TREE = 1,
    SHORTEST_PATH_TREE = 2
  };
  enum WeightModes
  {
    UNIFORM_WEIGHTS = 0,
    EDGE_LENGTH_WEIGHTS = 1
  };
  enum LengthMeasures
  {
    HOP_LENGTH = 0,
    GEOMETRIC_LENGTH = 1,
    WEIGHTED_LENGTH = 2
  };
  enum SelectionMethods
  {
    MATROID_SELECTION = 0,
    REPEATED_BRIDGES_SELECTION = 1
  };
  enum BasisMethods
  {
    TREE_COTREE_BASIS = 0,
    SHORTEST_BASIS = 1
  };
  enum EdgeRoles
  {
    TREE_EDGE = 0,
    COTREE_EDGE = 1,
    GENERATOR_EDGE = 2,
    DANGLING_BRIDGE = 3,
    INTERNAL_BRIDGE = 4,
    IGNORED_EDGE = 5
  };

  ///@{
  /**
   * Which basis: TreeCotree (default), the paper's best 2g cycles of one spanning tree
   * (Sec. 3), or Shortest, the shortest homology basis of each component in the filter's
   * metric (see the class documentation; Testing/Benchmarks/README.md compares their
   * lengths with the optimum and their times).
   */
  vtkSetClampMacro(BasisMethod, int, TREE_COTREE_BASIS, SHORTEST_BASIS);
  vtkGetMacro(BasisMethod, int);
  void SetBasisMethodToTreeCotree() { this->SetBasisMethod(TREE_COTREE_BASIS); }
  void SetBasisMethodToShortest() { this->SetBasisMethod(SHORTEST_BASIS); }
  ///@}

  ///@{
  /**
   * With BasisMethod Shortest: 0 = exact (BasisOptimal 1), eps > 0 = roots on a net of the
   * root set, for speed, with a total at most (1 + 2 eps) x the optimum (BasisBound reports
   * the tighter ratio proved). Default 0.05 (ShortestBasisOptions, chosen by measurement:
   * within 0.5% of the optimum on the tuning shapes of Testing/Meshes).
   */
  vtkSetClampMacro(ShortestBasisTolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ShortestBasisTolerance, double);
  ///@}

  ///@{
  /**
   * The spanning tree T (Sec. 3.2): the paper's minimum spanning tree on the edge weights
   * (default), breadth-first from the root (paper Fig. 1), or shortest paths from the root
   * (the greedy basis of Erickson and Whittlesey): by Euclidean length without an edge
   * weight array, else by edge costs length * (WeightedLengthEpsilon + weight). With
   * curvature weights the shortest-path tree gives short cycles in the right classes, but
   * they follow the field less closely edge by edge than the minimum spanning tree's (see
   * WeightTolerance and Testing/Benchmarks/README.md, "Cycle alignment").
   */
  vtkSetClampMacro(TreeType, int, MINIMUM_SPANNING_TREE, SHORTEST_PATH_TREE);
  vtkGetMacro(TreeType, int);
  void SetTreeTypeToMinimumSpanningTree() { this->SetTreeType(MINIMUM_SPANNING_TREE); }
  void SetTreeTypeToBreadthFirst() { this->SetTreeType(BREADTH_FIRST_TREE); }
  void SetTreeTypeToShortestPath() { this->SetTreeType(SHORTEST_PATH_TREE); }
  ///@}

  ///@{
  /**
   * Edge weights used by the minimum spanning tree when the input has no edge-weight
   * array: Uniform (ties broken by edge id) or EdgeLength (default: short edges first).
   */
  vtkSetClampMacro(WeightMode, int, UNIFORM_WEIGHTS, EDGE_LENGTH_WEIGHTS);
  vtkGetMacro(WeightMode, int);
  void SetWeightModeToUniform() { this->SetWeightMode(UNIFORM_WEIGHTS); }
  void SetWeightModeToEdgeLength() { this->SetWeightMode(EDGE_LENGTH_WEIGHTS); }
  ///@}

  ///@{
  /**
   * How candidate cycles are measured before selection (Sec. 3.3): number of edges
   * (Hops, the paper's default), Euclidean length along T (Geometric, default here), or
   * Weighted: the sum over the cycle's edges of length * (WeightedLengthEpsilon + edge
   * weight), still O(1) per candidate by LCA, so that the selection prefers cycles along the
   * guiding field. Weighted uses the weights of the minimum spanning tree (the EdgeWeights
   * array or WeightMode); with Uniform weights or another tree it ranks like Geometric.
   */
  vtkSetClampMacro(LengthMeasure, int, HOP_LENGTH, WEIGHTED_LENGTH);
  vtkGetMacro(LengthMeasure, int);
  void SetLengthMeasureToHops() { this->SetLengthMeasure(HOP_LENGTH); }
  void SetLengthMeasureToGeometric() { this->SetLengthMeasure(GEOMETRIC_LENGTH); }
  void SetLengthMeasureToWeighted() { this->SetLengthMeasure(WEIGHTED_LENGTH); }
  ///@}

  ///@{
  /**
   * The epsilon of LengthMeasure Weighted, in the units of the edge weights (radians for
   * vtkCurvatureEdgeWeights' angles in [0, pi/2]): an edge costs length * (epsilon +
   * weight), so perfectly aligned edges still count their length. Default 0.1.
   */
  vtkSetClampMacro(WeightedLengthEpsilon, double, 1e-12, VTK_DOUBLE_MAX);
  vtkGetMacro(WeightedLengthEpsilon, double);
  ///@}

  ///@{
  /**
   * Weight classes of the minimum spanning tree, as a fraction of the range of the edge
   * weights (0 = exact weights). Weights that round to the same multiple of WeightTolerance
   * * (max - min) count as equal, and such ties go to the edge nearest the root (in hops),
   * so inside each class the tree grows out from the root like a breadth-first tree. The
   * tree keeps the alignment of the minimum spanning tree but joins its aligned arcs near
   * the root instead of wherever a connector happens to be lightest, so no tree path winds
   * around a handle: on a torus with min-curvature weights the cycles are a parallel and a
   * meridian instead of a parallel and a spiral. A heuristic: default 0.0625, the smallest
   * value of the sweep in Testing/Benchmarks/README.md ("Cycle alignment") that gets both
   * sets of the analytic torus right; a jittered grid torus can still spiral (merging with
   * vtkCyclePairing is the dependable remedy). 1 or more gives one class, a
   * breadth-first-like tree.
   */
  vtkSetClampMacro(WeightTolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(WeightTolerance, double);
  ///@}

  ///@{
  /**
   * How the 2g generators are chosen (Sec. 3.4): Matroid (default, O(n log n): complement
   * of a maximum spanning tree of the cograph) or RepeatedBridges (the paper's O(gn)
   * greedy). Both give identical cycles; the second is kept as a reference.
   */
  vtkSetClampMacro(SelectionMethod, int, MATROID_SELECTION, REPEATED_BRIDGES_SELECTION);
  vtkGetMacro(SelectionMethod, int);
  void SetSelectionMethodToMatroid() { this->SetSelectionMethod(MATROID_SELECTION); }
  void SetSelectionMethodToRepeatedBridges()
  {
    this->SetSelectionMethod(REPEATED_BRIDGES_SELECTION);
  }
  ///@}

  ///@{
  /** Tighten cycles by replacing two edges of a triangle with the third. Default on. */
  vtkSetMacro(Tighten, bool);
  vtkGetMacro(Tighten, bool);
  vtkBooleanMacro(Tighten, bool);
  ///@}

  ///@{
  /**
   * With Tighten, also replace a path u-v-w by a shorter arc of the ring of neighbours of
   * v (the paper's "wider search"; homotopy preserving). Default on.
   */
  vtkSetMacro(WiderTightening, bool);
  vtkGetMacro(WiderTightening, bool);
  vtkBooleanMacro(WiderTightening, bool);
  ///@}

  ///@{
  /**
   * Also output b-1 boundary loops of each component with b boundary loops, so that the
   * cycles span the first homology of the bounded surface (rank 2g + b - 1). Default off:
   * boundary loops are not generators of the capped surface.
   */
  vtkSetMacro(BoundaryGenerators, bool);
  vtkGetMacro(BoundaryGenerators, bool);
  vtkBooleanMacro(BoundaryGenerators, bool);
  ///@}

  ///@{
  /**
   * Root of the spanning tree of the component that contains this point id. Default -1:
   * every component is rooted at its lowest point id (deterministic).
   */
  vtkSetMacro(RootPointId, vtkIdType);
  vtkGetMacro(RootPointId, vtkIdType);
  ///@}

  ///@{
  /**
   * Repair: glue points closer than MergeTolerance before anything else (an unmerged seam
   * makes a closed surface look bounded; such seams are reported with a warning when this
   * is off). vtkOriginalPointIds then name one representative point per group. Default off.
   */
  vtkSetMacro(MergeDuplicatePoints, bool);
  vtkGetMacro(MergeDuplicatePoints, bool);
  vtkBooleanMacro(MergeDuplicatePoints, bool);
  ///@}

  ///@{
  /**
   * Distance below which MergeDuplicatePoints glues points, as a fraction of the bounding
   * box diagonal (like vtkCleanPolyData's Tolerance). Default 1e-9: points equal up to
   * rounding, as on the seams of parametric surfaces; 0 glues identical points only. The
   * same tolerance finds the seams reported when merging is off.
   */
  vtkSetClampMacro(MergeTolerance, double, 0.0, 1.0);
  vtkGetMacro(MergeTolerance, double);
  ///@}

  ///@{
  /**
   * Repair: give every fan of faces around a point its own copy of the point, so that
   * sheets meeting at an edge or touching at a vertex become separate manifold pieces
   * (instead of an invalid component). Copies keep their input id in vtkOriginalPointIds.
   * Default off: it changes the topology the user gave.
   */
  vtkSetMacro(SplitNonManifold, bool);
  vtkGetMacro(SplitNonManifold, bool);
  vtkBooleanMacro(SplitNonManifold, bool);
  ///@}

protected:
  vtkFundamentalCycles();
  ~vtkFundamentalCycles() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkFundamentalCycles(const vtkFundamentalCycles&) = delete;
  void operator=(const vtkFundamentalCycles&) = delete;

  // Defaults: the constructor copies them from the core's option structs
  // (curvaturecycles::FundamentalCycleOptions, CycleBasisOptions, PrepareOptions), where
  // they are written once (the ones vtkCurvatureCycles has too through its setters, hence
  // the zero initialisers).
  int BasisMethod{};
  double ShortestBasisTolerance{};
  int TreeType{};
  int WeightMode{};
  int LengthMeasure{};
  double WeightedLengthEpsilon{};
  double WeightTolerance{};
  int SelectionMethod{};
  bool Tighten{};
  bool WiderTightening{};
  bool BoundaryGenerators{};
  vtkIdType RootPointId{};
  bool MergeDuplicatePoints{};
  double MergeTolerance{};
  bool SplitNonManifold{};
};

#endif
