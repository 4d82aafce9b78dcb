// DepthOnly AO (no normals read), AO-only view of the default scene.
#include "PostFXImageTest.h"

int TestDepthOnlyOcclusionOnlyView(int argc, char* argv[])
{
  return PostFXTest::RunDefaultSceneAOImageTest(
    argc, argv, vtkPostFXSSAOPass::DepthOnly, vtkPostFXSSAOPass::High);
}
