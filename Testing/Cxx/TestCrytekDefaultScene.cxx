// Crytek AO composited over the default procedural scene.
#include "PostFXDemoScene.h"
#include "PostFXImageTest.h"

#include "vtkNew.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"

int TestCrytekDefaultScene(int argc, char* argv[])
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkPostFXSSAOPass> ao;
  ao->SetRadius(PostFXDemo::BuildDefaultScene(renderer));
  ao->SetDelegatePass(steps);
  return PostFXTest::RunImageTest(argc, argv, renderer, ao);
}
