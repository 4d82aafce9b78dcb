// Hemisphere AO at the Ultra preset, AO-only view of the default scene.
#include "PostFXImageTest.h"

int TestHemisphereUltraDefaultScene(int argc, char* argv[])
{
  return PostFXTest::RunDefaultSceneAOImageTest(
    argc, argv, vtkPostFXSSAOPass::Hemisphere, vtkPostFXSSAOPass::Ultra);
}
