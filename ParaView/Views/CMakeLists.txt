vtk_encode_string(
  INPUT         "${CMAKE_CURRENT_SOURCE_DIR}/shaders/vtkPostFXEightBitColorFS.glsl"
  NAME          vtkPostFXEightBitColorFS
  HEADER_OUTPUT shader_header
  SOURCE_OUTPUT shader_source)

vtk_module_add_module(PostFX::ParaViewViews
  CLASSES         vtkPostFXEightBitColorPass vtkPostFXParaViewPass vtkPostFXRenderView
  SOURCES         "${shader_source}"
  PRIVATE_HEADERS "${shader_header}")
