// DepthOnly AO composited on the Stanford bunny.
#include "PostFXImageTest.h"

int TestDepthOnlyBunny(int argc, char* argv[])
{
  return PostFXTest::RunBunnyAOImageTest(
    argc, argv, vtkPostFXSSAOPass::DepthOnly, vtkPostFXSSAOPass::High);
}
