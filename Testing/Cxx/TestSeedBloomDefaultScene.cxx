// The report's bloom over the default scene (its HDR lamp glows).
#include "PostFXDemoScene.h"
#include "PostFXImageTest.h"

#include "vtkNew.h"
#include "vtkPostFXBloomPass.h"
#include "vtkRenderStepsPass.h"

int TestSeedBloomDefaultScene(int argc, char* argv[])
{
  vtkNew<vtkRenderer> renderer;
  PostFXDemo::BuildDefaultScene(renderer);
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkPostFXBloomPass> bloom;
  bloom->SetMethodToSeed();
  bloom->SetDelegatePass(steps);
  return PostFXTest::RunImageTest(argc, argv, renderer, bloom);
}
