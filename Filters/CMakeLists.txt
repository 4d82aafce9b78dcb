set(classes
  vtkPostFXImageError
  vtkPostFXReferenceAO
  vtkPostFXScreenSpaceReferenceAO
  vtkPostFXTracedAO
  vtkPostFXVolumeReferenceAO)

vtk_module_add_module(PostFX::Filters
  CLASSES         ${classes}
  PRIVATE_HEADERS vtkPostFXAOTracing.h)
# Embree traces the reference AO; it is an implementation detail of the shared
# library, so downstream projects need neither its headers nor its package.
# GLM (header-only) is used in the sources only: BUILD_INTERFACE keeps it out of
# the exported targets, static builds included.
vtk_module_link(PostFX::Filters PRIVATE embree "$<BUILD_INTERFACE:glm::glm>")
vtk_module_definitions(PostFX::Filters PRIVATE "POSTFX_EMBREE_MAJOR=${embree_VERSION_MAJOR}")
