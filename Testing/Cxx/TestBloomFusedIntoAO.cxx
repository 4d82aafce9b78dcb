// Under vtkPostFXPass, MipChain bloom with full-resolution AO is folded into
// the one composite (FuseWithAO, the default): the same picture as unfused
// (the AO composited into an image, which the bloom reads) to half-float
// rounding, with one capture per frame either way; after a frame with nothing bright the picture is
// exactly the AO-only one and the chain is skipped; in a still view (the AO
// reuses its occlusion) nothing bright stays known without even the
// brightness test, until a light or setting changes; light that turns bright
// blooms from the next frame; half-resolution AO is not fused.
#include "PostFXTestUtilities.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>

namespace
{
// Largest and mean absolute difference over the RGB of two window images.
void Compare(vtkImageData* a, vtkImageData* b, double& worst, double& mean)
{
  vtkDataArray* x = a->GetPointData()->GetScalars();
  vtkDataArray* y = b->GetPointData()->GetScalars();
  worst = 0.0;
  double sum = 0.0;
  for (vtkIdType i = 0; i < x->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double d = std::abs(x->GetComponent(i, c) - y->GetComponent(i, c));
      worst = std::max(worst, d);
      sum += d;
    }
  }
  mean = sum / (3.0 * x->GetNumberOfTuples());
}
}

