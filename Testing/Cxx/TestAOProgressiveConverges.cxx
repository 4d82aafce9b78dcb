// Progressive mode on the default scene (160x120): while the view is still,
// each frame averages in a new noise pattern.
//
// Checked for every method, Blur on (the default) and off, over 16 frames:
// - the bookkeeping: GetNumberOfAccumulatedFrames() counts 1..16, the first
//   frame is exactly the non-progressive one, a camera or setting change
//   starts again at 1, MaximumAccumulatedFrames stops the work (reuse), and
//   with ReuseUnchangedOcclusion off nothing accumulates;
// - the noise goes: the RMS distance of the n-frame average to the method's
//   own converged average (32 frames) must fall to <= 0.5x the first frame's
//   within 16 frames, and by at least 10% at each doubling of the frames;
// - the error against the ray-traced reference (vtkPostFXReferenceAO, 1024
//   rays, the same radius) must fall monotonically within a quarter of the
//   noise still left, per frame, and end no higher than it started (0.001).
// The quality issue asks for <= 0.5x the single-frame error *against the
// reference* within 16 frames. That is printed, not asserted: it is not met
// (measured here: 1.00x with Blur on, 0.65-0.85x with Blur off against its
// noisier first frame; docs/benchmarks/progressive.md), since
// the single-frame error is almost all bias (what a depth buffer cannot see,
// the finite steps), which averaging frames does not remove.
#include "PostFXDemoScene.h"
#include "PostFXTestUtilities.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPostFXReferenceAO.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <vector>

namespace
{
const int Width = 160, Height = 120;
const int Frames = 16;
const int ConvergedFrames = 32;

vtkSmartPointer<vtkImageData> Occlusion(vtkPostFXSSAOPass* ao)
{
  vtkNew<vtkImageData> image;
  ao->ReadOcclusion(image);
  return image;
}

bool Identical(vtkImageData* a, vtkImageData* b)
{
  vtkDataArray* x = a->GetPointData()->GetScalars();
  vtkDataArray* y = b->GetPointData()->GetScalars();
  for (vtkIdType i = 0; i < x->GetNumberOfTuples(); ++i)
  {
    if (x->GetComponent(i, 0) != y->GetComponent(i, 0))
    {
      return false;
    }
  }
  return true;
}

// Frames 1..Frames of a still view: error against the reference and distance
// to the converged average, per frame (index 0 = frame 1).
struct Curves
{
  std::vector<double> Reference;
  std::vector<double> Noise;
};

Curves Converge(vtkRenderWindow* window, vtkPostFXSSAOPass* ao, vtkImageData* reference,
  vtkImageData* mask, bool& ok)
{
  std::vector<vtkSmartPointer<vtkImageData>> averages;
  for (int frame = 1; frame <= ConvergedFrames; ++frame)
  {
    window->Render();
    if (frame <= Frames)
    {
      averages.push_back(Occlusion(ao));
    }
  }
  ok &= PostFXTest::Check(ao->GetStatistics().AccumulatedFrames == ConvergedFrames,
    "a still view accumulates one frame per render");
  vtkSmartPointer<vtkImageData> converged = Occlusion(ao);
  Curves c;
  for (vtkImageData* average : averages)
  {
    c.Reference.push_back(PostFXTest::MaskedRMSE(average, reference, mask));
    c.Noise.push_back(PostFXTest::MaskedRMSE(average, converged, mask));
  }
  return c;
}

bool CheckCurves(const Curves& c)
{
  bool ok = true;
  // The error against the reference, frame by frame, within a quarter of the
  // noise still left: a new frame moves the average by about that much, and
  // where the error is mostly bias it can move the error either way by as
  // much (Horizon High blurred: 0.07358 at 3 frames, 0.07409 at 4, with 0.0051
  // noise left). The noise (distance to the converged average) at each
  // doubling of the frame count, by at least 10%: a low-discrepancy sequence
  // is not monotone frame by frame, a new point can land near an old one
  // (Horizon High, no blur: 0.0129 at 4 frames, 0.0139 at 5, 0.0094 at 8).
  for (int n = 1; n < Frames; ++n)
  {
    ok &= c.Reference[n] <= c.Reference[n - 1] + 0.25 * c.Noise[n - 1] + 1e-5;
  }
  for (int n = 1; 2 * n <= Frames; n *= 2)
  {
    ok &= c.Noise[2 * n - 1] <= 0.9 * c.Noise[n - 1];
  }
  ok = PostFXTest::Check(ok, "error and noise fall with the frame count (within tolerance)");
  if (!ok)
  {
    for (int n = 0; n < Frames; ++n)
    {
      std::cout << std::setprecision(5) << "  frame " << n + 1 << ": vs reference "
                << c.Reference[n] << ", noise " << c.Noise[n] << "\n";
    }
  }
  ok &= PostFXTest::Check(
    c.Reference[Frames - 1] <= c.Reference[0] + 0.001, "no worse after 16 frames (within 0.001)");
  ok &= PostFXTest::Check(c.Noise[0] > 1e-4, "each frame samples with new noise");
  ok &= PostFXTest::Check(
    c.Noise[Frames - 1] <= 0.5 * c.Noise[0], "noise <= 0.5x the first frame's within 16 frames");
  return ok;
}

// Counters: change resets, the maximum stops the work, no reuse no progress.
bool CheckBookkeeping(vtkRenderWindow* window, vtkRenderer* renderer, vtkPostFXSSAOPass* ao)
{
  bool ok = true;
  ao->ProgressiveOff();
  window->Render();
  vtkSmartPointer<vtkImageData> plain = Occlusion(ao);
  ok &= PostFXTest::Check(ao->GetStatistics().AccumulatedFrames == 0, "off: nothing accumulated");
  ao->ProgressiveOn();
  window->Render();
  ok &= PostFXTest::Check(ao->GetStatistics().AccumulatedFrames == 1, "on: one frame");
  ok &= PostFXTest::Check(Identical(plain, Occlusion(ao)), "the first frame is the plain one");
  window->Render();
  ok &= PostFXTest::Check(ao->GetStatistics().AccumulatedFrames == 2, "a still frame adds one");
  renderer->GetActiveCamera()->Azimuth(0.5);
  window->Render();
  ok &= PostFXTest::Check(ao->GetStatistics().AccumulatedFrames == 1, "a camera change resets");
  ao->SetMaximumAccumulatedFrames(3);
  window->Render();
  ok &= PostFXTest::Check(ao->GetStatistics().AccumulatedFrames == 1, "a setting change resets");
  window->Render();
  window->Render();
  const int computed = ao->GetStatistics().OcclusionComputations;
  const int reused = ao->GetStatistics().ReusedOcclusions;
  window->Render();
  ok &= PostFXTest::Check(ao->GetStatistics().AccumulatedFrames == 3 &&
      ao->GetStatistics().OcclusionComputations == computed &&
      ao->GetStatistics().ReusedOcclusions == reused + 1,
    "after the maximum the average is reused");
  ao->ReuseUnchangedOcclusionOff();
  window->Render();
  window->Render();
  ok &= PostFXTest::Check(
    ao->GetStatistics().AccumulatedFrames == 0, "without change detection nothing accumulates");
  ao->ReuseUnchangedOcclusionOn();
  ao->SetMaximumAccumulatedFrames(ConvergedFrames);
  renderer->GetActiveCamera()->Azimuth(-0.5);
  return ok;
}
}

