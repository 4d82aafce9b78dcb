// Window sizes: reports the driver's limits (GL_MAX_TEXTURE_SIZE,
// GL_MAX_VIEWPORT_DIMS, GL_MAX_RENDERBUFFER_SIZE), renders the default scene
// through SSAO under MipChain bloom at 4096x4096 (or the largest square the
// limits allow), one frame per AO method (quality Low), then a storm of 50
// seeded random sizes in a row (1x1, 1-pixel strips and odd sizes included),
// the method changing every frame. Every frame must have: no GL error, AO and bloom
// targets of the window's size, a finite occlusion in [0, 1] and a picture
// that is not black (mean brightness > 0.05; the background alone is 0.12).
#include "PostFXTestUtilities.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderWindow.h"
#include "vtk_glew.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace
{
constexpr double MinimumBrightness = 0.05;

double Seconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Limits
{
  int MaxTexture = 0;
  int MaxViewport[2] = { 0, 0 };
  int MaxRenderbuffer = 0;
};

Limits QueryLimits(vtkRenderWindow* window)
{
  window->Render(); // creates the context
  window->MakeCurrent();
  Limits limits;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &limits.MaxTexture);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, limits.MaxViewport);
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &limits.MaxRenderbuffer);
  return limits;
}

// The default scene through SSAO under MipChain bloom.
struct Chain
{
  PostFXTest::DefaultSceneWithAO Scene;
  vtkNew<vtkPostFXBloomPass> Bloom;
  Chain()
  {
    this->Bloom->SetMethodToMipChain();
    this->Bloom->SetDelegatePass(this->Scene.AO);
    this->Scene.Renderer->SetPass(this->Bloom);
  }
};

// Renders one frame at width x height and checks it; `label` names the frame.
// Returns the seconds the frame took in `seconds` and its mean in `brightness`.
bool RenderAndCheck(vtkRenderWindow* window, Chain& chain, int width, int height,
  const std::string& label, double& seconds, double& brightness)
{
  window->SetSize(width, height);
  const int bloomCaptures = chain.Bloom->GetGBuffer()->GetStatistics().Captures;
  const double start = Seconds();
  window->Render();
  window->WaitForCompletion();
  seconds = Seconds() - start;
  bool ok = PostFXTest::CountGLErrors(window, label) == 0;

  int aoSize[2], bloomSize[2];
  chain.Scene.AO->GetGBuffer()->GetSize(aoSize);
  chain.Bloom->GetGBuffer()->GetSize(bloomSize);
  ok &= PostFXTest::Check(
    aoSize[0] == width && aoSize[1] == height, label + ": AO G-buffer follows the window");
  // After a frame with nothing bright the MipChain bloom does not capture (by
  // design): its targets are then only checked on the frames it captured.
  const bool bloomCaptured = chain.Bloom->GetGBuffer()->GetStatistics().Captures > bloomCaptures;
  ok &= PostFXTest::Check(!bloomCaptured || (bloomSize[0] == width && bloomSize[1] == height),
    label + ": bloom G-buffer follows the window");

  vtkSmartPointer<vtkImageData> occlusion = PostFXTest::Occlusion(chain.Scene.AO);
  int dims[3];
  occlusion->GetDimensions(dims);
  ok &= PostFXTest::Check(
    dims[0] == width && dims[1] == height, label + ": occlusion has the window's size");
  const PostFXTest::Statistics s = PostFXTest::Measure(occlusion, 0, 0, width - 1, height - 1);
  ok &= PostFXTest::Check(
    s.NonFinite == 0 && s.Min >= 0.0 && s.Max <= 1.0, label + ": finite occlusion in [0, 1]");
  brightness = PostFXTest::MeanBrightness(window);
  ok &= PostFXTest::Check(brightness > MinimumBrightness, label + ": picture not black");
  if (!ok)
  {
    std::printf("  %s: brightness %.3f, occlusion [%g, %g], %ld non-finite\n", label.c_str(),
      brightness, s.Min, s.Max, s.NonFinite);
  }
  return ok;
}

