vtk_module_add_module(PostFX::ParaViewViews
  CLASSES vtkPostFXParaViewPass vtkPostFXRenderView)
