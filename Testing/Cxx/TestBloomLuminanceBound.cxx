// Bloom's luminance bound (vtkPostFXLuminanceBound, UseLuminanceBound):
// 1. Sound: on scenes that stress each term (the default scene, a specular
//    sphere under a strong light, an unlit HDR color, edges and scalars, a
//    gradient background, a back-face property) no pixel of the captured HDR
//    scene color is brighter than the bound; where the bound is exact (unlit
//    colors, the background) it is within 1% of the brightest pixel, so the test
//    would see a bound that misreads VTK's shading.
// 2. Used: with the threshold above the bound, bloom does nothing (no capture,
//    no test: the plain or AO-only picture exactly), alone and with AO under
//    vtkPostFXPass;
//    lowered below it, the first frame blooms (no frame of lag).
// 3. Not claimed where it cannot hold: a volume, a delegate that draws
//    without props, UseLuminanceBound off.
#include "PostFXBloomTest.h"

#include "vtkActor.h"
#include "vtkElevationFilter.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXLuminanceBound.h"
#include "vtkPostFXPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkSphereSource.h"
#include "vtkVolume.h"

#include "PostFXDemoScene.h"

#include <cmath>
#include <functional>
#include <limits>

namespace
{
const int Size = 128;

vtkSmartPointer<vtkActor> AddActor(vtkRenderer* renderer, vtkAlgorithm* source)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  return actor.Get();
}

// The brightest luminance of the scene color, captured at RGBA16F by a
// pass-through PostFX pass (seed bloom of strength 0) over the scene's steps.
double BrightestCapturedLuminance(vtkRenderer* renderer)
{
  vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(renderer, Size, Size);
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkPostFXBloomPass> capture;
  capture->SetMethodToSeed();
  capture->SetStrength(0.0);
  capture->SetDelegatePass(steps);
  renderer->SetPass(capture);
  renderer->ResetCameraClippingRange();
  window->Render();
  const std::vector<float> pixels = PostFXTest::CapturedColor(capture);
  renderer->SetPass(nullptr);
  capture->ReleaseGraphicsResources(window);
  double brightest = 0.0;
  for (size_t i = 0; i < pixels.size(); i += 4)
  {
    const double rgb[3] = { pixels[i], pixels[i + 1], pixels[i + 2] };
    brightest = std::max(brightest, vtkPostFXLuminanceBound::Luminance(rgb));
  }
  return brightest;
}

double BoundOf(vtkRenderer* renderer)
{
  vtkPropCollection* props = renderer->GetViewProps();
  std::vector<vtkProp*> list;
  props->InitTraversal();
  while (vtkProp* prop = props->GetNextProp())
  {
    list.push_back(prop);
  }
  return vtkPostFXLuminanceBound::Compute(renderer, list.data(), static_cast<int>(list.size()));
}

struct BoundCase
{
  const char* Name;
  bool Exact; // the bound should be reached (to 1%)
  std::function<void(vtkRenderer*)> Build;
};

bool CheckBound(const BoundCase& c)
{
  vtkNew<vtkRenderer> renderer;
  c.Build(renderer);
  const double brightest = BrightestCapturedLuminance(renderer);
  const double bound = BoundOf(renderer);
  std::cout << c.Name << ": brightest " << brightest << ", bound " << bound << "\n";
  bool ok = PostFXTest::Check(std::isfinite(bound), std::string(c.Name) + ": a finite bound");
  ok &= PostFXTest::Check(
    brightest <= bound * 1.001 + 1e-3, std::string(c.Name) + ": no pixel above the bound");
  if (c.Exact)
  {
    ok &= PostFXTest::Check(
      brightest >= 0.99 * bound, std::string(c.Name) + ": the bound is reached (VTK's formula)");
  }
  return ok;
}

