# CurvatureCycles::ParaViewDisplay, built only into the ParaView plugin (Plugin/CMakeLists.txt):
# the proxies Fundamental Cycles, Cycle Pairing and Curvature Cycles (all steps) use these
# subclasses, whose only addition is the active cell scalars of the cycle outputs (CycleId,
# PairId). ParaView colours a new
# representation by the active scalars of its input, and a server-manager XML cannot name a
# default colour array (Plugin/README.md, "What the GUI shows after Apply"). The VTK classes
# themselves, their outputs and the system-VTK build are unchanged.
vtk_module_add_module(CurvatureCycles::ParaViewDisplay
  CLASSES vtkPVCurvatureCycles vtkPVCurvatureEdgeWeights vtkPVCyclePairing vtkPVFundamentalCycles)
vtk_module_compile_options(CurvatureCycles::ParaViewDisplay PRIVATE ${curvaturecycles_warning_flags})
# The array names these classes activate are the module's constants (ArrayNames.h, a header
# of constexpr names in Filters/Core): the core's include directories only, no link to it.
vtk_module_include(CurvatureCycles::ParaViewDisplay
  PRIVATE "$<TARGET_PROPERTY:CurvatureCyclesCore,INTERFACE_INCLUDE_DIRECTORIES>")
