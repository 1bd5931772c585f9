# Python wrapping of CurvatureCycles::Filters as the package `curvaturecycles`:
#   PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 -c \
#     "from curvaturecycles import vtkFundamentalCycles"
# (curvaturecycles_python_destination and CURVATURECYCLES_PYTHONPATH: the top-level
# CMakeLists.txt, which declares the tests that use them first.)
vtk_module_wrap_python(
  MODULES ${curvaturecycles_modules}
  TARGET CurvatureCycles::PythonModules
  PYTHON_PACKAGE "curvaturecycles"
  MODULE_DESTINATION "${curvaturecycles_python_destination}"
  CMAKE_DESTINATION "${curvaturecycles_cmake_destination}"
  # With LIBRARY_DESTINATION, vtk_module_wrap_python gives the installed extension module the
  # run path from its folder to the module library ($ORIGIN/../../..).
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  INSTALL_EXPORT CurvatureCyclesPython
  BUILD_STATIC OFF
  INSTALL_HEADERS OFF)

# The package imports the wrapped module (and VTK's, which it depends on).
set(curvaturecycles_package_dir
  "${CMAKE_BINARY_DIR}/${curvaturecycles_python_destination}/curvaturecycles")
configure_file("${CMAKE_CURRENT_LIST_DIR}/__init__.py.in" "${curvaturecycles_package_dir}/__init__.py" COPYONLY)
install(FILES "${curvaturecycles_package_dir}/__init__.py"
  DESTINATION "${curvaturecycles_python_destination}/curvaturecycles")
