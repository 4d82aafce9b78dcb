// Horizon AO (High, the default preset) composited on the Stanford bunny.
#include "PostFXImageTest.h"

int TestHorizonBunny(int argc, char* argv[])
{
  return PostFXTest::RunBunnyAOImageTest(
    argc, argv, vtkPostFXSSAOPass::Horizon, vtkPostFXSSAOPass::High);
}
