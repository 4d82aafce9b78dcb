// Horizon AO (High) on the default scene, AO-only view: the accurate method's
// look is pinned by an image.
#include "PostFXDemoScene.h"
#include "PostFXImageTest.h"

#include "vtkNew.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"

int TestHorizonDefaultScene(int argc, char* argv[])
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkPostFXSSAOPass> ao;
  ao->SetRadius(PostFXDemo::BuildDefaultScene(renderer));
  ao->SetMethodToHorizon();
  ao->SetOutputModeToOcclusionOnly();
  ao->SetDelegatePass(steps);
  return PostFXTest::RunImageTest(argc, argv, renderer, ao);
}
