// MipChain bloom (the default method) over Crytek AO on the default scene.
#include "PostFXImageTest.h"

#include "vtkNew.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"

int TestMipChainBloomDefaultScene(int argc, char* argv[])
{
  PostFXTest::DefaultSceneWithAO scene;
  vtkNew<vtkPostFXBloomPass> bloom;
  bloom->SetDelegatePass(scene.AO);
  return PostFXTest::RunImageTest(argc, argv, scene.Renderer, bloom);
}
