// The full chain: VTK's FXAA <- seed bloom <- Crytek SSAO <- vtkRenderStepsPass.
#include "PostFXDemoScene.h"
#include "PostFXImageTest.h"

#include "vtkNew.h"
#include "vtkOpenGLFXAAPass.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"

int TestBloomOverSSAOWithFXAA(int argc, char* argv[])
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkPostFXSSAOPass> ao;
  ao->SetRadius(PostFXDemo::BuildDefaultScene(renderer));
  ao->SetDelegatePass(steps);
  vtkNew<vtkPostFXBloomPass> bloom;
  bloom->SetMethodToSeed();
  bloom->SetDelegatePass(ao);
  vtkNew<vtkOpenGLFXAAPass> fxaa;
  fxaa->SetDelegatePass(bloom);
  return PostFXTest::RunImageTest(argc, argv, renderer, fxaa);
}
