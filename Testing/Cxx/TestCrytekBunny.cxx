// Crytek AO on a real scanned mesh: the Stanford bunny from Testing/Data.
#include "PostFXImageTest.h"

int TestCrytekBunny(int argc, char* argv[])
{
  return PostFXTest::RunBunnyAOImageTest(
    argc, argv, vtkPostFXSSAOPass::Crytek, vtkPostFXSSAOPass::High);
}