std::vector<BoundCase> BoundCases()
{
  std::vector<BoundCase> cases;
  cases.push_back({ "default scene", false,
    [](vtkRenderer* r) { PostFXDemo::BuildDefaultScene(r); } });
  cases.push_back({ "specular sphere, strong light", false, [](vtkRenderer* r) {
                     vtkNew<vtkSphereSource> sphere;
                     sphere->SetThetaResolution(64);
                     sphere->SetPhiResolution(64);
                     vtkProperty* p = AddActor(r, sphere)->GetProperty();
                     p->SetColor(0.9, 0.9, 0.9);
                     p->SetAmbient(0.2);
                     p->SetDiffuse(0.8);
                     p->SetSpecular(1.0);
                     p->SetSpecularPower(5.0);
                     vtkNew<vtkLight> light;
                     light->SetLightTypeToHeadlight();
                     light->SetIntensity(2.5);
                     r->AddLight(light);
                   } });
  cases.push_back({ "unlit HDR color", true, [](vtkRenderer* r) {
                     vtkNew<vtkPlaneSource> plane;
                     vtkProperty* p = AddActor(r, plane)->GetProperty();
                     p->LightingOff();
                     p->SetColor(3.0, 1.5, 0.5);
                     p->SetAmbient(0.5);
                     p->SetDiffuse(1.0);
                   } });
  cases.push_back({ "scalars and bright edges", false, [](vtkRenderer* r) {
                     vtkNew<vtkSphereSource> sphere;
                     vtkNew<vtkElevationFilter> elevation;
                     elevation->SetInputConnection(sphere->GetOutputPort());
                     elevation->SetLowPoint(0, -0.5, 0);
                     elevation->SetHighPoint(0, 0.5, 0);
                     vtkSmartPointer<vtkActor> actor = AddActor(r, elevation);
                     actor->GetMapper()->ScalarVisibilityOn();
                     actor->GetProperty()->EdgeVisibilityOn();
                     actor->GetProperty()->SetEdgeColor(2.0, 2.0, 2.0);
                     actor->GetProperty()->SetLineWidth(2.0);
                   } });
  cases.push_back({ "bright background", true, [](vtkRenderer* r) {
                     vtkNew<vtkSphereSource> sphere;
                     AddActor(r, sphere)->GetProperty()->SetColor(0.2, 0.2, 0.2);
                     r->SetBackground(1.5, 1.2, 1.0);
                   } });
  cases.push_back({ "gradient background", false, [](vtkRenderer* r) {
                     vtkNew<vtkSphereSource> sphere;
                     AddActor(r, sphere)->GetProperty()->SetColor(0.2, 0.2, 0.2);
                     r->GradientBackgroundOn();
                     r->SetBackground(0.1, 0.1, 0.1);
                     r->SetBackground2(1.5, 1.2, 1.0);
                   } });
  cases.push_back({ "bright back faces", false, [](vtkRenderer* r) {
                     vtkNew<vtkPlaneSource> plane;
                     vtkSmartPointer<vtkActor> actor = AddActor(r, plane);
                     actor->GetProperty()->SetColor(0.3, 0.3, 0.3);
                     vtkNew<vtkProperty> back;
                     back->SetColor(2.0, 2.0, 2.0);
                     back->SetAmbient(0.5);
                     actor->SetBackfaceProperty(back);
                     actor->RotateY(160); // its back faces the camera
                   } });
  return cases;
}

bool Same(vtkImageData* a, vtkImageData* b)
{
  return PostFXTest::MaxAbsDifference(a, b) == 0.0;
}
}

