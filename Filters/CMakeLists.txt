set(classes
  vtkPostFXImageError)

vtk_module_add_module(PostFX::Filters
  CLASSES ${classes})
