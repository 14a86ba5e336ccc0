# The ParaView plugin SLIC: the render view SLICRenderView (module SLIC::RenderView), loaded on
# both the client and the server. Documentation/ParaView.md says how to load and use it.

# Its help pages (Help > SLIC in the GUI) come from the XML's Documentation elements. ParaView's
# generator documents only <Proxy>, <SourceProxy> and the writers' elements, never a view's
# <SLICRenderViewProxy> nor a <SettingsProxy>: the same XML with them renamed gives it their pages.
set(help_xml ${CMAKE_CURRENT_BINARY_DIR}/help_source/SLICRenderView.xml)
file(READ SLICRenderView.xml view_xml)
string(REGEX REPLACE "<(/?)(SLICRenderView|Settings)Proxy" "<\\1Proxy" view_xml "${view_xml}")
file(WRITE ${help_xml}.new "${view_xml}")
configure_file(${help_xml}.new ${help_xml} COPYONLY) # touched only when it changes
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS SLICRenderView.xml)
set(help_pages ${CMAKE_CURRENT_BINARY_DIR}/help_pages)
paraview_client_documentation(
  TARGET SLIC_view_help
  OUTPUT_DIR ${help_pages}
  XMLS ${help_xml})
# ParaView 5.11's rule names no XML among its dependencies, and the help's rule only the targets:
# without these a changed XML would leave the pages and the .qch as they were.
add_custom_command(OUTPUT ${help_pages}/SLIC_view_help.xslt APPEND DEPENDS ${help_xml})

# The plugin's RenderView is ParaView's, with vtkSLICOrIceTRenderView as its class: copied from the
# installed ParaView by its own pvpython (render_view_definition.py says why).
find_program(SLIC_PVPYTHON pvpython REQUIRED)
set(render_view_xml ${CMAKE_CURRENT_BINARY_DIR}/RenderView.xml)
add_custom_command(OUTPUT ${render_view_xml}
  COMMAND ${SLIC_PVPYTHON} --no-mpi ${CMAKE_CURRENT_SOURCE_DIR}/render_view_definition.py ${render_view_xml}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render_view_definition.py
  COMMENT "Copying ParaView's RenderView definition for the SLIC plugin")

paraview_add_plugin(SLIC
  REQUIRED_ON_SERVER
  REQUIRED_ON_CLIENT
  VERSION "${PROJECT_VERSION}"
  MODULES SLIC::RenderView
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/RenderView/vtk.module"
  SERVER_MANAGER_XML SLICRenderView.xml ${render_view_xml}
  XML_DOCUMENTATION ON
  DOCUMENTATION_DIR ${help_pages}
  DOCUMENTATION_DEPENDENCIES SLIC_view_help)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/paraview_help/SLIC.qch APPEND
  DEPENDS ${help_pages}/SLIC_view_help.xslt)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/paraview_help/SLIC_doc.xslt APPEND
  DEPENDS ${render_view_xml})
