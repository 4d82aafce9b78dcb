// Bad parameters never make a bad frame. The default scene through the usual
// chain (SSAO under MipChain bloom, then the seed bloom), 160x120, with every
// numeric setting of both passes given, in turn: NaN (ignored, one warning per
// pass), -Inf, 0 and +Inf (clamped to the documented ends of their ranges),
// and -1 and 1e300. Each frame must have no GL error, a finite occlusion in
// [0, 1], a finite HDR picture (read back from an outer capture) and a window
// that is not black (mean brightness > 0.05; the background alone is 0.12).
// Also the facade with both effects off (the plain scene) and a null scene pass
// (the default one is restored).
#include "PostFXTestUtilities.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderWindow.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace
{
constexpr int Width = 160;
constexpr int Height = 120;
constexpr double MinimumBrightness = 0.05;

// Every numeric setting of the SSAO and bloom passes to `value`.
void SetEverything(vtkPostFXSSAOPass* ao, vtkPostFXBloomPass* bloom, double value)
{
  ao->SetRadius(value);
  ao->SetBias(value);
  ao->SetScale(value);
  ao->SetIntensity(value);
  bloom->SetStrength(value);
  bloom->SetThreshold(value);
  bloom->SetKnee(value);
  bloom->SetRadius(value);
  bloom->SetSeedTapSpacing(value);
}

// Non-finite values in the RGBA16F color of `capture`'s G-buffer.
long NonFiniteColor(vtkPostFXBloomPass* capture)
{
  std::vector<float> pixels(static_cast<size_t>(Width) * Height * 4);
  vtkTextureObject* color = capture->GetGBuffer()->GetColorTexture();
  color->Activate();
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, pixels.data());
  color->Deactivate();
  long count = 0;
  for (float v : pixels)
  {
    count += std::isfinite(v) ? 0 : 1;
  }
  return count;
}

bool CheckFrame(vtkRenderWindow* window, vtkPostFXSSAOPass* ao, vtkPostFXBloomPass* capture,
  const std::string& label)
{
  const PostFXTest::Statistics s =
    PostFXTest::Measure(PostFXTest::Occlusion(ao), 0, 0, Width - 1, Height - 1);
  const long badColor = capture ? NonFiniteColor(capture) : 0;
  const double brightness = PostFXTest::MeanBrightness(window);
  std::printf("%-34s occlusion [%g, %g], %ld + %ld non-finite, brightness %.3f\n", label.c_str(),
    s.Min, s.Max, s.NonFinite, badColor, brightness);
  bool ok = PostFXTest::CountGLErrors(window, label) == 0;
  ok &= PostFXTest::Check(
    s.NonFinite == 0 && s.Min >= 0.0 && s.Max <= 1.0, label + ": finite occlusion");
  ok &= PostFXTest::Check(badColor == 0, label + ": finite HDR picture");
  ok &= PostFXTest::Check(brightness > MinimumBrightness, label + ": not black");
  return ok;
}

bool EffectPasses()
{
  PostFXTest::DefaultSceneWithAO scene;
  vtkNew<vtkPostFXBloomPass> bloom;
  bloom->SetDelegatePass(scene.AO);
  // Holds the chain's HDR output in its float G-buffer: a seed bloom of
  // strength 0 passes its input through unchanged.
  vtkNew<vtkPostFXBloomPass> capture;
  capture->SetMethodToSeed();
  capture->SetStrength(0.0);
  capture->SetDelegatePass(bloom);
  scene.Renderer->SetPass(capture);
  vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(scene.Renderer, Width, Height);

  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::pair<std::string, double>> values = { { "NaN", nan }, { "-Inf", -inf },
    { "0", 0.0 }, { "+Inf", inf }, { "-1", -1.0 }, { "1e300", 1e300 } };
  bool ok = true;
  PostFXTest::MessageCounter messages;
  for (const auto& value : values)
  {
    for (int method : { vtkPostFXSSAOPass::Crytek, vtkPostFXSSAOPass::Horizon })
    {
      for (int bloomMethod : { vtkPostFXBloomPass::MipChain, vtkPostFXBloomPass::Seed })
      {
        scene.AO->SetMethod(method);
        bloom->SetMethod(bloomMethod);
        SetEverything(scene.AO, bloom, value.second);
        window->Render();
        ok &= CheckFrame(window, scene.AO, capture,
          "all settings " + value.first + ", " + vtkPostFXSSAOPass::GetMethodName(method) +
            (bloomMethod == vtkPostFXBloomPass::Seed ? ", seed" : ", mip chain"));
      }
    }
  }
  // NaN: one warning from each of the two passes (ignored values, once per
  // pass); radius 0 (from -Inf, 0, -1): the SSAO's one "no effect" warning.
  std::printf("warnings: %d, errors: %d\n", messages.GetWarnings(), messages.GetErrors());
  ok &= PostFXTest::Check(messages.GetWarnings() == 3 && messages.GetErrors() == 0,
    "three warnings (NaN from each pass, radius 0), no error");
  scene.Renderer->SetPass(nullptr);
  capture->ReleaseGraphicsResources(window);
  return ok;
}

bool Facade()
{
  PostFXTest::DefaultSceneWithAO scene; // only its scene: the facade has its own AO
  vtkNew<vtkPostFXPass> postfx;
  postfx->GetSSAOPass()->SetRadius(0.6);
  scene.Renderer->SetPass(postfx);
  vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(scene.Renderer, Width, Height);
  window->Render();
  const double withEffects = PostFXTest::MeanBrightness(window);
  postfx->AmbientOcclusionOff();
  postfx->BloomOff();
  postfx->SetScenePass(nullptr);
  window->Render();
  const double plain = PostFXTest::MeanBrightness(window);
  std::printf("facade: brightness %.3f with both effects, %.3f with none\n", withEffects, plain);
  bool ok = PostFXTest::CountGLErrors(window, "facade") == 0;
  ok &=
    PostFXTest::Check(postfx->GetScenePass() != nullptr, "a null scene pass restores the default");
  ok &= PostFXTest::Check(plain > MinimumBrightness, "both effects off: the plain scene");
  ok &= PostFXTest::Check(postfx->GetNumberOfRenderedProps() > 0, "both effects off: props drawn");
  scene.Renderer->SetPass(nullptr);
  postfx->ReleaseGraphicsResources(window);
  return ok;
}
}

int TestBadParametersStillRender(int, char*[])
{
  bool ok = EffectPasses();
  ok &= Facade();
  return ok ? 0 : 1;
}
