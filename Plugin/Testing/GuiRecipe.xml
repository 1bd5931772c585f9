<?xml version="1.0" ?>
<!-- The curvature-aware recipe of Plugin/README.md ("The curvature-aware cycles in the GUI"),
     played in the real ParaView GUI by TestGuiRecipe.sh (paraview with a test script): File >
     Open genus3.off, Apply; Filters > Curvature Cycles > Curvature Cycles (all steps); in its
     Properties, Weighting Nearer Angle, Second Set None, Basis Method Shortest; Apply; then
     GuiRecipeCheck.py in the GUI's Python shell. The events name widgets by the object names
     of ParaView 5.11 (a property's widget is named after the property, its combo box
     "ComboBox"). $PARAVIEW_DATA_ROOT and $PARAVIEW_TEST_ROOT are the data and test
     directories given to paraview. -->
<pqevents>
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_DATA_ROOT/genus3.off" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />

  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Curvature Cycles" command="activate" arguments="CurvatureCycles" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/Weighting/ComboBox" command="set_string" arguments="Nearer Angle" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/SecondSet/ComboBox" command="set_string" arguments="None" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/BasisMethod/ComboBox" command="set_string" arguments="Shortest" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />

  <!-- Check what the GUI shows and record the cycles (GuiRecipeCheck.py); it starts a grab of
       the screen, taken while the GUI repaints during the pause; GuiWaitForGrab.py waits for it. -->
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menu_View" />
  <pqevent object="pqClientMainWindow/menubar/menu_View" command="activate" arguments="Python Shell" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/runScriptButton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/PythonShellRunScriptDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/GuiRecipeCheck.py" />
  <pqevent object="pqClientMainWindow/pythonShellDock/qt_dockwidget_closebutton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="5000" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/runScriptButton" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/PythonShellRunScriptDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/GuiWaitForGrab.py" />
  <pqevent object="pqClientMainWindow/pythonShellDock/qt_dockwidget_closebutton" command="activate" arguments="" />
</pqevents>