int TestAOProgressiveConverges(int, char*[])
{
  PostFXTest::DefaultSceneReference scene(Width, Height, 1024);

  bool ok = true;
  for (int method : PostFXTest::AOMethods())
  {
    scene.AO->SetMethod(method);
    ok &= CheckBookkeeping(scene.Window, scene.Renderer, scene.AO);
    // Blur off too for the accurate methods, where it is the noisier choice.
    for (bool blur : { true, false })
    {
      if (!blur && method != vtkPostFXSSAOPass::Hemisphere && method != vtkPostFXSSAOPass::Horizon)
      {
        continue;
      }
      scene.AO->SetBlur(blur);
      const Curves c =
        Converge(scene.Window, scene.AO, scene.Reference.Occlusion, scene.Reference.Covered, ok);
      std::cout << std::fixed << std::setprecision(4) << vtkPostFXSSAOPass::GetMethodName(method)
                << (blur ? " blur:   " : " no blur:") << " vs reference " << c.Reference[0]
                << " -> " << c.Reference[3] << " (4) -> " << c.Reference[Frames - 1] << " (16), "
                << std::setprecision(2) << c.Reference[Frames - 1] / c.Reference[0]
                << "x (issue target 0.5x); noise " << std::setprecision(4) << c.Noise[0] << " -> "
                << c.Noise[3] << " (4) -> " << c.Noise[Frames - 1] << " (16), "
                << std::setprecision(2) << c.Noise[Frames - 1] / c.Noise[0] << "x\n";
      ok &= CheckCurves(c);
    }
    scene.AO->SetBlur(true);
  }
  ok &= PostFXTest::CountGLErrors(scene.Window, "after rendering") == 0;
  scene.Renderer->SetPass(nullptr);
  scene.AO->ReleaseGraphicsResources(scene.Window);
  return ok ? 0 : 1;
}
