// The G-buffer holds what its readers ask for (vtkPostFXGBufferPass::InputBits),
// and a chain of PostFX effects shares one scene capture:
// 1. DepthOnly AO alone: view depth, no normal target.
// 2. Bloom alone: color only, no geometry target at all.
// 3. Horizon AO under bloom: bloom's scene G-buffer is the AO's, which holds
//    the normals; bloom's own G-buffer holds the color only.
// 4. Bloom under Horizon AO: the request goes down, bloom's G-buffer captures
//    the normals the AO reads; rendered alone next, bloom drops them (a
//    request holds for one frame).
// 5. Bloom over FXAA over AO: a VTK pass in between passes no request; each
//    effect captures its own inputs, with no GL error.
// 6. Changing the AO method re-allocates per mask: Crytek adds the normal
//    target, DepthOnly releases it again; back to Crytek, the mapper shaders
//    write normals again (the same occlusion as the first time).
#include "PostFXTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLFXAAPass.h"
#include "vtkPointData.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>

namespace
{
// Which targets a G-buffer holds after a frame, as InputBits.
int Targets(vtkPostFXGBufferPass* gbuffer)
{
  return (gbuffer->GetColorTexture() && gbuffer->GetDepthTexture() ? vtkPostFXGBufferPass::Color
                                                                   : 0) |
    (gbuffer->GetNormalTexture() ? vtkPostFXGBufferPass::Normals : 0) |
    (gbuffer->GetViewDepthTexture() ? vtkPostFXGBufferPass::ViewDepth : 0);
}

bool HasTargets(vtkPostFXGBufferPass* gbuffer, int expected, const std::string& what)
{
  const int targets = Targets(gbuffer);
  std::cout << what << ": " << vtkPostFXGBufferPass::GetInputsAsString(targets) << "\n";
  return PostFXTest::Check(
    targets == expected, what + " holds " + vtkPostFXGBufferPass::GetInputsAsString(expected));
}

// `outer` reads the scene from `inner`'s G-buffer, which holds `sceneTargets`;
// the outer one, over another effect, holds the color alone.
bool ReadsSceneOf(
  vtkPostFXEffectPass* outer, vtkPostFXEffectPass* inner, int sceneTargets, const std::string& what)
{
  bool ok = PostFXTest::Check(
    outer->GetSceneGBuffer() == inner->GetGBuffer(), what + ": one scene G-buffer, the inner one");
  ok &= HasTargets(inner->GetGBuffer(), sceneTargets, what + ", the inner G-buffer");
  return ok &&
    HasTargets(outer->GetGBuffer(), vtkPostFXGBufferPass::Color, what + ", the outer G-buffer");
}
}

int TestGBufferInputs(int, char*[])
{
  const int color = vtkPostFXGBufferPass::Color;
  const int depth = color | vtkPostFXGBufferPass::ViewDepth;
  const int all = depth | vtkPostFXGBufferPass::Normals;
  PostFXTest::DefaultSceneWithAO scene;
  vtkRenderer* renderer = scene.Renderer;
  vtkPostFXSSAOPass* ao = scene.AO;
  vtkNew<vtkPostFXBloomPass> bloom;
  vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(renderer, 160, 120);
  bool ok = true;

  // 1.
  ao->SetMethodToDepthOnly();
  ok &= PostFXTest::Check(ao->GetInputs() == depth, "DepthOnly reads color and view depth");
  renderer->SetPass(ao);
  window->Render();
  ok &= HasTargets(ao->GetGBuffer(), depth, "DepthOnly's G-buffer");

  // 2.
  bloom->SetDelegatePass(scene.Steps);
  ok &= PostFXTest::Check(bloom->GetInputs() == color, "bloom reads the color only");
  renderer->SetPass(bloom);
  window->Render();
  ok &= HasTargets(bloom->GetGBuffer(), color, "bloom's G-buffer");

  // 3.
  ao->SetMethodToHorizon();
  bloom->SetDelegatePass(ao);
  window->Render();
  ok &= ReadsSceneOf(bloom, ao, all, "bloom over Horizon");

  // 4.
  bloom->SetDelegatePass(scene.Steps);
  ao->SetDelegatePass(bloom);
  renderer->SetPass(ao);
  window->Render();
  ok &= ReadsSceneOf(ao, bloom, all, "Horizon over bloom");
  renderer->SetPass(bloom);
  window->Render();
  ok &= HasTargets(bloom->GetGBuffer(), color, "bloom's G-buffer alone again");

  // 5.
  ao->SetDelegatePass(scene.Steps);
  vtkNew<vtkOpenGLFXAAPass> fxaa;
  fxaa->SetDelegatePass(ao);
  bloom->SetDelegatePass(fxaa);
  window->Render();
  ok &= PostFXTest::Check(
    bloom->GetSceneGBuffer() == bloom->GetGBuffer(), "over a VTK pass, bloom captures for itself");
  ok &= HasTargets(bloom->GetGBuffer(), color, "bloom's G-buffer over FXAA");
  ok &= HasTargets(ao->GetGBuffer(), all, "Horizon's G-buffer under FXAA");

  // 6.
  renderer->SetPass(ao);
  ao->SetMethodToCrytek();
  window->Render();
  ok &= HasTargets(ao->GetGBuffer(), all, "Crytek's G-buffer");
  vtkNew<vtkImageData> first, again;
  ao->ReadOcclusion(first);
  const int created = ao->GetGBuffer()->GetNumberOfTargetCreations();
  ao->SetMethodToDepthOnly();
  window->Render();
  ok &= HasTargets(ao->GetGBuffer(), depth, "DepthOnly's G-buffer after Crytek");
  ok &= PostFXTest::Check(ao->GetGBuffer()->GetNumberOfTargetCreations() == created,
    "dropping the normals creates nothing");
  ao->SetMethodToCrytek();
  window->Render();
  ao->ReadOcclusion(again);
  double largest = 0.0, difference = 0.0;
  vtkDataArray* a = first->GetPointData()->GetScalars();
  vtkDataArray* b = again->GetPointData()->GetScalars();
  for (vtkIdType i = 0; a && b && i < std::min(a->GetNumberOfTuples(), b->GetNumberOfTuples()); ++i)
  {
    largest = std::max(largest, a->GetTuple1(i));
    difference = std::max(difference, std::abs(a->GetTuple1(i) - b->GetTuple1(i)));
  }
  std::cout << "Crytek again: largest occlusion " << largest << ", largest change " << difference
            << "\n";
  ok &= PostFXTest::Check(
    a && b && largest > 0.1 && difference == 0.0, "back to Crytek, the normals are captured again");

  ok &= PostFXTest::CountGLErrors(window, "after rendering") == 0;
  renderer->SetPass(nullptr);
  bloom->ReleaseGraphicsResources(window);
  ao->ReleaseGraphicsResources(window);
  return ok ? 0 : 1;
}
