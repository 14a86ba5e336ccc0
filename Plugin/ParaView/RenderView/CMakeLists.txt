vtk_module_add_module(SLIC::RenderView
  CLASSES vtkSLICCompositingInformation vtkSLICOrIceTRenderView vtkSLICRenderView vtkSLICSettings
          vtkSMSLICRenderViewProxy
  PRIVATE_CLASSES vtkSLICPVSynchronizedRenderer)
