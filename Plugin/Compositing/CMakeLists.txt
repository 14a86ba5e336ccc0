set(classes
  vtkBinarySwapCompositer
  vtkDirectSendCompositer
  vtkRadixKCompositer
  vtkSLICCompositer
  vtkSLICStrategyCompositer
  vtkSLICSynchronizedRenderers
)
vtk_module_add_module(SLIC::Compositing CLASSES ${classes})
vtk_module_link(SLIC::Compositing PRIVATE SLIC::slic)
