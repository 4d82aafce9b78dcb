// DepthOnly AO (the seed's other track) composited over the default scene.
#include "PostFXDemoScene.h"
#include "PostFXImageTest.h"

#include "vtkNew.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"

int TestDepthOnlyDefaultScene(int argc, char* argv[])
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkPostFXSSAOPass> ao;
  ao->SetRadius(PostFXDemo::BuildDefaultScene(renderer));
  ao->SetMethodToDepthOnly();
  ao->SetDelegatePass(steps);
  return PostFXTest::RunImageTest(argc, argv, renderer, ao);
}
