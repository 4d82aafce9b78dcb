// SSAO together with VTK's translucency, multisampling and FXAA, on the
// default scene at 160x120 (reference: the opaque scene, plain chain).
// 1. Depth peeling on, nothing translucent, both ways VTK offers it (the
//    renderer's SetUseDepthPeeling(1), which a pass chain ignores; a
//    vtkDualDepthPeelingPass as the render steps' translucent pass): occlusion
//    within 1e-4 of the reference, pixels within 1/255.
// 2. A translucent plane (opacity 0.4) in front of the left of the scene, with
//    plain blending and both kinds of peeling, each AO method. Documented
//    behaviour (vtkPostFXSSAOPass.h): the occlusion is that of the opaque
//    geometry alone (within 1e-4), and the picture is VTK's own picture of the
//    scene with the plane, darkened by that occlusion: |PostFX - VTK x (1 -
//    occlusion)| <= 2/255 per channel (channels VTK saturates are skipped).
// 3. MSAA: SetMultiSamples(8) against 0: occlusion within 1e-4, pixels within
//    1/255 (PostFX captures into single-sample targets, so MSAA neither helps
//    nor harms the AO; the output quad covers whole pixels).
// 4. vtkOpenGLFXAAPass over SSAO: not black (mean red > 0.05), mean
//    |difference| to the reference <= 0.01 (FXAA only softens edges).
// 5. DepthOnly with MSAA 8, dual depth peeling and the plane at once: not black.
// No GL error anywhere.
//
// Every AO method is asserted in every case: translucent fragments (drawn
// without depth writes) leave the G-buffer's geometry targets alone, shaders
// shared with vtkDualDepthPeelingPass get no geometry writes, and its final
// blend runs with the geometry targets closed (vtkPostFXGBufferPass). (These
// were measured limits before: errors up to 0.86.) Known limit, measured and
// printed but not asserted: FXAA on a multisampled window is black with or
// without PostFX (VTK 9.1).
#include "PostFXTestUtilities.h"

#include "vtkActor.h"
#include "vtkDualDepthPeelingPass.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLFXAAPass.h"
#include "vtkPlaneSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTranslucentPass.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace
{
constexpr int Width = 160;
constexpr int Height = 120;
// Mesa 25's llvmpipe (Debian 13) renders the same scene twice with the
// occlusion up to 8e-6 apart (same depth; one AO texel, spread by the blur):
// 1e-4 is above that and far below the G-buffer damage this test catches (0.86).
constexpr double OcclusionBound = 1e-4;
constexpr double PixelBound = 1.0 / 255.0 + 1e-9;
constexpr double DarkenedBound = 2.0 / 255.0 + 1e-9;

enum class Peeling
{
  None,
  RendererFlag,    // renderer->SetUseDepthPeeling(1)
  DualDepthPeeling // a vtkDualDepthPeelingPass as the translucent step
};
const char* const PeelingNames[] = { "no peeling", "SetUseDepthPeeling(1)",
  "vtkDualDepthPeelingPass" };

struct Setup
{
  int Method = vtkPostFXSSAOPass::Crytek;
  Peeling Peel = Peeling::None;
  bool TranslucentPlane = false;
  int MultiSamples = 0;
  bool FXAA = false;
  bool FXAAOverAO = true; // false: FXAA straight over the render steps
};

struct Frame
{
  vtkSmartPointer<vtkImageData> Occlusion;
  vtkSmartPointer<vtkImageData> Pixels;      // through PostFX
  vtkSmartPointer<vtkImageData> PlainPixels; // VTK alone (no pass), same scene
  int GLErrors = 0;
};

vtkSmartPointer<vtkActor> TranslucentPlane()
{
  // Upright, facing the camera's side of the scene, in front of its left part.
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-5.0, -0.5, 5.0);
  plane->SetPoint1(-0.5, -0.5, 6.0);
  plane->SetPoint2(-5.0, 3.5, 5.0);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.9, 0.95, 1.0);
  actor->GetProperty()->SetOpacity(0.4);
  return actor.Get();
}

