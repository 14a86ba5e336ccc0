# The ParaView plugin SLIC: the render view SLICRenderView (module SLIC::RenderView), loaded on
# both the client and the server. Documentation/ParaView.md says how to load and use it.

# Its help pages (Help > SLIC in the GUI) come from the XML's Documentation elements. ParaView's
# generator documents only <Proxy>, <SourceProxy> and the writers' elements, never a view's
# <SLICRenderViewProxy>: the same XML with the element renamed gives it the view's page.
set(help_xml ${CMAKE_CURRENT_BINARY_DIR}/help_source/SLICRenderView.xml)
file(READ SLICRenderView.xml view_xml)
string(REPLACE "SLICRenderViewProxy" "Proxy" view_xml "${view_xml}")
file(WRITE ${help_xml} "${view_xml}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS SLICRenderView.xml)
paraview_client_documentation(
  TARGET SLIC_view_help
  OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/help_pages
  XMLS ${help_xml})

paraview_add_plugin(SLIC
  REQUIRED_ON_SERVER
  REQUIRED_ON_CLIENT
  VERSION "${PROJECT_VERSION}"
  MODULES SLIC::RenderView
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/RenderView/vtk.module"
  SERVER_MANAGER_XML SLICRenderView.xml
  XML_DOCUMENTATION ON
  DOCUMENTATION_DIR ${CMAKE_CURRENT_BINARY_DIR}/help_pages
  DOCUMENTATION_DEPENDENCIES SLIC_view_help)
