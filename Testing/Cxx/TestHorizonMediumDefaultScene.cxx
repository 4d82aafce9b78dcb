// Horizon AO at the Medium preset, AO-only view of the default scene.
#include "PostFXImageTest.h"

int TestHorizonMediumDefaultScene(int argc, char* argv[])
{
  return PostFXTest::RunDefaultSceneAOImageTest(
    argc, argv, vtkPostFXSSAOPass::Horizon, vtkPostFXSSAOPass::Medium);
}
