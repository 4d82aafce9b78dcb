// Hemisphere AO (High) at half resolution, upsampled, AO-only view of the default scene.
#include "PostFXImageTest.h"

int TestHemisphereHalfResolutionDefaultScene(int argc, char* argv[])
{
  return PostFXTest::RunDefaultSceneAOImageTest(
    argc, argv, vtkPostFXSSAOPass::Hemisphere, vtkPostFXSSAOPass::High, true);
}
