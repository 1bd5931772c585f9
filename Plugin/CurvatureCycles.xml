<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="CurvatureCycles" class="vtkPVCurvatureCycles" label="Curvature Cycles (all steps)">
      <Documentation
        long_help="The whole pipeline of Curvature Aware Fundamental Cycles in one filter: curvature frame, edge weights, fundamental cycles and the min + max merge (Sec. 3-5), on a surface prepared once."
        short_help="Curvature-aligned fundamental cycles, frame to merged basis, in one filter.">
        What Curvature Frame, Curvature Edge Weights, Fundamental Cycles (once per set) and
        Cycle Pairing compute, in one request on a surface converted and prepared once, with
        the recommended defaults: cycles along the minimum principal curvature directions
        merged with those along the maximum directions into one basis of complementary pairs.
        The outputs equal those of the separate filters with the same parameters. Output port
        Cycles: the final cycles (cell data SourceSet, SourceCycleId, PairId, PairedCycleId;
        field data IntersectionMatrix). Output port Decomposition: the tree-cotree
        decomposition of the first set.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>
          A surface made of polygons (vtkPolyData). Apply Extract Surface first to other data
          sets.
        </Documentation>
      </InputProperty>

      <IntVectorProperty name="Weighting"
                         command="SetWeighting"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="No Field"/>
          <Entry value="1" text="Minimum Curvature"/>
          <Entry value="2" text="Maximum Curvature"/>
          <Entry value="3" text="Nearer Angle"/>
        </EnumerationDomain>
        <Documentation
          long_help="The line field whose alignment weights the edges (Sec. 5): the minimum principal curvature directions (default) or the maximum ones; Nearer Angle weighs each edge by its angle to the nearer of the two (with Basis Method Shortest and Second Set None: the recommended curvature-aware cycles). No Field: the input's EdgeWeights cell array if it has one, else edge lengths.">
          The field that weights the edges (Sec. 5): Minimum Curvature (default), Maximum
          Curvature or Nearer Angle (the nearer of the two); No Field uses the input's
          EdgeWeights array or edge lengths.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SecondSet"
                         command="SetSecondSet"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None"/>
          <Entry value="1" text="Other Field"/>
          <Entry value="2" text="Shortest Paths"/>
        </EnumerationDomain>
        <Documentation
          long_help="A second cycle set merged with the first into one basis (Sec. 4.2): the other curvature field's cycles (default, the paper's min + max merge; needs a Weighting field), the cycles of the Euclidean shortest-path tree (short partners of every class), or None.">
          The set merged with the first (Sec. 4.2): Other Field (default, the paper's min + max
          merge), Shortest Paths (Euclidean shortest-path tree), or None.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="BasisMethod"
                         command="SetBasisMethod"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Tree Cotree"/>
          <Entry value="1" text="Shortest"/>
          <Entry value="2" text="Combined"/>
        </EnumerationDomain>
        <Documentation
          long_help="Which basis each set is: Tree Cotree (default), the paper's best 2g cycles of one spanning tree (Sec. 3); Shortest, the shortest homology basis of each component in the metric of the weights (field data BasisOptimal, BasisBound); or Combined (Weighting Nearer Angle, Second Set None): the greedy over the candidates of the Euclidean and the nearer-metric shortest bases, kept within 1.25x the Euclidean length, what curvature-cycles --curvature runs (cell data CandidateMetric, field data CurvatureSelection).">
          Tree Cotree: the paper's (default). Shortest: the shortest homology basis in the
          metric of the weights. Combined (with Nearer Angle): the command line's --curvature.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="ShortestBasisTolerance"
                            command="SetShortestBasisTolerance"
                            number_of_elements="1"
                            default_values="0.05"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="BasisMethod" value="0" inverse="1"/>
        </Hints>
        <Documentation
          long_help="With Basis Method Shortest or Combined: 0 = exact (BasisOptimal 1); eps &gt; 0 is faster, with a total at most (1 + 2 eps) times the optimum (BasisBound reports the ratio proved).">
          Shortest basis: 0 = exact; eps &gt; 0 is faster with a total at most (1 + 2 eps)
          times the optimum.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="AngleWeight"
                            command="SetAngleWeight"
                            number_of_elements="1"
                            default_values="8">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="BasisMethod" value="2"/>
        </Hints>
        <Documentation
          long_help="Basis Method Combined: the greedy ranks the candidates by length x (1 + Angle Weight x route angle / 22.5 degrees), the route angle being how far a cycle's course is from the nearer principal direction. 0 ranks by length alone (the Euclidean shortest basis's order); larger values prefer better aligned cycles. The guard still keeps the set within Max Length Ratio of the Euclidean shortest basis. Default 8 (chosen on the tuning shapes of issue 12).">
          Combined: how much the route angle counts against length in the ranking (0: length
          alone; larger: better aligned cycles). Default 8.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="MaxLengthRatio"
                            command="SetMaxLengthRatio"
                            number_of_elements="1"
                            default_values="1.25"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="1"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="BasisMethod" value="2"/>
        </Hints>
        <Documentation
          long_help="Basis Method Combined: the guard returns, per component, the best routed of the greedy's set, the nearer-metric shortest basis and the Euclidean shortest basis among those at most this many times the Euclidean basis's total length (the candidates searched are bounded the same way). 1 returns a set no longer than the Euclidean shortest basis. Default 1.25 (issue 12's bound).">
          Combined: the returned set is at most this many times as long as the Euclidean
          shortest basis (1: never longer). Default 1.25.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="RootsPerCycle"
                         command="SetRootsPerCycle"
                         number_of_elements="1"
                         default_values="16"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="BasisMethod" value="2"/>
        </Hints>
        <Documentation
          long_help="Basis Method Combined: the candidate cycles are searched from this many vertices of every cycle of both shortest bases, evenly spaced along it. More roots find more (and better aligned) candidates for proportionally more searches (tuning shapes of issue 12: 8 gave a mean route ratio of 0.81, 16 0.74, 32 0.73 for twice the time).">
          Combined: candidate searches start from this many vertices of every cycle of both
          bases; more find more candidates, for more time. Default 16.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Pair"
                         command="SetPair"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="enabled_state"
                                   property="SecondSet"
                                   value="0"/>
        </Hints>
        <Documentation>
          Without a second set: pair the cycles of the single set (Sec. 4.1), cell data PairId
          and PairedCycleId.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Estimator"
                         command="SetEstimator"
                         number_of_elements="1"
                         default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Normal Covariance"/>
          <Entry value="1" text="Curvature Tensor"/>
        </EnumerationDomain>
        <Documentation
          long_help="Principal direction estimator of the frame, as Curvature Frame's. Normal Covariance (the paper, after Garland and Heckbert): the eigenvectors of the sum of N N^T over the incident faces. Curvature Tensor (default, Rusinkiewicz 2004): a least-squares second fundamental form per face, averaged at each vertex; markedly more accurate on smooth surfaces.">
          Principal direction estimator (as Curvature Frame's): Curvature Tensor (default,
          Rusinkiewicz 2004) or Normal Covariance (the paper's).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="AreaWeighted"
                         command="SetAreaWeighted"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Estimator" value="0"/>
        </Hints>
        <Documentation>
          Normal Covariance: weight each face normal by the face area (as Curvature Frame's).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NeighborhoodRings"
                         command="SetNeighborhoodRings"
                         number_of_elements="1"
                         default_values="1">
        <IntRangeDomain name="range" min="1" max="2"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Estimator" value="0"/>
        </Hints>
        <Documentation>
          Normal Covariance: faces within 1 (the paper) or 2 vertex rings enter the covariance
          (as Curvature Frame's); 2 steadies the directions on noisy meshes.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="FieldSmoothing"
                         command="SetFieldSmoothing"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Laplacian"/>
          <Entry value="1" text="Globally Optimal"/>
        </EnumerationDomain>
        <Documentation
          long_help="How the raw principal directions become the field, as Curvature Frame's Field Smoothing. Laplacian (default, the paper's Sec. 5): Smoothing Iterations passes, twirls by turbulence. Globally Optimal: the cross field of Knoppel, Crane, Pinkall and Schroder (2013), one quadratic energy of smoothness and alignment with the curvature tensor per component; the corners of its polygons of non-zero index (quarter turns) are the hubs of the spanning tree.">
          Laplacian (default, the paper's passes) or Globally Optimal (Knoppel et al. 2013
          cross field; the corners of its singular polygons become the hubs).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="FieldAlignment"
                            command="SetFieldAlignment"
                            number_of_elements="1"
                            default_values="0.3">
        <DoubleRangeDomain name="range" min="0.0" max="1.0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="FieldSmoothing"
                                   value="1"/>
        </Hints>
        <Documentation>
          Globally Optimal: fidelity to the curvature tensor against smoothness, from 0 (the
          smoothest field, turned as a whole) to 1 (the tensor's own directions wherever it is
          anisotropic).
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="SmoothingIterations"
                         command="SetSmoothingIterations"
                         number_of_elements="1"
                         default_values="3">
        <IntRangeDomain name="range" min="0" max="50"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="visibility"
                                   property="FieldSmoothing"
                                   value="0"/>
        </Hints>
        <Documentation>
          Passes of line-field smoothing of the curvature frame (Sec. 5, as Curvature Frame's);
          0 keeps the raw estimate.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="TurbulenceThreshold"
                            command="SetTurbulenceThreshold"
                            number_of_elements="1"
                            default_values="0.4"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.0" max="1.5707963267948966"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="FieldSmoothing" value="0"/>
        </Hints>
        <Documentation
          long_help="Laplacian: a point whose line field turns by more than this mean angle (radians) against its neighbours is a twirl, marked Singular, and the minimum and maximum curvature weights make it a hub of the spanning tree (Sec. 5, as Curvature Frame's). Lower values make more hubs. Nearer Angle has no hubs and Globally Optimal marks its singularities by index: neither uses it.">
          Laplacian: field turbulence (radians) above which a point is a twirl and a hub of
          the tree (Sec. 5). Default 0.4, about 23 degrees.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="TreeType"
                         command="SetTreeType"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Minimum Spanning Tree"/>
          <Entry value="1" text="Breadth First"/>
          <Entry value="2" text="Shortest Path"/>
        </EnumerationDomain>
        <Documentation>
          The spanning tree of the first set (Sec. 3.2), as Fundamental Cycles' Tree Type:
          Minimum Spanning Tree on the weights (the paper, default).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Tighten"
                         command="SetTighten"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          Tighten the cycles without changing their homotopy class (Sec. 3.3).
        </Documentation>
      </IntVectorProperty>

      <IdTypeVectorProperty name="RootPointId"
                            command="SetRootPointId"
                            number_of_elements="1"
                            default_values="-1"
                            panel_visibility="advanced">
        <Documentation>
          Root of the spanning tree of the component that contains this point id. -1
          (default): every component is rooted at its lowest point id.
        </Documentation>
      </IdTypeVectorProperty>

      <IntVectorProperty name="SearchVerifiedChoice"
                         command="SetSearchVerifiedChoice"
                         number_of_elements="1"
                         default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>
          When the merge's minimum weight matching is not a complete basis, search for the
          lightest mixed choice that is (as Cycle Pairing's). Off: the paper's procedure.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="MergeDuplicatePoints"
                         command="SetMergeDuplicatePoints"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Repair: glue points closer than Merge Tolerance before anything else (an unmerged
          seam makes a closed surface look bounded).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="MergeTolerance"
                            command="SetMergeTolerance"
                            number_of_elements="1"
                            default_values="1e-9">
        <DoubleRangeDomain name="range" min="0.0" max="1.0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="enabled_state"
                                   property="MergeDuplicatePoints"
                                   value="1"/>
        </Hints>
        <Documentation>
          Distance below which Merge Duplicate Points glues points, as a fraction of the
          bounding box diagonal.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="SplitNonManifold"
                         command="SetSplitNonManifold"
                         number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>
          Repair: give every fan of faces around a point its own copy of the point, so that
          sheets meeting at an edge or a vertex become separate manifold pieces.
        </Documentation>
      </IntVectorProperty>

      <PropertyGroup label="Repair">
        <Property name="MergeDuplicatePoints"/>
        <Property name="MergeTolerance"/>
        <Property name="SplitNonManifold"/>
      </PropertyGroup>

      <OutputPort name="Cycles" index="0" id="port0">
        <Documentation>
          The final cycles: one closed polyline per cycle, paired or merged.
        </Documentation>
      </OutputPort>
      <OutputPort name="Decomposition" index="1" id="port1">
        <Documentation>
          The tree-cotree decomposition of the first set: one line per mesh edge.
        </Documentation>
      </OutputPort>

      <Hints>
        <!-- The cycles are lines on the surface: keep the surface visible. -->
        <Visibility replace_input="0"/>
        <!-- The cycles as thick tubes (CurvatureCyclesRepresentation.xml), coloured by PairId,
             or CycleId for a single unpaired set (the active scalars that vtkPVCurvatureCycles
             sets), as Cycle Pairing's and Fundamental Cycles'. -->
        <Representation view="RenderView" type="CurvatureCyclesRepresentation" port="0"/>
        <!-- One line per mesh edge would bury the cycles: shown on demand only (eye icon). -->
        <View type="None" port="1"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
