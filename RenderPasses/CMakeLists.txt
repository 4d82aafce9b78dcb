set(classes
  vtkPostFXBloomPass
  vtkPostFXEffectPass
  vtkPostFXGBufferPass
  vtkPostFXPass
  vtkPostFXSSAOPass)

set(nowrap_classes
  vtkPostFXLuminanceBound
  vtkPostFXMath
  vtkPostFXQuad
  vtkPostFXStageTimer)

# Each shader stays a plain .glsl file and is embedded as a C string.
set(shaders
  vtkPostFXAOAccumulateFS
  vtkPostFXAOBlurFS
  vtkPostFXAOCompositeFS
  vtkPostFXAOFS
  vtkPostFXAOHalfResolutionReadFS
  vtkPostFXAORandomMapFS
  vtkPostFXAOUpsampleFS
  vtkPostFXBloomBrightnessTestFS
  vtkPostFXBloomCompositeFS
  vtkPostFXBloomDownsampleFS
  vtkPostFXBloomPrefilterFS
  vtkPostFXBloomUpsampleFS
  vtkPostFXCrytekAOFS
  vtkPostFXDepthOnlyAOFS
  vtkPostFXGBufferDepthCodeFS
  vtkPostFXGBufferFromDepthFS
  vtkPostFXGBufferMeshFS
  vtkPostFXGBufferPeelFS
  vtkPostFXGBufferReadFS
  vtkPostFXGBufferVolumeExitFS
  vtkPostFXGBufferVolumeRayFS
  vtkPostFXHemisphereAOFS
  vtkPostFXHorizonAOFS
  vtkPostFXSeedBloomFS)

set(shader_sources)
set(shader_headers)
foreach (shader IN LISTS shaders)
  vtk_encode_string(
    INPUT         "${CMAKE_CURRENT_SOURCE_DIR}/shaders/${shader}.glsl"
    NAME          "${shader}"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources "${source}")
  list(APPEND shader_headers "${header}")
endforeach ()

vtk_module_add_module(PostFX::RenderPasses
  CLASSES         ${classes}
  NOWRAP_CLASSES  ${nowrap_classes}
  SOURCES         ${shader_sources}
  PRIVATE_HEADERS ${shader_headers})
# GLM (header-only) is used in vtkPostFXMath.cxx only, never in a header, so it
# stays out of the exported targets.
vtk_module_link(PostFX::RenderPasses PRIVATE "$<BUILD_INTERFACE:glm::glm>")
