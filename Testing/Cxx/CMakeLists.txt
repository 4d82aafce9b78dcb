# Rendering tests: one driver executable (VTK's create_test_sourcelist idiom),
# one ctest entry per test function. Image tests compare against
# Testing/Data/Baseline/<TestName>.png with vtkRegressionTestImageThreshold.
set(image_tests
  TestBloomOverSSAOWithFXAA
  TestCrytekBunny
  TestCrytekDefaultScene
  TestDepthOnlyBunny
  TestDepthOnlyDefaultScene
  TestDepthOnlyOcclusionOnlyView
  TestHemisphereBunny
  TestHemisphereHalfResolutionDefaultScene
  TestHemisphereLowDefaultScene
  TestHemisphereMediumDefaultScene
  TestHemisphereHighDefaultScene
  TestHemisphereUltraDefaultScene
  TestHorizonBunny
  TestHorizonDefaultScene
  TestHorizonHalfResolutionDefaultScene
  TestHorizonLowDefaultScene
  TestHorizonMediumDefaultScene
  TestHorizonUltraDefaultScene
  TestMipChainBloomDefaultScene
  TestMipChainBloomToneMapped
  TestOcclusionOnlyView
  TestSeedBloomDefaultScene)
set(math_tests
  TestAOCreaseDarkerThanOpenFloor
  TestAOFacingPlaneUnoccluded
  TestAOGeometryFromDepth
  TestAOGrazingPlaneUnoccluded
  TestAOHalfResolution
  TestAONoHaloOnDistantWall
  TestAOProgressiveConverges
  TestAOTemporal
  TestBloomBandCoefficients
  TestBloomFusedIntoAO
  TestBloomLuminanceBound
  TestBloomBlackStaysBlack
  TestBloomSinglePixelFootprint
  TestGBufferInputs
  TestHorizonSecondDepthLayer
  TestMipChainBloomEnergy
  TestMipChainBloomHotPixel
  TestMipChainBloomSameLookAtTwoSizes
  TestMipChainBloomSkipsCapture
  TestMipChainBloomSkipsDarkScenes
  TestNothingRebuiltPerFrame
  TestPassesBadInput
  TestPostFXPassFacade
  TestSSAOKeepsDepth
  TestSSAOSkipsAndReusesWork
  TestStageProfile
  TestViewportsAndChainOrder)
# Numerical-stability cases (docs/stability.md), labelled "stress".
set(stress_tests
  TestAOStableUnderScaleAndOffset
  TestAOWithTranslucencyMSAAAndFXAA
  TestBadParametersStillRender
  TestCreateRenderDestroyCycles
  TestMissingFloatTargets
  TestSeveralWindowsAndLayers
  TestWindowSizesAndResizeStorm)
# Volumes in the G-buffer (ray-cast depth and normals), labelled "volume".
set(volume_tests
  TestVolumeBoxMatchesMeshBox
  TestVolumeMeshOrderingAndBloom
  TestVolumeOcclusion)
# Volume regression images (label "volume;image").
set(volume_image_tests
  TestVolumeCTHeadBone
  TestVolumeCarotid
  TestVolumeMIPWithAO
  TestVolumeMRHeadSkin
  TestVolumeMixedSceneAOBloom)
set(all_tests ${image_tests} ${math_tests} ${stress_tests} ${volume_tests} ${volume_image_tests})

set(test_files)
foreach (test IN LISTS all_tests)
  list(APPEND test_files "${test}.cxx")
endforeach ()
create_test_sourcelist(driver_sources PostFXCxxTests.cxx ${test_files})
add_executable(PostFXCxxTests ${driver_sources} PostFXTestUtilities.cxx)
target_include_directories(PostFXCxxTests PRIVATE "${PROJECT_SOURCE_DIR}/Testing")
target_link_libraries(PostFXCxxTests PRIVATE
  PostFX::RenderPasses PostFX::Filters PostFXDemoScene PostFXDataFiles
  VTK::TestingRendering VTK::TestingCore VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2
  VTK::FiltersCore VTK::FiltersSources VTK::IOPLY VTK::glew VTK::opengl VTK::InteractionStyle)
vtk_module_autoinit(TARGETS PostFXCxxTests MODULES
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle)

set(baseline_dir "${PROJECT_SOURCE_DIR}/Testing/Data/Baseline")
set(data_dir "${PROJECT_SOURCE_DIR}/Testing/Data")
set(temp_dir "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${temp_dir}")
# One ctest entry per test function: PostFX.<test>, run by the driver with the
# data root and a scratch folder, plus its baseline when it compares an image.
function (postfx_add_render_tests)
  cmake_parse_arguments(PARSE_ARGV 0 arg "IMAGE" "LABELS" "TESTS")
  foreach (test IN LISTS arg_TESTS)
    set(baseline)
    if (arg_IMAGE)
      set(baseline -V "${baseline_dir}/${test}.png")
    endif ()
    add_test(NAME PostFX.${test}
      COMMAND PostFXCxxTests ${test} -D "${data_dir}" -T "${temp_dir}" ${baseline})
    set_tests_properties(PostFX.${test} PROPERTIES LABELS "${arg_LABELS}")
  endforeach ()
endfunction ()
postfx_add_render_tests(IMAGE LABELS "image;render" TESTS ${image_tests})
postfx_add_render_tests(IMAGE LABELS "volume;image;render" TESTS ${volume_image_tests})
postfx_add_render_tests(LABELS "volume;render" TESTS ${volume_tests})
postfx_add_render_tests(LABELS "stress;render" TESTS ${stress_tests})
postfx_add_render_tests(LABELS "render" TESTS ${math_tests})
# A driver without float render targets, simulated by Mesa (see the test).
set_tests_properties(PostFX.TestMissingFloatTargets PROPERTIES
  ENVIRONMENT "MESA_EXTENSION_OVERRIDE=-GL_ARB_texture_float;MESA_GL_VERSION_OVERRIDE=3.3"
  SKIP_RETURN_CODE 125)
