# The VTK module (vtkCompositer subclasses), built against ParaView 5.11's VTK and wrapped for
# /usr/bin/python3 as the package `slic`.
include(GNUInstallDirs)
set(BUILD_SHARED_LIBS ON) # a Python module needs the VTK module shared
vtk_module_scan(
  MODULE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/Compositing/vtk.module
  REQUEST_MODULES SLIC::Compositing
  PROVIDES_MODULES slic_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${slic_modules}
  PACKAGE SLICCompositing
  LIBRARY_DESTINATION lib
  HEADERS_DESTINATION include/slic
  VERSION ${PROJECT_VERSION})

# Python: <prefix>/lib/python3/dist-packages/slic, which Debian's python3 puts on sys.path for
# the prefixes /usr and /usr/local; in the build tree, build/lib/python3/dist-packages.
set(SLIC_PYTHON_DESTINATION lib/python3/dist-packages)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../../..")
vtk_module_wrap_python(
  MODULES ${slic_modules}
  TARGET SLIC::Python
  PYTHON_PACKAGE slic
  MODULE_DESTINATION ${SLIC_PYTHON_DESTINATION}
  LIBRARY_DESTINATION lib
  BUILD_STATIC OFF
  INSTALL_HEADERS OFF)
set(init ${CMAKE_BINARY_DIR}/${SLIC_PYTHON_DESTINATION}/slic/__init__.py)
file(WRITE ${init} "\"\"\"SLIC: Scheduled Linear Image Compositing for VTK.\"\"\"\nfrom .SLICCompositing import *  # noqa: F401,F403\n")
install(FILES ${init} DESTINATION ${SLIC_PYTHON_DESTINATION}/slic)

# The real volumes, extracted from their Debian packages into build/Data (Data/README.md).
set(data_stamps ${CMAKE_BINARY_DIR}/Data/ct.vti.sha256 ${CMAKE_BINARY_DIR}/Data/mri.vti.sha256)
add_custom_command(OUTPUT ${data_stamps}
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/Data/extract.py ${CMAKE_BINARY_DIR}/Data
  DEPENDS ${PROJECT_SOURCE_DIR}/Data/extract.py
  COMMENT "Extracting the CT and MRI volumes")
add_custom_target(slic-data ALL DEPENDS ${data_stamps})

# The ParaView plugin SLIC (SLICRenderView), into build/lib/paraview-5.11/plugins/SLIC/SLIC.so,
# and <prefix>/lib/paraview-5.11/plugins/SLIC/ when installed (Documentation/ParaView.md).
paraview_plugin_scan(
  PLUGIN_FILES ${CMAKE_CURRENT_SOURCE_DIR}/ParaView/paraview.plugin
  PROVIDES_PLUGINS slic_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  PLUGINS ${slic_plugins}
  RUNTIME_DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY_DESTINATION lib
  LIBRARY_SUBDIRECTORY paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins
  PLUGINS_FILE_NAME slic.plugins.xml
  INSTALL_HEADERS OFF)
