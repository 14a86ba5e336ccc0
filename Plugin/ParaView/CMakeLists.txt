# The ParaView plugin SLIC: the render view SLICRenderView (module SLIC::RenderView), loaded on
# both the client and the server. Documentation/ParaView.md says how to load and use it.
paraview_add_plugin(SLIC
  REQUIRED_ON_SERVER
  REQUIRED_ON_CLIENT
  VERSION "${PROJECT_VERSION}"
  MODULES SLIC::RenderView
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/RenderView/vtk.module"
  SERVER_MANAGER_XML SLICRenderView.xml
  XML_DOCUMENTATION OFF)
