// HDR stays HDR until tone mapping: VTK's vtkToneMappingPass (generic filmic)
// over MipChain bloom over Crytek AO, on the default scene.
#include "PostFXImageTest.h"

#include "vtkNew.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkToneMappingPass.h"

int TestMipChainBloomToneMapped(int argc, char* argv[])
{
  PostFXTest::DefaultSceneWithAO scene;
  vtkNew<vtkPostFXBloomPass> bloom;
  bloom->SetDelegatePass(scene.AO);
  vtkNew<vtkToneMappingPass> toneMapping;
  toneMapping->SetToneMappingType(vtkToneMappingPass::GenericFilmic);
  toneMapping->SetGenericFilmicDefaultPresets();
  toneMapping->SetDelegatePass(bloom);
  return PostFXTest::RunImageTest(argc, argv, scene.Renderer, toneMapping);
}