int TestBloomLuminanceBound(int, char*[])
{
  bool ok = true;
  for (const BoundCase& c : BoundCases())
  {
    ok &= CheckBound(c);
  }

  // 2. The default scene's bound lies between 1 and 5: threshold 5 proves it dark.
  PostFXTest::DefaultSceneWithAO scene;
  vtkRenderer* renderer = scene.Renderer;
  vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(renderer, 160, 120);
  renderer->SetPass(scene.Steps);
  window->Render();
  vtkSmartPointer<vtkImageData> plain = PostFXTest::ReadWindow(window);
  renderer->SetPass(scene.AO);
  window->Render();
  vtkSmartPointer<vtkImageData> aoOnly = PostFXTest::ReadWindow(window);

  for (bool overAO : { false, true })
  {
    const std::string chain = overAO ? "with AO under vtkPostFXPass" : "over the scene";
    // Alone: a bloom pass over the scene; with AO: vtkPostFXPass, both effects on.
    auto makePass = [&](vtkPostFXBloomPass*& bloom) -> vtkSmartPointer<vtkRenderPass> {
      if (!overAO)
      {
        auto alone = vtkSmartPointer<vtkPostFXBloomPass>::New();
        alone->SetDelegatePass(scene.Steps);
        bloom = alone;
        return alone;
      }
      auto postfx = vtkSmartPointer<vtkPostFXPass>::New();
      postfx->SetScenePass(scene.Steps);
      postfx->GetSSAOPass()->SetRadius(scene.AO->GetRadius());
      bloom = postfx->GetBloomPass();
      return postfx;
    };
    auto aoCaptures = [](vtkRenderPass* pass) {
      auto* postfx = vtkPostFXPass::SafeDownCast(pass);
      return postfx ? postfx->GetGBuffer()->GetStatistics().Captures : 0;
    };
    vtkPostFXBloomPass* bloom = nullptr;
    vtkSmartPointer<vtkRenderPass> pass = makePass(bloom);
    bloom->SetThreshold(5.0);
    bloom->SetKnee(0.0);
    renderer->SetPass(pass);
    window->Render();
    window->Render();
    bloom->CollectStatistics();
    vtkSmartPointer<vtkImageData> dark = PostFXTest::ReadWindow(window);
    std::cout << chain << ": bound " << bloom->GetStatistics().LastLuminanceBound << ", dark frames "
              << bloom->GetStatistics().FramesDarkByBound << ", bloom captures "
              << bloom->GetGBuffer()->GetStatistics().Captures << ", AO captures "
              << aoCaptures(pass) << ", tests " << bloom->GetStatistics().CountedChains << "\n";
    ok &= PostFXTest::Check(bloom->GetStatistics().LastLuminanceBound > 1.0 &&
        bloom->GetStatistics().LastLuminanceBound < 5.0,
      chain + ": the default scene's bound lies between 1 and 5");
    ok &= PostFXTest::Check(bloom->GetStatistics().FramesDarkByBound == 2, chain + ": both frames dark");
    ok &= PostFXTest::Check(bloom->GetGBuffer()->GetStatistics().Captures == 0 &&
        aoCaptures(pass) == (overAO ? 2 : 0) && bloom->GetStatistics().CountedChains == 0 &&
        bloom->GetStatistics().FusedFrames == 0,
      chain + ": no capture but the AO's, no test, no fused chain");
    ok &= PostFXTest::Check(Same(dark, overAO ? aoOnly : plain), chain + ": the picture without bloom");

    // The threshold lowered under the lamp: the very next frame blooms, as a
    // pass that never used the bound does after two frames.
    bloom->SetThreshold(1.0);
    bloom->SetKnee(0.5);
    window->Render();
    vtkSmartPointer<vtkImageData> first = PostFXTest::ReadWindow(window);
    vtkPostFXBloomPass* reference = nullptr;
    vtkSmartPointer<vtkRenderPass> referencePass = makePass(reference);
    reference->UseLuminanceBoundOff();
    renderer->SetPass(referencePass);
    window->Render();
    window->Render();
    vtkSmartPointer<vtkImageData> settled = PostFXTest::ReadWindow(window);
    ok &= PostFXTest::Check(!Same(first, overAO ? aoOnly : plain) && Same(first, settled),
      chain + ": a bright frame after dark ones blooms at once");
    ok &= PostFXTest::Check(reference->GetStatistics().FramesDarkByBound == 0,
      chain + ": UseLuminanceBound off claims nothing");
    renderer->SetPass(nullptr);
    pass->ReleaseGraphicsResources(window);
    referencePass->ReleaseGraphicsResources(window);
  }

  // 3. No claim where the bound cannot hold.
  {
    const double bounds[6] = { -0.2, 0.2, 0.5, 0.9, -0.2, 0.2 };
    vtkSmartPointer<vtkVolume> volume = PostFXTest::MakeBoxVolume(bounds, 0.05, 0.5, 0.01);
    renderer->AddVolume(volume);
    ok &= PostFXTest::Check(std::isinf(BoundOf(renderer)), "a volume: no bound");
    renderer->RemoveVolume(volume);
    ok &= PostFXTest::Check(std::isfinite(BoundOf(renderer)), "without it: a bound again");
  }
  {
    vtkNew<PostFXTest::PatternPass> pattern; // draws without props
    vtkNew<vtkPostFXBloomPass> bloom;
    bloom->SetDelegatePass(pattern);
    bloom->SetThreshold(5.0);
    renderer->SetPass(bloom);
    window->Render();
    ok &= PostFXTest::Check(std::isinf(bloom->GetStatistics().LastLuminanceBound) &&
        bloom->GetStatistics().FramesDarkByBound == 0,
      "a delegate that draws without props: no bound");
    renderer->SetPass(nullptr);
    bloom->ReleaseGraphicsResources(window);
  }
  renderer->SetPass(nullptr);
  scene.AO->ReleaseGraphicsResources(window);
  ok &= PostFXTest::Check(PostFXTest::CountGLErrors(window, "after the bound tests") == 0, "no GL error");
  return ok ? 0 : 1;
}
