// vtkPostFXPass runs the effects that are on: with both on and bloom not fused
// into the AO composite it draws exactly what the hand-built chain (bloom <-
// SSAO <- render steps) draws, fused the same to half-float rounding (2/255),
// and with anti-aliasing on what FXAA <- bloom <- SSAO draws (which differs
// from no FXAA at silhouettes); an effect switched off does no work.
#include "PostFXDemoScene.h"
#include "PostFXTestUtilities.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLFXAAPass.h"
#include "vtkPointData.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>

namespace
{
double MaxDifference(vtkImageData* a, vtkImageData* b)
{
  double worst = 0.0;
  vtkDataArray* x = a->GetPointData()->GetScalars();
  vtkDataArray* y = b->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < x->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      worst = std::max(worst, std::abs(x->GetComponent(i, c) - y->GetComponent(i, c)));
    }
  }
  return worst;
}
}

int TestPostFXPassFacade(int, char*[])
{
  vtkNew<vtkRenderer> renderer;
  const double radius = PostFXDemo::BuildDefaultScene(renderer);
  vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(renderer, 160, 120);
  bool ok = true;

  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkPostFXSSAOPass> ao;
  ao->SetRadius(radius);
  ao->SetDelegatePass(steps);
  vtkNew<vtkPostFXBloomPass> bloom;
  bloom->SetDelegatePass(ao);
  vtkSmartPointer<vtkImageData> byHand = PostFXTest::RenderWith(renderer, window, bloom);
  vtkNew<vtkOpenGLFXAAPass> fxaa;
  fxaa->SetDelegatePass(bloom);
  vtkSmartPointer<vtkImageData> byHandAntiAliased = PostFXTest::RenderWith(renderer, window, fxaa);
  vtkSmartPointer<vtkImageData> plain = PostFXTest::RenderWith(renderer, window, steps);
  renderer->SetPass(nullptr);
  fxaa->ReleaseGraphicsResources(window);

  vtkNew<vtkPostFXPass> postfx;
  postfx->GetSSAOPass()->SetRadius(radius);
  postfx->GetBloomPass()->FuseWithAOOff();
  vtkSmartPointer<vtkImageData> unfused = PostFXTest::RenderWith(renderer, window, postfx);
  postfx->GetBloomPass()->FuseWithAOOn();
  vtkSmartPointer<vtkImageData> facade = PostFXTest::RenderWith(renderer, window, postfx);
  const double same = MaxDifference(byHand, unfused);
  const double fused = MaxDifference(byHand, facade);
  std::cout << "vs hand-built chain: unfused largest difference " << same << ", fused " << fused
            << "\n";
  ok &= PostFXTest::Check(same == 0.0, "unfused, the pass draws the hand-built chain");
  ok &= PostFXTest::Check(fused <= 2.0 / 255.0 + 1e-6, "fused, the same to 2/255");

  postfx->GetBloomPass()->CollectStatistics(); // the last frame with bloom counted
  postfx->AmbientOcclusionOff();
  postfx->BloomOff();
  const int computed = postfx->GetSSAOPass()->GetStatistics().OcclusionComputations;
  const int reused = postfx->GetSSAOPass()->GetStatistics().ReusedOcclusions;
  const int chains = postfx->GetBloomPass()->GetStatistics().CountedChains;
  renderer->GetActiveCamera()->Azimuth(0.0);
  window->Render();
  postfx->GetBloomPass()->CollectStatistics();
  vtkSmartPointer<vtkImageData> off = PostFXTest::ReadWindow(window);
  ok &= PostFXTest::Check(postfx->GetSSAOPass()->GetStatistics().OcclusionComputations == computed &&
      postfx->GetSSAOPass()->GetStatistics().ReusedOcclusions == reused,
    "AO off does no AO work");
  ok &= PostFXTest::Check(
    postfx->GetBloomPass()->GetStatistics().CountedChains == chains, "bloom off does no bloom work");
  const double plainDifference = MaxDifference(off, plain);
  std::cout << "both off vs plain render: largest difference " << plainDifference << "\n";
  ok &= PostFXTest::Check(plainDifference == 0.0, "both off is the plain render");

  postfx->AmbientOcclusionOn();
  postfx->BloomOn();
  postfx->AntiAliasingOn();
  postfx->GetBloomPass()->FuseWithAOOff();
  window->Render();
  vtkSmartPointer<vtkImageData> antiAliased = PostFXTest::ReadWindow(window);
  const double sameAntiAliased = MaxDifference(byHandAntiAliased, antiAliased);
  const double smoothed = MaxDifference(unfused, antiAliased);
  std::cout << "with anti-aliasing: vs the hand-built FXAA chain " << sameAntiAliased
            << ", vs no anti-aliasing " << smoothed << "\n";
  ok &= PostFXTest::Check(sameAntiAliased == 0.0, "anti-aliasing is FXAA last in the chain");
  ok &= PostFXTest::Check(smoothed > 0.05, "FXAA changes the silhouettes");

  ok &= PostFXTest::CountGLErrors(window, "after rendering") == 0;
  renderer->SetPass(nullptr);
  postfx->ReleaseGraphicsResources(window);
  return ok ? 0 : 1;
}
