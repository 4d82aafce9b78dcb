// MipChain bloom (the default method) over Crytek AO on the default scene.
#include "PostFXDemoScene.h"
#include "PostFXImageTest.h"

#include "vtkNew.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"

int TestMipChainBloomDefaultScene(int argc, char* argv[])
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkPostFXSSAOPass> ao;
  ao->SetRadius(PostFXDemo::BuildDefaultScene(renderer));
  ao->SetDelegatePass(steps);
  vtkNew<vtkPostFXBloomPass> bloom;
  bloom->SetDelegatePass(ao);
  return PostFXTest::RunImageTest(argc, argv, renderer, bloom);
}
