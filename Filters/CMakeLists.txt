set(classes
  vtkPostFXImageError
  vtkPostFXReferenceAO)

vtk_module_add_module(PostFX::Filters
  CLASSES ${classes})
# Embree traces the reference AO; it is an implementation detail of the shared
# library, so downstream projects need neither its headers nor its package.
vtk_module_link(PostFX::Filters PRIVATE embree)