int TestBloomFusedIntoAO(int, char*[])
{
  PostFXTest::DefaultSceneWithAO scene;
  vtkRenderer* renderer = scene.Renderer;
  vtkNew<vtkPostFXPass> postfx;
  postfx->SetScenePass(scene.Steps);
  vtkPostFXSSAOPass* ao = postfx->GetSSAOPass();
  ao->SetRadius(scene.AO->GetRadius());
  vtkPostFXBloomPass* bloom = postfx->GetBloomPass();
  bloom->SetStrength(2.0); // a clearly visible bloom around the lamp
  vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(renderer, 200, 150);
  renderer->SetPass(postfx);
  bool ok = true;
  int frames = 0;
  auto render = [&]() {
    window->Render();
    ++frames;
  };
  // One capture per frame, fused or not; the effect passes capture nothing.
  auto oneCapturePerFrame = [&]() {
    return postfx->GetGBuffer()->GetStatistics().Captures == frames &&
      bloom->GetGBuffer()->GetStatistics().Captures == 0 && ao->GetGBuffer()->GetStatistics().Captures == 0;
  };

  // Unfused: the reference picture.
  bloom->FuseWithAOOff();
  render();
  render();
  vtkSmartPointer<vtkImageData> unfused = PostFXTest::ReadWindow(window);
  ok &= PostFXTest::Check(oneCapturePerFrame() && bloom->GetStatistics().FusedFrames == 0,
    "unfused: one capture per frame, no fused frame");

  bloom->FuseWithAOOn();
  for (int frame = 0; frame < 3; ++frame)
  {
    render();
  }
  vtkSmartPointer<vtkImageData> fused = PostFXTest::ReadWindow(window);
  ok &= PostFXTest::Check(oneCapturePerFrame() && bloom->GetStatistics().FusedFrames == 3,
    "fused: one capture per frame, three fused frames");
  double worst = 0.0, mean = 0.0;
  Compare(fused, unfused, worst, mean);
  // How much the bloom adds at all, for scale.
  postfx->BloomOff();
  render();
  vtkSmartPointer<vtkImageData> aoOnly = PostFXTest::ReadWindow(window);
  double bloomWorst = 0.0, bloomMean = 0.0;
  Compare(unfused, aoOnly, bloomWorst, bloomMean);
  std::cout << "fused vs unfused: max " << worst << ", mean " << mean << "; the bloom itself: max "
            << bloomWorst << ", mean " << bloomMean << "\n";
  ok &= PostFXTest::Check(bloomWorst > 0.2, "the bloom is visible (the test can see it)");
  ok &= PostFXTest::Check(worst <= 2.0 / 255.0 + 1e-6, "fused = unfused to 2/255");
  ok &= PostFXTest::Check(mean < 0.001, "fused = unfused on average to 0.001");

  // Nothing bright: after the first frame says so, the AO-only picture exactly.
  postfx->BloomOn();
  bloom->SetThreshold(5.0);
  bloom->SetKnee(0.0);
  // The luminance bound would prove this dark on the CPU; this part is about
  // the GPU's test (the bound: TestBloomLuminanceBound).
  bloom->UseLuminanceBoundOff();
  render(); // the last answer was bright: blooms (nothing), tests
  bloom->CollectStatistics();
  render(); // the last answer: nothing bright
  bloom->CollectStatistics();
  vtkSmartPointer<vtkImageData> dark = PostFXTest::ReadWindow(window);
  Compare(dark, aoOnly, worst, mean);
  ok &= PostFXTest::Check(worst == 0.0, "nothing bright: exactly the AO-only picture");
  // The second dark frame is a still view (the AO reuses its occlusion): it
  // skips even the brightness test, which counts as a skipped chain too.
  const int skipped = bloom->GetStatistics().SkippedChains + bloom->GetStatistics().ReusedBrightnessTests;
  // More still dark frames: no brightness test, the AO-only picture.
  render();
  bloom->CollectStatistics();
  const int reusedBefore = bloom->GetStatistics().ReusedBrightnessTests;
  render();
  render();
  vtkSmartPointer<vtkImageData> still = PostFXTest::ReadWindow(window);
  Compare(still, aoOnly, worst, mean);
  std::cout << "still dark frames: reused brightness tests "
            << bloom->GetStatistics().ReusedBrightnessTests - reusedBefore << " of 2\n";
  ok &= PostFXTest::Check(bloom->GetStatistics().ReusedBrightnessTests - reusedBefore == 2,
    "a still dark view runs no brightness test");
  ok &= PostFXTest::Check(worst == 0.0, "and still shows the AO-only picture");
  // A brighter light makes the lamp's surroundings bright: the test runs again.
  renderer->GetLights()->InitTraversal();
  vtkLight* light = renderer->GetLights()->GetNextItem();
  const double intensity = light->GetIntensity();
  light->SetIntensity(intensity * 1.5);
  const int reusedAfter = bloom->GetStatistics().ReusedBrightnessTests;
  render();
  ok &= PostFXTest::Check(
    bloom->GetStatistics().ReusedBrightnessTests == reusedAfter, "a light change runs the test again");
  light->SetIntensity(intensity);
  bloom->SetThreshold(1.0); // the defaults again
  bloom->SetKnee(0.5);
  render(); // still adds nothing, finds the lamp bright
  bloom->CollectStatistics();
  render(); // blooms
  bloom->CollectStatistics();
  vtkSmartPointer<vtkImageData> bright = PostFXTest::ReadWindow(window);
  Compare(bright, fused, worst, mean);
  std::cout << "skipped chains " << skipped << "; bright again vs fused: max " << worst << "\n";
  ok &= PostFXTest::Check(skipped >= 2, "the dark frames skipped the chain");
  ok &= PostFXTest::Check(worst == 0.0, "bright again: the fused picture again");
  ok &= PostFXTest::Check(oneCapturePerFrame(), "and still one capture per frame");

  // Half-resolution AO is not fused.
  ao->SetHalfResolution(true);
  const int fusedFrames = bloom->GetStatistics().FusedFrames;
  render();
  ok &= PostFXTest::Check(
    oneCapturePerFrame() && bloom->GetStatistics().FusedFrames == fusedFrames,
    "half resolution: unfused");
  ok &= PostFXTest::CountGLErrors(window, "after rendering") == 0;
  renderer->SetPass(nullptr);
  postfx->ReleaseGraphicsResources(window);
  return ok ? 0 : 1;
}
