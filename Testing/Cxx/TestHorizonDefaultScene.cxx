// Horizon AO at the High (default) preset, AO-only view of the default scene.
#include "PostFXImageTest.h"

int TestHorizonDefaultScene(int argc, char* argv[])
{
  return PostFXTest::RunDefaultSceneAOImageTest(
    argc, argv, vtkPostFXSSAOPass::Horizon, vtkPostFXSSAOPass::High);
}
