# CPU-side unit tests (GoogleTest): no OpenGL context needed.
find_package(GTest REQUIRED)
add_executable(PostFXUnitTests
  TestPostFXBounds.cxx
  TestPostFXImageError.cxx
  TestPostFXLuminanceBound.cxx
  TestPostFXMath.cxx
  TestPostFXParameters.cxx
  TestPostFXReferenceAO.cxx
  TestPostFXScreenSpaceReferenceAO.cxx
  TestPostFXVolumeReferenceAO.cxx)
target_include_directories(PostFXUnitTests PRIVATE "${PROJECT_SOURCE_DIR}/Testing")
target_link_libraries(PostFXUnitTests PRIVATE
  PostFXDemoScene PostFX::RenderPasses PostFX::Filters VTK::CommonCore VTK::CommonMath VTK::CommonDataModel
  VTK::RenderingOpenGL2 glm::glm GTest::gtest GTest::gtest_main)
vtk_module_autoinit(TARGETS PostFXUnitTests MODULES VTK::RenderingOpenGL2)
include(GoogleTest)
gtest_discover_tests(PostFXUnitTests TEST_PREFIX "PostFX.Unit." PROPERTIES LABELS "unit")
