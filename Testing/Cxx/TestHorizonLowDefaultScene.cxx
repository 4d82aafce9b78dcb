// Horizon AO at the Low preset, AO-only view of the default scene.
#include "PostFXImageTest.h"

int TestHorizonLowDefaultScene(int argc, char* argv[])
{
  return PostFXTest::RunDefaultSceneAOImageTest(
    argc, argv, vtkPostFXSSAOPass::Horizon, vtkPostFXSSAOPass::Low);
}
