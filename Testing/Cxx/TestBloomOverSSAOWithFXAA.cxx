// The full chain: VTK's FXAA <- seed bloom <- Crytek SSAO <- vtkRenderStepsPass.
#include "PostFXImageTest.h"

#include "vtkNew.h"
#include "vtkOpenGLFXAAPass.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"

int TestBloomOverSSAOWithFXAA(int argc, char* argv[])
{
  PostFXTest::DefaultSceneWithAO scene;
  vtkRenderer* renderer = scene.Renderer;
  vtkPostFXSSAOPass* ao = scene.AO;
  vtkNew<vtkPostFXBloomPass> bloom;
  bloom->SetMethodToSeed();
  bloom->SetDelegatePass(ao);
  vtkNew<vtkOpenGLFXAAPass> fxaa;
  fxaa->SetDelegatePass(bloom);
  return PostFXTest::RunImageTest(argc, argv, renderer, fxaa);
}
