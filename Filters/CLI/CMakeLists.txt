# curvature-cycles: the command-line main job (build/bin/curvature-cycles).
add_executable(curvature-cycles
  curvature-cycles.cxx
  CliOptions.cxx
  CliReport.cxx
  InputChecks.cxx
  CliRender.cxx
  # Large arrays on transparent huge pages (issue 16): the executable's operator new.
  ${CMAKE_SOURCE_DIR}/Filters/Core/HugePageNew.cxx)
# RenderingFreeType: the view names on the panels of --png pictures (CliRender.cxx).
find_package(VTK 9.1 REQUIRED COMPONENTS RenderingFreeType)
target_link_libraries(curvature-cycles PRIVATE
  # The module (its private chain, vtkCurvatureCyclesChain.h, is on the module's build
  # include path) and the core (ArrayNames.h, MappedFile for InputChecks.cxx).
  CurvatureCycles::Filters
  CurvatureCycles::Core
  VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOLegacy VTK::IOGeometry VTK::IOPLY
  VTK::FiltersCore VTK::IOImage VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType)
target_compile_options(curvature-cycles PRIVATE ${curvaturecycles_warning_flags})
target_compile_definitions(curvature-cycles PRIVATE
  "CURVATURECYCLES_VERSION=\"${PROJECT_VERSION}\"")
vtk_module_autoinit(TARGETS curvature-cycles MODULES CurvatureCycles::Filters VTK::IOXML VTK::RenderingOpenGL2
  VTK::RenderingFreeType)
# Installed, it finds the module and the core in <prefix>/lib.
set_target_properties(curvature-cycles PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS curvature-cycles RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
