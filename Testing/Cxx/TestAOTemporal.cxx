// Temporal AO on the default scene (160x120), Horizon Low, each frame
// against its own ray-traced reference (vtkPostFXReferenceAO, 256 rays):
// - a slow orbit (0.5 degree a frame, 16 frames): from the 6th frame on, the
//   flicker (frame-to-frame change the reference did not make) is <= 0.8x the
//   frame alone's and the mean per-frame error no higher (within 2.5%), at full
//   and at half resolution;
// - a moving actor (a ball rolling 0.1 a frame): the error where the reference
//   changed (its trail and its new place) is no worse than without history;
// - the history starts again (TemporalFrames = 1) on a resize, a new method,
//   a moved actor and a new viewport, and grows by one each frame otherwise;
//   the first frame of a history is the frame alone, to the bit;
// - a still view with Progressive on keeps refining: AccumulatedFrames counts
//   the still frames, the history keeps growing and the noise falls.
#include "PostFXDemoScene.h"
#include "PostFXTestUtilities.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <functional>
#include <iomanip>
#include <iostream>
#include <vector>

namespace
{
const int Width = 160, Height = 120;
const int Frames = 16;
const int WarmUpFrames = 5; // frames 1-5 fill the history and are left out of the means
const int ReferenceRays = 256;

// A pass over the scene's render steps: Horizon Low, temporal or not.
vtkSmartPointer<vtkPostFXSSAOPass> MakeAO(vtkRenderStepsPass* steps, double radius, bool temporal)
{
  vtkNew<vtkPostFXSSAOPass> ao;
  ao->SetDelegatePass(steps);
  ao->SetRadius(radius);
  ao->SetMethod(vtkPostFXSSAOPass::Horizon);
  ao->SetQuality(vtkPostFXSSAOPass::Low);
  ao->SetTemporal(temporal);
  ao->ReuseUnchangedOcclusionOff(); // every frame is computed, as while the camera moves
  return ao;
}

vtkSmartPointer<vtkImageData> RenderWith(vtkRenderer* renderer, vtkPostFXSSAOPass* ao)
{
  renderer->SetPass(ao);
  renderer->GetRenderWindow()->Render();
  return PostFXTest::Occlusion(ao);
}

// The error measures of a sequence of frames against their references.
struct Sequence
{
  std::vector<vtkSmartPointer<vtkImageData>> Occlusion;
  double MeanRMSE = 0.0;
  double MeanFlicker = 0.0;
  double MeanChangingRMSE = 0.0;
};

struct References
{
  std::vector<PostFXTest::ReferenceImages> Frames;
};

double Value(vtkImageData* image, vtkIdType i)
{
  return image->GetPointData()->GetScalars()->GetComponent(i, 0);
}

// rmse over the covered pixels; flicker: RMS of the change the reference did
// not make, over pixels whose reference changed by <= 0.1; changing: RMSE over
// the pixels whose reference changed by more (disocclusions, moving shadows).
void Measure(Sequence& s, const References& r)
{
  int counted = 0;
  for (size_t f = WarmUpFrames; f < s.Occlusion.size(); ++f)
  {
    const PostFXTest::ReferenceImages& now = r.Frames[f];
    const PostFXTest::ReferenceImages& before = r.Frames[f - 1];
    double flicker = 0.0, changing = 0.0;
    int steady = 0, moving = 0;
    for (vtkIdType i = 0; i < static_cast<vtkIdType>(Width) * Height; ++i)
    {
      if (Value(now.Covered, i) < 0.5 || Value(before.Covered, i) < 0.5)
      {
        continue;
      }
      const double truth = Value(now.Occlusion, i) - Value(before.Occlusion, i);
      if (std::abs(truth) <= 0.1)
      {
        const double change = Value(s.Occlusion[f], i) - Value(s.Occlusion[f - 1], i);
        flicker += (change - truth) * (change - truth);
        ++steady;
      }
      else
      {
        const double error = Value(s.Occlusion[f], i) - Value(now.Occlusion, i);
        changing += error * error;
        ++moving;
      }
    }
    s.MeanRMSE += PostFXTest::MaskedRMSE(s.Occlusion[f], now.Occlusion, now.Covered);
    s.MeanFlicker += steady ? std::sqrt(flicker / steady) : 0.0;
    s.MeanChangingRMSE += moving ? std::sqrt(changing / moving) : 0.0;
    ++counted;
  }
  s.MeanRMSE /= counted;
  s.MeanFlicker /= counted;
  s.MeanChangingRMSE /= counted;
}

void Print(const char* what, const Sequence& s)
{
  std::cout << std::fixed << std::setprecision(4) << "  " << what << ": rmse " << s.MeanRMSE
            << ", flicker " << s.MeanFlicker << ", changing rmse " << s.MeanChangingRMSE << "\n";
}

// A path of Frames frames, `step` before each (a camera or actor move), with
// and without history (Horizon Low, half resolution or not); the reference is
// traced once per frame. Prints the measures under `title`.
struct PathResult
{
  Sequence WithHistory, Without;
  int TemporalFrames = 0;      // of the temporal pass after the path
  int PlainTemporalFrames = 0; // of the other: 0
};

PathResult RunPath(vtkRenderer* renderer, vtkRenderStepsPass* steps, double radius, bool half,
  const std::function<void()>& step, const char* title)
{
  vtkSmartPointer<vtkPostFXSSAOPass> temporal = MakeAO(steps, radius, true);
  vtkSmartPointer<vtkPostFXSSAOPass> plain = MakeAO(steps, radius, false);
  temporal->SetHalfResolution(half);
  plain->SetHalfResolution(half);
  PathResult result;
  References references;
  for (int f = 0; f < Frames; ++f)
  {
    step();
    result.WithHistory.Occlusion.push_back(RenderWith(renderer, temporal));
    result.Without.Occlusion.push_back(RenderWith(renderer, plain));
    references.Frames.push_back(
      PostFXTest::ComputeReferenceAO(renderer, Width, Height, radius, ReferenceRays));
  }
  Measure(result.WithHistory, references);
  Measure(result.Without, references);
  std::cout << title << ":\n";
  Print("temporal", result.WithHistory);
  Print("no history", result.Without);
  result.TemporalFrames = temporal->GetStatistics().TemporalFrames;
  result.PlainTemporalFrames = plain->GetStatistics().TemporalFrames;
  temporal->ReleaseGraphicsResources(renderer->GetRenderWindow());
  plain->ReleaseGraphicsResources(renderer->GetRenderWindow());
  return result;
}

bool CheckOrbit(vtkRenderer* renderer, vtkRenderStepsPass* steps, double radius, bool half)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  const PathResult r = RunPath(renderer, steps, radius, half, [camera] { camera->Azimuth(0.5); },
    half ? "orbit, half resolution" : "orbit");
  camera->Azimuth(-0.5 * Frames);
  bool ok = PostFXTest::Check(
    r.TemporalFrames == Frames, "an orbit keeps one history (TemporalFrames counts every frame)");
  ok &= PostFXTest::Check(r.PlainTemporalFrames == 0, "off: no history");
  // The error is mostly the method's bias, which no average removes
  // (docs/algorithms.md, "Temporal AO"): the history must not add to it beyond
  // the reprojection's resampling (measured: 0.996x, 1.010x at half resolution).
  ok &= PostFXTest::Check(r.WithHistory.MeanRMSE <= 1.025 * r.Without.MeanRMSE,
    "on an orbit the history adds no error (<= 1.025x the frame alone)");
  // Measured 0.69x (0.64x at half resolution); a history that is not used gives 1.0x.
  ok &= PostFXTest::Check(r.WithHistory.MeanFlicker <= 0.8 * r.Without.MeanFlicker,
    "on an orbit the history takes away >= 20% of the flicker");
  return ok;
}

