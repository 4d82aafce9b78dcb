// The AO-only debug view (white = unoccluded) of the default scene, Crytek.
#include "PostFXDemoScene.h"
#include "PostFXImageTest.h"

#include "vtkNew.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"

int TestOcclusionOnlyView(int argc, char* argv[])
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkPostFXSSAOPass> ao;
  ao->SetRadius(PostFXDemo::BuildDefaultScene(renderer));
  ao->SetOutputModeToOcclusionOnly();
  ao->SetDelegatePass(steps);
  return PostFXTest::RunImageTest(argc, argv, renderer, ao);
}
