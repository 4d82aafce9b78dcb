set(classes
  vtkPostFXBloomPass
  vtkPostFXEffectPass
  vtkPostFXGBufferPass
  vtkPostFXPass
  vtkPostFXSSAOPass)

# Internal: neither installed nor wrapped.
set(private_classes
  vtkPostFXLuminanceBound
  vtkPostFXQuad
  vtkPostFXAOStage
  vtkPostFXAOTemporalStage
  vtkPostFXBloomStage
  vtkPostFXCompositeStage
  vtkPostFXFunctionPass
  vtkPostFXGBufferFromDepthStage
  vtkPostFXGBufferMeshCapture
  vtkPostFXGBufferPeel
  vtkPostFXGBufferTargets
  vtkPostFXGBufferVolumeCapture)

set(private_headers
  vtkPostFXBoundTexture.h
  vtkPostFXConstants.h)

set(nowrap_classes
  vtkPostFXFrame
  vtkPostFXMath
  vtkPostFXStageTimer)

# Each shader stays a plain .glsl file and is embedded as a C string.
set(shaders
  vtkPostFXAOAccumulateFS
  vtkPostFXAOTemporalFS
  vtkPostFXAOBlurFS
  vtkPostFXAOFS
  vtkPostFXAOHalfResolutionReadFS
  vtkPostFXAORandomMapFS
  vtkPostFXAOUpsampleFS
  vtkPostFXBloomBrightnessTestFS
  vtkPostFXBloomDownsampleFS
  vtkPostFXBloomPrefilterFS
  vtkPostFXBloomUpsampleFS
  vtkPostFXCompositeFS
  vtkPostFXCrytekAOFS
  vtkPostFXDepthOnlyAOFS
  vtkPostFXGBufferDepthCodeFS
  vtkPostFXGBufferFromDepthFS
  vtkPostFXGBufferMeshFS
  vtkPostFXGBufferPeelFS
  vtkPostFXGBufferReadFS
  vtkPostFXGBufferVolumeExitFS
  vtkPostFXGBufferVolumeOcclusionFS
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
  HEADERS         vtkPostFXSettingRule.h vtkPostFXStatistics.h
  NOWRAP_CLASSES  ${nowrap_classes}
  PRIVATE_CLASSES ${private_classes}
  SOURCES         ${shader_sources}
  PRIVATE_HEADERS ${shader_headers} ${private_headers})
# GLM (header-only) is used in vtkPostFXMath.cxx only, never in a header, so it
# stays out of the exported targets.
vtk_module_link(PostFX::RenderPasses PRIVATE "$<BUILD_INTERFACE:glm::glm>")
