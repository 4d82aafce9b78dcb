// Hemisphere AO at the High preset, AO-only view of the default scene.
#include "PostFXImageTest.h"

int TestHemisphereHighDefaultScene(int argc, char* argv[])
{
  return PostFXTest::RunDefaultSceneAOImageTest(
    argc, argv, vtkPostFXSSAOPass::Hemisphere, vtkPostFXSSAOPass::High);
}