bool CheckMovingActor(vtkRenderer* renderer, vtkRenderStepsPass* steps, double radius)
{
  vtkActor* ball = vtkActor::SafeDownCast(renderer->GetActors()->GetItemAsObject(1));
  double start[3];
  ball->GetPosition(start);
  const PathResult r = RunPath(
    renderer, steps, radius, false, [ball] { ball->AddPosition(0.1, 0.0, 0.0); }, "moving actor");
  ball->SetPosition(start);
  bool ok = PostFXTest::Check(r.TemporalFrames == 1, "a moved actor starts the history again");
  ok &= PostFXTest::Check(r.WithHistory.MeanChangingRMSE <= r.Without.MeanChangingRMSE + 0.002,
    "no ghost: where the reference changed, no worse than without history");
  return ok;
}

bool CheckResets(vtkRenderer* renderer, vtkRenderStepsPass* steps, double radius)
{
  vtkSmartPointer<vtkPostFXSSAOPass> ao = MakeAO(steps, radius, true);
  renderer->SetPass(ao);
  vtkRenderWindow* window = renderer->GetRenderWindow();
  auto frames = [&ao] { return ao->GetStatistics().TemporalFrames; };
  bool ok = true;
  for (int f = 1; f <= 3; ++f)
  {
    renderer->GetActiveCamera()->Azimuth(0.5);
    window->Render();
    ok &= PostFXTest::Check(frames() == f, "each frame adds one to the history");
  }
  window->SetSize(Width + 8, Height);
  window->Render();
  ok &= PostFXTest::Check(frames() == 1, "a resize starts the history again");
  window->SetSize(Width, Height);
  window->Render();
  window->Render();
  ok &= PostFXTest::Check(frames() == 2, "then it grows again");
  ao->SetMethod(vtkPostFXSSAOPass::Hemisphere);
  window->Render();
  ok &= PostFXTest::Check(frames() == 1, "a new method starts the history again");
  vtkSmartPointer<vtkImageData> first = PostFXTest::Occlusion(ao);
  vtkSmartPointer<vtkPostFXSSAOPass> alone = MakeAO(steps, radius, false);
  alone->SetMethod(vtkPostFXSSAOPass::Hemisphere);
  ok &= PostFXTest::Check(PostFXTest::MaxAbsDifference(first, RenderWith(renderer, alone)) == 0.0,
    "the first frame of a history is the frame alone, to the bit");
  alone->ReleaseGraphicsResources(window);
  renderer->SetPass(ao);
  renderer->SetViewport(0.0, 0.0, 0.75, 1.0);
  window->Render();
  ok &= PostFXTest::Check(frames() == 1, "a viewport of another size starts the history again");
  window->Render();
  renderer->SetViewport(0.25, 0.0, 1.0, 1.0);
  window->Render();
  ok &= PostFXTest::Check(frames() == 1, "a viewport moved in the window starts it again");
  renderer->SetViewport(0.0, 0.0, 1.0, 1.0);
  renderer->GetActiveCamera()->Azimuth(-1.5);

  // A still view with Progressive on: a running average of the still frames.
  ao->ProgressiveOn();
  ao->ReuseUnchangedOcclusionOn();
  window->Render();
  window->Render();
  const int history = frames();
  std::vector<vtkSmartPointer<vtkImageData>> averages;
  for (int f = 0; f < 24; ++f)
  {
    window->Render();
    averages.push_back(PostFXTest::Occlusion(ao));
  }
  ok &= PostFXTest::Check(ao->GetStatistics().AccumulatedFrames == 25 && frames() == history + 24,
    "a still view refines: one still frame more per render, one history");
  const double early = PostFXTest::MaxAbsDifference(averages[1], averages[0]);
  const double late = PostFXTest::MaxAbsDifference(averages[23], averages[22]);
  std::cout << "still view: largest change per frame " << early << " (frame 2) -> " << late
            << " (frame 24)\n";
  ok &= PostFXTest::Check(late < 0.5 * early, "a still view settles: the changes shrink");
  ao->ReleaseGraphicsResources(window);
  return ok;
}
}

int TestAOTemporal(int, char*[])
{
  vtkNew<vtkRenderer> renderer;
  const double radius = PostFXDemo::BuildDefaultScene(renderer);
  vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(renderer, Width, Height);
  vtkNew<vtkRenderStepsPass> steps;

  bool ok = CheckOrbit(renderer, steps, radius, false);
  ok &= CheckOrbit(renderer, steps, radius, true);
  ok &= CheckMovingActor(renderer, steps, radius);
  ok &= CheckResets(renderer, steps, radius);
  ok &= PostFXTest::CountGLErrors(window, "after rendering") == 0;
  renderer->SetPass(nullptr);
  return ok ? 0 : 1;
}
