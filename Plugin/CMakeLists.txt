# The VTK module (vtkCompositer subclasses), built against ParaView 5.11's VTK and wrapped for
# /usr/bin/python3 as the package `slic`.
include(GNUInstallDirs)
set(BUILD_SHARED_LIBS ON) # a Python module needs the VTK module shared
vtk_module_scan(
  MODULE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/Compositing/vtk.module
  REQUEST_MODULES SLIC::Compositing
  PROVIDES_MODULES slic_modules
  ENABLE_TESTS OFF)
# Exported as SLIC::Compositing: SLICCompositing-targets.cmake and -vtk-module-properties.cmake
# beside SLICConfig.cmake, which includes them for the component Compositing.
vtk_module_build(
  MODULES ${slic_modules}
  PACKAGE SLICCompositing
  INSTALL_EXPORT SLICCompositing
  CMAKE_DESTINATION ${SLIC_CMAKE_DESTINATION}
  LIBRARY_DESTINATION ${SLIC_LIBRARY_DESTINATION}
  HEADERS_DESTINATION ${SLIC_INCLUDE_DESTINATION}/slic
  VERSION ${PROJECT_VERSION})

# Python: <prefix>/${SLIC_PYTHON_DESTINATION}/slic, by default lib/python3/dist-packages, which
# Debian's python3 puts on sys.path for the prefixes /usr and /usr/local; in the build tree,
# build/${SLIC_PYTHON_DESTINATION}. The extension modules find libSLICCompositing in lib.
file(RELATIVE_PATH python_to_lib /prefix/${SLIC_PYTHON_DESTINATION}/slic /prefix/${SLIC_LIBRARY_DESTINATION})
set(CMAKE_INSTALL_RPATH "$ORIGIN/${python_to_lib}")
vtk_module_wrap_python(
  MODULES ${slic_modules}
  TARGET SLIC::Python
  PYTHON_PACKAGE slic
  MODULE_DESTINATION ${SLIC_PYTHON_DESTINATION}
  LIBRARY_DESTINATION ${SLIC_LIBRARY_DESTINATION}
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
# Exported (component ParaViewPlugin) as the module SLIC::RenderView (SLIC-*.cmake) and
# SLIC::paraview_plugins (SLICParaViewPlugins-*.cmake), whose INTERFACE_paraview_plugin_plugins_file
# names slic.plugins.xml, for paraview_plugin_write_conf.
paraview_plugin_scan(
  PLUGIN_FILES ${CMAKE_CURRENT_SOURCE_DIR}/ParaView/paraview.plugin
  PROVIDES_PLUGINS slic_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  PLUGINS ${slic_plugins}
  TARGET SLIC::paraview_plugins
  INSTALL_EXPORT SLICParaViewPlugins
  CMAKE_DESTINATION ${SLIC_CMAKE_DESTINATION}
  HEADERS_DESTINATION ${SLIC_INCLUDE_DESTINATION}/slic
  RUNTIME_DESTINATION ${SLIC_RUNTIME_DESTINATION}
  LIBRARY_DESTINATION ${SLIC_LIBRARY_DESTINATION}
  LIBRARY_SUBDIRECTORY paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins
  PLUGINS_FILE_NAME slic.plugins.xml)
