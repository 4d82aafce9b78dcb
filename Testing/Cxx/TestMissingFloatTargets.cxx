// A driver without float render targets. ctest runs this test with Mesa told
// to hide them (MESA_EXTENSION_OVERRIDE=-GL_ARB_texture_float, with
// MESA_GL_VERSION_OVERRIDE=3.3 so that VTK still gets its context); it is
// skipped (exit code 125) where that leaves float targets working, e.g. on
// another driver. The default scene through SSAO under MipChain bloom, three
// frames: each pass reports the failed G-buffer once (one error from
// vtkPostFXGBufferPass and one warning that says what to do, per pass, in
// the first frame only), and every frame shows the plain scene: the
// picture VTK draws without any pass, within 1/255, not black.
#include "PostFXTestUtilities.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderWindow.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace
{
constexpr int Width = 160;
constexpr int Height = 120;
constexpr int SkipTest = 125;

// Whether an RGBA16F texture can be rendered to in this context.
bool FloatTargetsWork(vtkRenderWindow* window)
{
  auto* renWin = vtkOpenGLRenderWindow::SafeDownCast(window);
  renWin->Render();
  renWin->MakeCurrent();
  vtkNew<vtkTextureObject> texture;
  texture->SetContext(renWin);
  texture->SetInternalFormat(GL_RGBA16F);
  texture->SetFormat(GL_RGBA);
  texture->SetDataType(GL_HALF_FLOAT);
  texture->Allocate2D(4, 4, 4, VTK_FLOAT);
  vtkNew<vtkOpenGLFramebufferObject> fbo;
  fbo->SetContext(renWin);
  renWin->GetState()->PushFramebufferBindings();
  fbo->Bind();
  fbo->AddColorAttachment(0, texture);
  GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  renWin->GetState()->PopFramebufferBindings();
  fbo->ReleaseGraphicsResources(renWin);
  texture->ReleaseGraphicsResources(renWin);
  while (glGetError() != GL_NO_ERROR)
  {
    // the allocation's own error when float textures are hidden
  }
  return status == GL_FRAMEBUFFER_COMPLETE;
}

int Count(const std::string& text, const std::string& what)
{
  int count = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
  {
    ++count;
  }
  return count;
}

double MaxPixelDifference(vtkImageData* a, vtkImageData* b)
{
  double worst = 0.0;
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      for (int c = 0; c < 3; ++c)
      {
        worst = std::max(worst,
          std::abs(
            a->GetScalarComponentAsDouble(x, y, 0, c) - b->GetScalarComponentAsDouble(x, y, 0, c)));
      }
    }
  }
  return worst;
}
}

int TestMissingFloatTargets(int, char*[])
{
  PostFXTest::DefaultSceneWithAO scene;
  vtkNew<vtkPostFXBloomPass> bloom;
  bloom->SetDelegatePass(scene.AO);
  vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(scene.Renderer, Width, Height);
  if (FloatTargetsWork(window))
  {
    std::printf("float render targets work here: nothing to simulate, test skipped\n");
    return SkipTest;
  }
  window->Render(); // VTK alone: the plain scene
  vtkSmartPointer<vtkImageData> plain = PostFXTest::ReadWindow(window);
  PostFXTest::CountGLErrors(window, "plain scene");

  bool ok = true;
  PostFXTest::MessageCounter messages;
  scene.Renderer->SetPass(bloom);
  int reported = 0;
  for (int frame = 1; frame <= 3; ++frame)
  {
    const std::string before = messages.GetText();
    window->Render();
    const std::string text = messages.GetText().substr(before.size());
    const int gbufferErrors = Count(text, "vtkPostFXGBufferPass (");
    const double difference = MaxPixelDifference(PostFXTest::ReadWindow(window), plain);
    const double brightness = PostFXTest::MeanBrightness(window);
    std::printf(
      "frame %d: %d G-buffer errors, picture max |diff| to the plain scene %g, brightness %.3f, "
      "%d GL errors\n",
      frame, gbufferErrors, difference, brightness,
      PostFXTest::CountGLErrors(window, "fallback frame"));
    // Each pass captures for itself: both G-buffers report in frame 1, nothing after.
    reported += gbufferErrors;
    ok &= PostFXTest::Check(gbufferErrors == (frame == 1 ? 2 : 0), "each pass reports once");
    ok &= PostFXTest::Check(difference <= 1.0 / 255.0 + 1e-9, "the plain scene is drawn");
    ok &= PostFXTest::Check(brightness > 0.05, "not black");
  }
  std::printf("messages: %d errors, %d warnings\n", messages.GetErrors(), messages.GetWarnings());
  ok &= PostFXTest::Check(reported == 2, "the failure is reported once per pass");
  ok &= PostFXTest::Check(
    Count(messages.GetText(), "float render targets") >= 2, "the messages name what is missing");
  ok &= PostFXTest::Check(messages.GetWarnings() == 2, "one warning per pass saying what to do");
  vtkNew<vtkImageData> occlusion;
  ok &= PostFXTest::Check(!scene.AO->ReadOcclusion(occlusion), "no occlusion to read back");
  scene.Renderer->SetPass(nullptr);
  bloom->ReleaseGraphicsResources(window);
  return ok ? 0 : 1;
}