Frame Render(const Setup& setup)
{
  PostFXTest::DefaultSceneWithAO scene;
  scene.AO->SetMethod(setup.Method);
  vtkRenderer* renderer = scene.Renderer;
  if (setup.TranslucentPlane)
  {
    renderer->AddActor(TranslucentPlane());
  }
  vtkNew<vtkDualDepthPeelingPass> peeling;
  vtkNew<vtkTranslucentPass> translucent;
  if (setup.Peel == Peeling::RendererFlag)
  {
    renderer->SetUseDepthPeeling(1);
    renderer->SetMaximumNumberOfPeels(8);
    renderer->SetOcclusionRatio(0.0);
  }
  else if (setup.Peel == Peeling::DualDepthPeeling)
  {
    renderer->SetUseDepthPeeling(1); // the plain VTK picture peels too
    peeling->SetTranslucentPass(translucent);
    peeling->SetMaximumNumberOfPeels(8);
    scene.Steps->SetTranslucentPass(peeling);
  }
  vtkNew<vtkOpenGLFXAAPass> fxaa;
  fxaa->SetDelegatePass(scene.AO);
  if (!setup.FXAAOverAO)
  {
    fxaa->SetDelegatePass(scene.Steps); // VTK alone, for comparison
  }
  vtkRenderPass* top = setup.FXAA ? static_cast<vtkRenderPass*>(fxaa) : scene.AO.Get();

  vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(renderer, Width, Height);
  window->SetMultiSamples(setup.MultiSamples);
  window->SetAlphaBitPlanes(1);
  Frame frame;
  window->Render(); // VTK alone
  frame.PlainPixels = PostFXTest::ReadWindow(window);
  renderer->SetPass(top);
  window->Render();
  frame.Occlusion = PostFXTest::Occlusion(scene.AO);
  frame.Pixels = PostFXTest::ReadWindow(window);
  frame.GLErrors = PostFXTest::CountGLErrors(window, "after rendering");
  renderer->SetPass(nullptr);
  top->ReleaseGraphicsResources(window);
  return frame;
}

// Largest |a - b| over the RGB channels of two windows' pixels, and the mean.
void PixelDifference(vtkImageData* a, vtkImageData* b, double& max, double& mean)
{
  max = mean = 0.0;
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double d = std::abs(
          a->GetScalarComponentAsDouble(x, y, 0, c) - b->GetScalarComponentAsDouble(x, y, 0, c));
        max = std::max(max, d);
        mean += d;
      }
    }
  }
  mean /= 3.0 * Width * Height;
}

// Largest |PostFX - VTK x (1 - occlusion)|: the documented composite. Channels
// that VTK's 8-bit picture saturates (the HDR lamp) cannot be predicted.
double DarkenedDifference(const Frame& frame)
{
  double worst = 0.0;
  for (int y = 0; y < Height; ++y)
  {
    for (int x = 0; x < Width; ++x)
    {
      const double accessibility = 1.0 - frame.Occlusion->GetScalarComponentAsDouble(x, y, 0, 0);
      for (int c = 0; c < 3; ++c)
      {
        const double plain = frame.PlainPixels->GetScalarComponentAsDouble(x, y, 0, c);
        if (plain < 254.5 / 255.0)
        {
          worst = std::max(worst,
            std::abs(frame.Pixels->GetScalarComponentAsDouble(x, y, 0, c) - plain * accessibility));
        }
      }
    }
  }
  return worst;
}

// Whether a case is asserted or only measured (see the top: all are now).
bool Asserted(int, Peeling, bool)
{
  return true;
}

bool MatchesReference(
  const Frame& frame, const Frame& reference, const std::string& label, bool asserted = true)
{
  const double occlusion = PostFXTest::MaxAbsDifference(frame.Occlusion, reference.Occlusion);
  double max = 0.0, mean = 0.0;
  PixelDifference(frame.Pixels, reference.Pixels, max, mean);
  std::printf("%-46s occlusion max |diff| %-9g pixels max |diff| %g%s\n", label.c_str(), occlusion,
    max, asserted ? "" : "   (known limit: measured, not asserted)");
  bool ok = PostFXTest::Check(frame.GLErrors == 0, label + ": no GL error");
  if (asserted)
  {
    ok &= PostFXTest::Check(occlusion <= OcclusionBound, label + ": same occlusion");
    ok &= PostFXTest::Check(max <= PixelBound, label + ": same picture");
  }
  return ok;
}

bool PeelingWithoutTranslucency(const Frame& reference, const Frame& depthOnlyReference)
{
  bool ok = true;
  for (Peeling peel : { Peeling::RendererFlag, Peeling::DualDepthPeeling })
  {
    for (int method : { vtkPostFXSSAOPass::Crytek, vtkPostFXSSAOPass::DepthOnly })
    {
      Setup setup;
      setup.Peel = peel;
      setup.Method = method;
      const std::string label = std::string(PeelingNames[static_cast<int>(peel)]) + ", " +
        vtkPostFXSSAOPass::GetMethodName(method) + ", opaque";
      ok &= MatchesReference(Render(setup),
        method == vtkPostFXSSAOPass::DepthOnly ? depthOnlyReference : reference, label,
        Asserted(method, peel, false));
    }
  }
  return ok;
}

