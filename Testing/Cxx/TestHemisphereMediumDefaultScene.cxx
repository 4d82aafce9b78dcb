// Hemisphere AO at the Medium preset, AO-only view of the default scene.
#include "PostFXImageTest.h"

int TestHemisphereMediumDefaultScene(int argc, char* argv[])
{
  return PostFXTest::RunDefaultSceneAOImageTest(
    argc, argv, vtkPostFXSSAOPass::Hemisphere, vtkPostFXSSAOPass::Medium);
}
