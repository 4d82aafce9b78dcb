// Under vtkPostFXPass with AO, bloom on a scene with nothing bright costs
// (almost) nothing: after one frame that found nothing above the threshold,
// the AO's composite is no longer drawn into an image for the bloom (it goes
// straight to the window, and the threshold is tested on the scene color).
// When something turns bright, the next frame blooms again; the picture of a
// skipped frame is the AO-only picture. This is the unfused plan
// (FuseWithAOOff; fused, there is no such image: TestBloomFusedIntoAO).
#include "PostFXTestUtilities.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkPostFXStageTimer.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>

int TestMipChainBloomSkipsCapture(int, char*[])
{
  PostFXTest::DefaultSceneWithAO scene;
  vtkRenderer* renderer = scene.Renderer;
  vtkNew<vtkPostFXPass> postfx;
  postfx->SetScenePass(scene.Steps);
  postfx->GetSSAOPass()->SetRadius(scene.AO->GetRadius());
  vtkPostFXBloomPass* bloom = postfx->GetBloomPass();
  bloom->SetThreshold(5.0); // the lamp (4, 2.6, 1) is below: nothing blooms
  bloom->SetKnee(0.0);
  // The luminance bound would prove this scene dark before any capture: this
  // test is about the GPU's test (the bound: TestBloomLuminanceBound).
  bloom->UseLuminanceBoundOff();
  bloom->FuseWithAOOff();
  vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(renderer, 160, 120);
  bool ok = true;

  postfx->BloomOff();
  renderer->SetPass(postfx);
  window->Render();
  vtkSmartPointer<vtkImageData> aoOnly = PostFXTest::ReadWindow(window);

  postfx->BloomOn();
  // Frames in which the bloom read an image of the AO's composite (its capture stage ran).
  int imageCaptures = 0;
  auto render = [&]() {
    vtkPostFXStageTimer::Reset();
    window->Render();
    for (const vtkPostFXStageTimer::Stage& stage : vtkPostFXStageTimer::GetStages())
    {
      imageCaptures += stage.Name == "bloom.capture" ? 1 : 0;
    }
  };
  auto captures = [&]() { return imageCaptures; };
  render(); // frame 1: no answer yet, captures
  bloom->CollectStatistics();
  const int afterFirst = captures();
  render(); // frame 2: frame 1 said nothing is bright
  render(); // frame 3
  bloom->CollectStatistics();
  std::cout << "captures after frames 1, 3: " << afterFirst << ", " << captures() << "; chains "
            << bloom->GetStatistics().SkippedChains << " skipped of "
            << bloom->GetStatistics().CountedChains << "\n";
  ok &= PostFXTest::Check(afterFirst == 1, "the first frame captures");
  ok &= PostFXTest::Check(captures() == 1, "dark frames after it are not captured");
  ok &= PostFXTest::Check(
    bloom->GetStatistics().SkippedChains == bloom->GetStatistics().CountedChains, "and nothing bloomed");
  vtkSmartPointer<vtkImageData> skipped = PostFXTest::ReadWindow(window);
  double worst = 0.0;
  for (vtkIdType i = 0; i < 160 * 120; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      worst = std::max(worst,
        std::abs(skipped->GetPointData()->GetScalars()->GetComponent(i, c) -
          aoOnly->GetPointData()->GetScalars()->GetComponent(i, c)));
    }
  }
  ok &= PostFXTest::Check(worst == 0.0, "a skipped frame is the AO-only picture");

  bloom->SetThreshold(1.0); // now the lamp is bright
  render();         // this frame still skips, and finds bright light
  bloom->CollectStatistics();
  render(); // so this one captures and blooms
  bloom->CollectStatistics();
  std::cout << "after the lamp turned bright: captures " << captures() << ", chains "
            << bloom->GetStatistics().SkippedChains << " skipped of "
            << bloom->GetStatistics().CountedChains << "\n";
  ok &= PostFXTest::Check(captures() == 2, "bright light is captured again the next frame");
  ok &= PostFXTest::Check(
    bloom->GetStatistics().CountedChains - bloom->GetStatistics().SkippedChains >= 1, "and blooms");
  ok &= PostFXTest::CountGLErrors(window, "after rendering") == 0;
  renderer->SetPass(nullptr);
  postfx->ReleaseGraphicsResources(window);
  return ok ? 0 : 1;
}