bool TranslucentInFront()
{
  bool ok = true;
  for (Peeling peel : { Peeling::None, Peeling::RendererFlag, Peeling::DualDepthPeeling })
  {
    for (int method : PostFXTest::AOMethods())
    {
      Setup opaque;
      opaque.Method = method;
      Setup setup = opaque;
      setup.Peel = peel;
      setup.TranslucentPlane = true;
      const Frame frame = Render(setup);
      const Frame opaqueOnly = Render(opaque);
      const double occlusion = PostFXTest::MaxAbsDifference(frame.Occlusion, opaqueOnly.Occlusion);
      const double darkened = DarkenedDifference(frame);
      double max = 0.0, mean = 0.0;
      PixelDifference(frame.Pixels, opaqueOnly.Pixels, max, mean);
      const bool asserted = Asserted(method, peel, true);
      const std::string label = std::string("plane, ") + PeelingNames[static_cast<int>(peel)] +
        ", " + vtkPostFXSSAOPass::GetMethodName(method);
      const PostFXTest::Statistics s =
        PostFXTest::Measure(frame.Occlusion, 0, 0, Width - 1, Height - 1);
      std::printf(
        "%-46s occlusion vs opaque %-9g |PostFX - VTK x (1-AO)| %-7.4f plane changes %.3f",
        label.c_str(), occlusion, darkened, max);
      std::printf(asserted ? "\n" : "   (known limit: not asserted; %ld NaN)\n", s.NonFinite);
      ok &= PostFXTest::Check(frame.GLErrors == 0, label + ": no GL error");
      if (asserted)
      {
        ok &= PostFXTest::Check(
          s.NonFinite == 0 && s.Min >= 0.0 && s.Max <= 1.0, label + ": finite occlusion");
        ok &= PostFXTest::Check(occlusion <= OcclusionBound, label + ": AO of the opaque geometry");
        ok &=
          PostFXTest::Check(darkened <= DarkenedBound, label + ": VTK's picture darkened by it");
        ok &= PostFXTest::Check(max > 0.1, label + ": the plane is visible");
      }
    }
  }
  return ok;
}

bool Multisampling(const Frame& reference)
{
  Setup setup;
  setup.MultiSamples = 8;
  const Frame frame = Render(setup);
  // VTK's own picture changes at the edges: the window really is multisampled.
  double vtkMax = 0.0, vtkMean = 0.0;
  PixelDifference(frame.PlainPixels, reference.PlainPixels, vtkMax, vtkMean);
  std::printf("VTK alone, MSAA 8 against none: max |diff| %.3f (edges antialiased)\n", vtkMax);
  bool ok = PostFXTest::Check(vtkMax > 0.1, "MSAA is in effect for VTK's own picture");
  return ok && MatchesReference(frame, reference, "SetMultiSamples(8)");
}

// Mean red of the picture (0: black).
double Red(const Frame& frame)
{
  return PostFXTest::Measure(frame.Pixels, 0, 0, Width - 1, Height - 1).Mean;
}

bool FXAA(const Frame& reference)
{
  Setup fxaa;
  fxaa.FXAA = true;
  const Frame frame = Render(fxaa);
  double max = 0.0, mean = 0.0;
  PixelDifference(frame.Pixels, reference.Pixels, max, mean);
  std::printf(
    "%-46s red mean %.3f, mean |diff| to the reference %.4f\n", "FXAA over SSAO", Red(frame), mean);
  bool ok = PostFXTest::Check(Red(frame) > 0.05, "FXAA over SSAO: not black");
  ok &= PostFXTest::Check(mean <= 0.01, "FXAA over SSAO: only edges change");
  ok &= PostFXTest::Check(frame.GLErrors == 0, "FXAA over SSAO: no GL error");

  // On a multisampled window VTK 9.1's FXAA pass draws black here even without
  // PostFX: measured for both, not asserted.
  fxaa.MultiSamples = 8;
  const Frame withMSAA = Render(fxaa);
  fxaa.FXAAOverAO = false;
  const Frame vtkAlone = Render(fxaa);
  std::printf(
    "%-46s red mean %.3f; FXAA without PostFX, MSAA 8: %.3f   (VTK limit: not asserted)\n",
    "FXAA over SSAO, MSAA 8", Red(withMSAA), Red(vtkAlone));
  ok &= PostFXTest::Check(withMSAA.GLErrors == 0, "FXAA with MSAA: no GL error");
  return ok;
}

// DepthOnly (asserted everywhere), MSAA 8, dual depth peeling and the plane at once.
bool EverythingAtOnce()
{
  Setup setup;
  setup.Method = vtkPostFXSSAOPass::DepthOnly;
  setup.MultiSamples = 8;
  setup.Peel = Peeling::DualDepthPeeling;
  setup.TranslucentPlane = true;
  const Frame frame = Render(setup);
  std::printf("%-46s red mean %.3f\n", "DepthOnly, MSAA 8, dual peeling, plane", Red(frame));
  bool ok = PostFXTest::Check(Red(frame) > 0.05, "everything at once: not black");
  ok &= PostFXTest::Check(frame.GLErrors == 0, "everything at once: no GL error");
  return ok;
}
}

int TestAOWithTranslucencyMSAAAndFXAA(int, char*[])
{
  const Frame reference = Render(Setup());
  bool ok = PostFXTest::Check(reference.GLErrors == 0, "reference: no GL error");
  Setup depthOnly;
  depthOnly.Method = vtkPostFXSSAOPass::DepthOnly;
  ok &= PeelingWithoutTranslucency(reference, Render(depthOnly));
  ok &= TranslucentInFront();
  ok &= Multisampling(reference);
  ok &= FXAA(reference);
  ok &= EverythingAtOnce();
  return ok ? 0 : 1;
}
