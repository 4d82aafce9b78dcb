// Hemisphere AO at the Low preset, AO-only view of the default scene.
#include "PostFXImageTest.h"

int TestHemisphereLowDefaultScene(int argc, char* argv[])
{
  return PostFXTest::RunDefaultSceneAOImageTest(
    argc, argv, vtkPostFXSSAOPass::Hemisphere, vtkPostFXSSAOPass::Low);
}
