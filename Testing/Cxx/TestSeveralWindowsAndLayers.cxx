// PostFX in several places at once gives the picture it gives alone. The
// default scene through Crytek SSAO under MipChain bloom, 160x120, alone in an
// offscreen window, is the reference. Then:
// 1. three windows, each with its own scene and chain, rendered interleaved
//    for three rounds: two offscreen, one on screen with a
//    vtkRenderWindowInteractor (initialized, not started);
// 2. two renderers side by side in one 320x120 window, each with its chain;
// 3. layered renderers: the scene on layer 0, a green unlit sphere on layer 1
//    drawn by VTK alone, then by its own SSAO, then by its own vtkPostFXPass.
// Bounds: every occlusion equals the reference within 1e-6 (max abs
// difference); window pixels within 1/255 of the reference wherever the
// layer-1 sphere is not; the sphere itself is green; no GL error anywhere.
#include "PostFXTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace
{
constexpr int Width = 160;
constexpr int Height = 120;
constexpr double OcclusionBound = 1e-6;
constexpr double PixelBound = 1.0 / 255.0 + 1e-9;

// The default scene under SSAO and bloom; the occlusion is computed every
// frame (no reuse), so each interleaved frame really works in its context.
struct SceneChain
{
  PostFXTest::DefaultSceneWithAO Scene;
  vtkNew<vtkPostFXBloomPass> Bloom;
  SceneChain()
  {
    this->Scene.AO->ReuseUnchangedOcclusionOff();
    this->Bloom->SetDelegatePass(this->Scene.AO);
    this->Scene.Renderer->SetPass(this->Bloom);
  }
  void Release(vtkRenderWindow* window)
  {
    this->Scene.Renderer->SetPass(nullptr);
    this->Bloom->ReleaseGraphicsResources(window);
  }
};

struct Reference
{
  vtkSmartPointer<vtkImageData> Occlusion;
  vtkSmartPointer<vtkImageData> Pixels;
};

// Max abs difference of the pixels (all four channels) of `window`'s region
// x0.. x0 + Width - 1 against the reference, skipping pixels where `skip` is true.
double PixelDifference(vtkImageData* pixels, int x0, vtkImageData* reference,
  const std::function<bool(int, int)>& skip = nullptr)
{
  double worst = 0.0;
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      if (skip && skip(x, y))
      {
        continue;
      }
      for (int c = 0; c < 4; ++c)
      {
        worst = std::max(worst,
          std::abs(pixels->GetScalarComponentAsDouble(x0 + x, y, 0, c) -
            reference->GetScalarComponentAsDouble(x, y, 0, c)));
      }
    }
  }
  return worst;
}

bool SameOcclusion(vtkPostFXSSAOPass* ao, const Reference& reference, const std::string& label)
{
  const double difference =
    PostFXTest::MaxAbsDifference(PostFXTest::Occlusion(ao), reference.Occlusion);
  std::printf("%-34s occlusion max |diff| %g\n", label.c_str(), difference);
  return PostFXTest::Check(
    difference <= OcclusionBound, label + ": occlusion matches one window's");
}

Reference RenderReference()
{
  SceneChain chain;
  vtkSmartPointer<vtkRenderWindow> window =
    PostFXTest::MakeWindow(chain.Scene.Renderer, Width, Height);
  window->Render();
  Reference reference{ PostFXTest::Occlusion(chain.Scene.AO), PostFXTest::ReadWindow(window) };
  const PostFXTest::Statistics s =
    PostFXTest::Measure(reference.Occlusion, 0, 0, Width - 1, Height - 1);
  std::printf("reference: occlusion max %g, mean %g\n", s.Max, s.Mean);
  PostFXTest::CountGLErrors(window, "reference");
  chain.Release(window);
  return reference;
}

bool SeveralWindows(const Reference& reference)
{
  std::vector<std::unique_ptr<SceneChain>> chains;
  std::vector<vtkSmartPointer<vtkRenderWindow>> windows;
  for (int i = 0; i < 3; ++i)
  {
    chains.emplace_back(new SceneChain);
    windows.push_back(PostFXTest::MakeWindow(chains.back()->Scene.Renderer, Width, Height));
  }
  // The third one is an on-screen window with an interactor, as in an application.
  windows[2]->SetOffScreenRendering(0);
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(windows[2]);
  interactor->Initialize();
  const char* const names[] = { "offscreen window A", "offscreen window B", "interactive window" };

  bool ok = true;
  for (int round = 0; round < 3; ++round)
  {
    for (int i = 0; i < 3; ++i)
    {
      windows[i]->Render();
      const std::string label = std::string(names[i]) + ", round " + std::to_string(round + 1);
      ok &= SameOcclusion(chains[i]->Scene.AO, reference, label);
      ok &= PostFXTest::CountGLErrors(windows[i], label) == 0;
    }
  }
  for (int i = 0; i < 3; ++i)
  {
    const double difference =
      PixelDifference(PostFXTest::ReadWindow(windows[i]), 0, reference.Pixels);
    std::printf("%-34s pixels max |diff| %g\n", names[i], difference);
    ok &= PostFXTest::Check(difference <= PixelBound, std::string(names[i]) + ": picture matches");
    chains[i]->Release(windows[i]);
  }
  return ok;
}