// One frame per AO method at side x side; prints the time of each. Quality
// Low keeps Hemisphere and Horizon cheap on a software rasterizer (the sample
// counts change nothing about the targets' sizes).
bool LargeWindow(vtkRenderWindow* window, Chain& chain, int side)
{
  bool ok = true;
  chain.Scene.AO->SetQuality(vtkPostFXSSAOPass::Low);
  for (int method : PostFXTest::AOMethods())
  {
    chain.Scene.AO->SetMethod(method);
    const double start = Seconds();
    double frame = 0.0, brightness = 0.0;
    const char* name = vtkPostFXSSAOPass::GetMethodName(method);
    ok &= RenderAndCheck(
      window, chain, side, side, std::to_string(side) + "^2 " + name, frame, brightness);
    std::printf("%dx%d %-10s frame %5.2f s, with the checks %5.2f s, brightness %.3f\n", side, side,
      name, frame, Seconds() - start, brightness);
  }
  chain.Scene.AO->SetQuality(vtkPostFXSSAOPass::High);
  return ok;
}

// 50 sizes: the degenerate ones first, then seeded random ones up to 640.
std::vector<std::pair<int, int>> StormSizes()
{
  std::vector<std::pair<int, int>> sizes = { { 1, 1 }, { 1, 480 }, { 640, 1 }, { 2, 2 }, { 3, 7 },
    { 173, 97 } };
  std::mt19937 random(20261213u);
  std::uniform_int_distribution<int> side(1, 640);
  while (sizes.size() < 50)
  {
    sizes.emplace_back(side(random), side(random));
  }
  return sizes;
}

bool ResizeStorm(vtkRenderWindow* window, Chain& chain)
{
  bool ok = true;
  int frame = 0;
  double darkest = 1.0;
  const double start = Seconds();
  for (const auto& size : StormSizes())
  {
    const int method = frame % vtkPostFXSSAOPass::GetNumberOfMethods();
    chain.Scene.AO->SetMethod(method);
    const std::string label = "storm frame " + std::to_string(frame) + " (" +
      std::to_string(size.first) + "x" + std::to_string(size.second) + ", " +
      vtkPostFXSSAOPass::GetMethodName(method) + ")";
    double seconds = 0.0, brightness = 0.0;
    ok &= RenderAndCheck(window, chain, size.first, size.second, label, seconds, brightness);
    darkest = std::min(darkest, brightness);
    ++frame;
  }
  std::printf("resize storm: %d frames in %.2f s, %d AO target resizes, darkest frame %.3f\n",
    frame, Seconds() - start, chain.Scene.AO->GetGBuffer()->GetStatistics().TargetResizes, darkest);
  return ok;
}
}

int TestWindowSizesAndResizeStorm(int, char*[])
{
  Chain chain;
  vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(chain.Scene.Renderer, 64, 64);
  const Limits limits = QueryLimits(window);
  std::printf("GL_MAX_TEXTURE_SIZE %d, GL_MAX_VIEWPORT_DIMS %d x %d, GL_MAX_RENDERBUFFER_SIZE %d\n",
    limits.MaxTexture, limits.MaxViewport[0], limits.MaxViewport[1], limits.MaxRenderbuffer);
  const int side = std::min({ 4096, limits.MaxTexture, limits.MaxViewport[0], limits.MaxViewport[1],
    limits.MaxRenderbuffer });
  bool ok = PostFXTest::Check(side >= 1024, "the driver allows at least 1024x1024");

  ok &= LargeWindow(window, chain, side);
  ok &= ResizeStorm(window, chain);

  chain.Scene.Renderer->SetPass(nullptr);
  chain.Bloom->ReleaseGraphicsResources(window);
  return ok ? 0 : 1;
}
