// Hemisphere AO (Medium) composited on the Stanford bunny from Testing/Data.
#include "PostFXImageTest.h"

int TestHemisphereBunny(int argc, char* argv[])
{
  return PostFXTest::RunBunnyAOImageTest(
    argc, argv, vtkPostFXSSAOPass::Hemisphere, vtkPostFXSSAOPass::Medium);
}
