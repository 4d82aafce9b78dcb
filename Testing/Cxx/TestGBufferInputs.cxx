// The G-buffer holds what its readers ask for (vtkPostFXGBufferPass::InputBits),
// and vtkPostFXPass captures once for all its effects:
// 1. DepthOnly AO alone: view depth, no normal target.
// 2. Bloom alone: color only, no geometry target at all.
// 3. vtkPostFXPass with Horizon AO and bloom: one capture holds the union (the
//    normals); the effect passes' own G-buffers capture nothing.
// 4. Horizon AO chained over bloom: bloom's G-buffer holds the color only;
//    over an image pass, the AO's G-buffer rebuilds the geometry from the
//    depth bloom writes.
// 5. Bloom over FXAA over AO: each effect captures its own inputs, with no GL
//    error.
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
#include "vtkPostFXPass.h"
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
  vtkNew<vtkPostFXPass> postfx;
  postfx->SetScenePass(scene.Steps);
  postfx->GetSSAOPass()->SetMethodToHorizon();
  postfx->GetSSAOPass()->SetRadius(ao->GetRadius());
  renderer->SetPass(postfx);
  window->Render();
  ok &= HasTargets(postfx->GetGBuffer(), all, "vtkPostFXPass's one G-buffer");
  ok &= PostFXTest::Check(postfx->GetSSAOPass()->GetGBuffer()->GetStatistics().Captures == 0 &&
      postfx->GetBloomPass()->GetGBuffer()->GetStatistics().Captures == 0,
    "under vtkPostFXPass the effect passes capture nothing");
  renderer->SetPass(nullptr);
  postfx->ReleaseGraphicsResources(window);

  // 4.
  ao->SetMethodToHorizon();
  bloom->SetDelegatePass(scene.Steps);
  ao->SetDelegatePass(bloom);
  renderer->SetPass(ao);
  window->Render();
  ok &= HasTargets(bloom->GetGBuffer(), color, "bloom's G-buffer under Horizon");
  ok &= HasTargets(ao->GetGBuffer(), all, "Horizon's G-buffer over bloom");
  ok &= PostFXTest::Check(ao->GetGBuffer()->GetReconstructGeometryFromDepth(),
    "over an image pass the geometry comes from the depth");

  // 5.
  ao->SetDelegatePass(scene.Steps);
  vtkNew<vtkOpenGLFXAAPass> fxaa;
  fxaa->SetDelegatePass(ao);
  bloom->SetDelegatePass(fxaa);
  renderer->SetPass(bloom);
  window->Render();
  ok &= HasTargets(bloom->GetGBuffer(), color, "bloom's G-buffer over FXAA");
  ok &= HasTargets(ao->GetGBuffer(), all, "Horizon's G-buffer under FXAA");
  ok &= PostFXTest::Check(!ao->GetGBuffer()->GetReconstructGeometryFromDepth(),
    "over the scene the mappers write the geometry");

  // 6.
  renderer->SetPass(ao);
  ao->SetMethodToCrytek();
  window->Render();
  ok &= HasTargets(ao->GetGBuffer(), all, "Crytek's G-buffer");
  vtkNew<vtkImageData> first, again;
  ao->ReadOcclusion(first);
  const int created = ao->GetGBuffer()->GetStatistics().TargetCreations;
  ao->SetMethodToDepthOnly();
  window->Render();
  ok &= HasTargets(ao->GetGBuffer(), depth, "DepthOnly's G-buffer after Crytek");
  ok &= PostFXTest::Check(ao->GetGBuffer()->GetStatistics().TargetCreations == created,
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
