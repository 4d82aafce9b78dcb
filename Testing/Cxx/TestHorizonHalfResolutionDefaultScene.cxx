// Horizon AO (High) at half resolution, upsampled, AO-only view of the default scene.
#include "PostFXImageTest.h"

int TestHorizonHalfResolutionDefaultScene(int argc, char* argv[])
{
  return PostFXTest::RunDefaultSceneAOImageTest(
    argc, argv, vtkPostFXSSAOPass::Horizon, vtkPostFXSSAOPass::High, true);
}