bool SideBySideViewports(const Reference& reference)
{
  SceneChain left, right;
  left.Scene.Renderer->SetViewport(0.0, 0.0, 0.5, 1.0);
  right.Scene.Renderer->SetViewport(0.5, 0.0, 1.0, 1.0);
  vtkSmartPointer<vtkRenderWindow> window =
    PostFXTest::MakeWindow(left.Scene.Renderer, 2 * Width, Height);
  window->AddRenderer(right.Scene.Renderer);
  window->Render();
  bool ok = SameOcclusion(left.Scene.AO, reference, "left viewport");
  ok &= SameOcclusion(right.Scene.AO, reference, "right viewport");
  vtkSmartPointer<vtkImageData> pixels = PostFXTest::ReadWindow(window);
  for (int half = 0; half < 2; ++half)
  {
    const double difference = PixelDifference(pixels, half * Width, reference.Pixels);
    std::printf(
      "%-34s pixels max |diff| %g\n", half ? "right viewport" : "left viewport", difference);
    ok &= PostFXTest::Check(difference <= PixelBound, "viewport picture matches");
  }
  ok &= PostFXTest::CountGLErrors(window, "side-by-side viewports") == 0;
  left.Release(window);
  right.Release(window);
  return ok;
}

// A green, unlit sphere seen in the upper left quarter of the window.
vtkSmartPointer<vtkActor> GreenSphere()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(32);
  sphere->SetPhiResolution(16);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.0, 1.0, 0.0);
  actor->GetProperty()->LightingOff();
  return actor.Get();
}

// Layer 0: the scene with its chain; layer 1: the sphere, with `overlayPass`
// (nullptr: VTK's own rendering).
bool Layers(const Reference& reference, vtkRenderPass* overlayPass, const std::string& label)
{
  SceneChain scene;
  vtkNew<vtkRenderer> overlay;
  overlay->SetLayer(1);
  overlay->AddActor(GreenSphere());
  overlay->GetActiveCamera()->SetPosition(2.0, -1.5, 10.0); // sphere at about (40, 90)
  overlay->GetActiveCamera()->SetFocalPoint(2.0, -1.5, 0.0);
  overlay->ResetCameraClippingRange();
  overlay->SetPass(overlayPass);
  vtkSmartPointer<vtkRenderWindow> window =
    PostFXTest::MakeWindow(scene.Scene.Renderer, Width, Height);
  window->SetNumberOfLayers(2);
  window->AddRenderer(overlay);
  window->Render();

  bool ok = SameOcclusion(scene.Scene.AO, reference, label + ", layer 0");
  vtkSmartPointer<vtkImageData> pixels = PostFXTest::ReadWindow(window);
  // The sphere: pure green where it is drawn, the scene wherever it is not.
  auto onSphere = [&pixels](int x, int y) {
    return pixels->GetScalarComponentAsDouble(x, y, 0, 1) > 0.9 &&
      pixels->GetScalarComponentAsDouble(x, y, 0, 0) < 0.1 &&
      pixels->GetScalarComponentAsDouble(x, y, 0, 2) < 0.1;
  };
  int spherePixels = 0;
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      spherePixels += onSphere(x, y) ? 1 : 0;
    }
  }
  // The sphere's silhouette is blended with the scene by neither pass: skip a
  // one-pixel ring around it too.
  auto nearSphere = [&onSphere](int x, int y) {
    for (int dy = -1; dy <= 1; ++dy)
    {
      for (int dx = -1; dx <= 1; ++dx)
      {
        if (x + dx >= 0 && x + dx < Width && y + dy >= 0 && y + dy < Height &&
          onSphere(x + dx, y + dy))
        {
          return true;
        }
      }
    }
    return false;
  };
  const double difference = PixelDifference(pixels, 0, reference.Pixels, nearSphere);
  std::printf(
    "%-34s %d sphere pixels, elsewhere max |diff| %g\n", label.c_str(), spherePixels, difference);
  ok &= PostFXTest::Check(
    spherePixels > 200 && onSphere(40, 90), label + ": the layer-1 sphere is drawn");
  ok &= PostFXTest::Check(difference <= PixelBound, label + ": layer 0 shows through elsewhere");
  ok &= PostFXTest::CountGLErrors(window, label) == 0;
  overlay->SetPass(nullptr);
  if (overlayPass)
  {
    overlayPass->ReleaseGraphicsResources(window);
  }
  scene.Release(window);
  return ok;
}
}

int TestSeveralWindowsAndLayers(int, char*[])
{
  const Reference reference = RenderReference();
  bool ok = SeveralWindows(reference);
  ok &= SideBySideViewports(reference);
  ok &= Layers(reference, nullptr, "layer 1 without PostFX");
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkPostFXSSAOPass> overlayAO;
  overlayAO->SetDelegatePass(steps);
  ok &= Layers(reference, overlayAO, "layer 1 with its own SSAO");
  vtkNew<vtkPostFXPass> overlayPostFX; // SSAO and bloom
  // Nothing on layer 1 is bright enough to glow onto layer 0 (green is 0.72
  // luminance; the default threshold 1 with its soft knee would let some bloom).
  overlayPostFX->GetBloomPass()->SetThreshold(2.0);
  ok &= Layers(reference, overlayPostFX, "layer 1 with its own vtkPostFXPass");
  return ok ? 0 : 1;
}
