<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="CurvatureEdgeWeights" class="vtkPVCurvatureEdgeWeights"
                 label="Curvature Edge Weights">
      <Documentation
        long_help="Weight every polygon side by its angle to a curvature line field (Sec. 5 of Curvature Aware Fundamental Cycles)."
        short_help="Edge weights from a curvature line field.">
        The weight of the side from point a to point b is the mean over a and b of the angle
        (sign-insensitive, in [0, pi/2]) between the segment and the line field there; sides
        touching a hub (a Singular point) get Hub Weight; Length Weight adds a length term.
        Lower weights are preferred by the minimum spanning tree of Fundamental Cycles. Output
        port Weighted Surface: the input with the cell array EdgeWeights (one component per
        polygon side) that Fundamental Cycles reads. Output port Edge Lines: one line per
        edge with the cell data EdgeWeight, to show the weights as in the paper's Fig. 7.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_vectors" attribute_type="point" number_of_components="3"/>
        <InputArrayDomain name="input_flags" attribute_type="point" number_of_components="1"
                          optional="1"/>
        <Documentation>
          A surface with a 3-component point line field, normally the output of Curvature
          Frame.
        </Documentation>
      </InputProperty>

      <!-- Direction and Direction Field both select input array 0 of vtkCurvatureEdgeWeights
           (SetDirection re-selects it): the proxy's class, vtkPVCurvatureEdgeWeights
           (Display/), resolves the field when it runs, so the order in which ParaView pushes
           the two does not matter. Maximum is not offered: Direction Field names the array
           (MaxCurvatureDirection or any other). -->
      <IntVectorProperty name="Direction"
                         label="Weights"
                         command="SetDirection"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Angle To Direction Field"/>
          <Entry value="2" text="Nearer"/>
        </EnumerationDomain>
        <Documentation
          long_help="Angle To Direction Field (default, the paper's Sec. 5): each side's angle to the line field of Direction Field, with hubs and the length term. Nearer (issue 12): per end a x (angle to the nearer of the two principal directions) + (1 - a) x pi/8, a the anisotropy | |k2| - |k1| | / (|k1| + |k2|), from the four arrays of Curvature Frame; no hubs, no length term. With Fundamental Cycles' Basis Method Shortest: the curvature-aware shortest basis (curvature-cycles --curvature).">
          Angle To Direction Field (default, Sec. 5) or Nearer: the angle to the nearer
          principal direction, weighted by anisotropy (with Basis Method Shortest: the
          curvature-aware cycles).
        </Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="DirectionArray"
                            label="Direction Field"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2"
                            default_values_delimiter=";"
                            default_values="0;0;0;0;MinCurvatureDirection">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="Direction" value="0"/>
        </Hints>
        <ArrayListDomain name="array_list"
                         attribute_type="Vectors"
                         input_domain_name="input_vectors">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          The line field the weights follow: MinCurvatureDirection (default, the paper's
          minimum curvature lines), MaxCurvatureDirection, or any 3-component point array.
        </Documentation>
      </StringVectorProperty>

      <StringVectorProperty name="HubArray"
                            label="Hub Flags"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2"
                            default_values_delimiter=";"
                            default_values="1;0;0;0;Singular">
        <ArrayListDomain name="array_list"
                         attribute_type="Scalars"
                         input_domain_name="input_flags"
                         none_string="None (no hubs)">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          Point array whose non-zero values mark hubs (default Singular, written by Curvature
          Frame). With None no point is a hub.
        </Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="UseHubs"
                         command="SetUseHubs"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>
          Give the sides at hub points Hub Weight (Sec. 5 hubs: twirls of the field become hubs
          of the spanning tree).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="HubWeight"
                            command="SetHubWeight"
                            number_of_elements="1"
                            default_values="0.0">
        <DoubleRangeDomain name="range" min="0.0" max="1.5707963267948966"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator"
                                   mode="enabled_state"
                                   property="UseHubs"
                                   value="1"/>
        </Hints>
        <Documentation>
          Weight of hub sides, in [0, pi/2]. The default 0 puts them before every measured
          side.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="LengthWeight"
                            command="SetLengthWeight"
                            number_of_elements="1"
                            default_values="0.0">
        <DoubleRangeDomain name="range" min="0.0" max="2.0"/>
        <Documentation>
          Factor of the added term length / mean side length. The default 0 weights by angle
          only. The slider stops at 2; larger values can be typed.
        </Documentation>
      </DoubleVectorProperty>

      <OutputPort name="Weighted Surface" index="0" id="port0">
        <Documentation>
          The input with the cell array EdgeWeights.
        </Documentation>
      </OutputPort>
      <OutputPort name="Edge Lines" index="1" id="port1">
        <Documentation>
          One line per edge with the cell data EdgeWeight.
        </Documentation>
      </OutputPort>

      <!-- The menu entry is in CurvatureCyclesMenu.xml (pipeline order). -->
      <Hints>
        <!-- One line per mesh edge would hide the surface under a wireframe: Edge Lines is shown
             on demand only (eye icon in the Pipeline Browser). -->
        <View type="None" port="1"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
