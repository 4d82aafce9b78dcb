// Horizon AO at the Ultra preset, AO-only view of the default scene.
#include "PostFXImageTest.h"

int TestHorizonUltraDefaultScene(int argc, char* argv[])
{
  return PostFXTest::RunDefaultSceneAOImageTest(
    argc, argv, vtkPostFXSSAOPass::Horizon, vtkPostFXSSAOPass::Ultra);
}
