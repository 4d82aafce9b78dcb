// The per-stage profile (vtkPostFXStageTimer) that postfx-bench --profile reads:
// - with timing off (the default) no stage is timed and the frame is the same
//   image as with timing on (the fences change no result);
// - nested scopes are charged their self time (an outer scope around a timed
//   inner one is charged only its own part);
// - every stage of the AO and bloom chains is reported, and the full-screen
//   passes a frame draws are counted per stage: the numbers docs/design.md
//   gives per chain ("Full-screen passes per frame"), vtkPostFXPass with AO
//   and bloom fused (the default) and not.
#include "PostFXTestUtilities.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkPostFXStageTimer.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <chrono>
#include <map>
#include <thread>

namespace
{
std::map<std::string, vtkPostFXStageTimer::Stage> StagesByName()
{
  std::map<std::string, vtkPostFXStageTimer::Stage> stages;
  for (const vtkPostFXStageTimer::Stage& stage : vtkPostFXStageTimer::GetStages())
  {
    stages[stage.Name] = stage;
  }
  return stages;
}

long long Passes(const std::string& name)
{
  auto stages = StagesByName();
  return stages.count(name) ? stages[name].FullScreenPasses : -1;
}
}

int TestStageProfile(int, char*[])
{
  bool ok = true;
  PostFXTest::DefaultSceneWithAO scene;
  vtkRenderer* renderer = scene.Renderer;
  vtkNew<vtkPostFXPass> postfx;
  postfx->SetScenePass(scene.Steps);
  postfx->GetSSAOPass()->SetRadius(scene.AO->GetRadius());
  postfx->GetSSAOPass()->ReuseUnchangedOcclusionOff();
  vtkPostFXBloomPass* bloom = postfx->GetBloomPass();
  renderer->SetPass(postfx);
  vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(renderer, 160, 120);
  window->Render(); // shaders built, targets allocated

  // Timing off: stages and passes are listed, no time is charged.
  vtkPostFXStageTimer::SetTimingEnabled(false);
  vtkPostFXStageTimer::Reset();
  window->Render();
  vtkSmartPointer<vtkImageData> untimed = PostFXTest::ReadWindow(window);
  double charged = 0.0;
  for (const vtkPostFXStageTimer::Stage& stage : vtkPostFXStageTimer::GetStages())
  {
    charged += stage.Milliseconds;
  }
  ok &= PostFXTest::Check(charged == 0.0, "no time charged while timing is off");
  for (const char* name : { "ao.capture", "ao.occlusion", "ao.blur-x", "ao.blur-y", "ao.composite",
         "bloom.extract", "bloom.down", "bloom.up" })
  {
    ok &= PostFXTest::Check(StagesByName().count(name) == 1, std::string("stage ") + name);
  }
  // Bloom with AO is fused into the one composite: no capture, no composite of its own.
  for (const char* name : { "bloom.capture", "bloom.composite" })
  {
    ok &= PostFXTest::Check(StagesByName().count(name) == 0, std::string("no stage ") + name);
  }

  // Full-screen passes per frame (quad draws), as docs/design.md lists them.
  const int levels = bloom->GetNumberOfLevels(160, 120);
  std::cout << "passes: occlusion " << Passes("ao.occlusion") << ", blur "
            << Passes("ao.blur-x") + Passes("ao.blur-y") << ", AO composite "
            << Passes("ao.composite") << ", extract " << Passes("bloom.extract") << ", down "
            << Passes("bloom.down") << ", up " << Passes("bloom.up") << ", bloom composite "
            << Passes("bloom.composite") << " (" << levels << " levels); frame "
            << vtkPostFXStageTimer::GetNumberOfFullScreenPasses() << "\n";
  ok &= PostFXTest::Check(Passes("ao.occlusion") == 1 && Passes("ao.blur-x") == 1 &&
      Passes("ao.blur-y") == 1 && Passes("ao.composite") == 1,
    "AO: one pass each for occlusion, the two blur directions, composite");
  ok &= PostFXTest::Check(Passes("bloom.extract") == 1 && Passes("bloom.down") == levels - 1 &&
      Passes("bloom.up") == levels - 1,
    "bloom: extract, levels - 1 down, levels - 1 up");
  ok &= PostFXTest::Check(vtkPostFXStageTimer::GetNumberOfFullScreenPasses() == 3 + 2 * levels,
    "fused frame: 3 + 2 levels");

  // Unfused (the AO composited into an image, which bloom reads and composites again): one more.
  bloom->FuseWithAOOff();
  window->Render();
  vtkPostFXStageTimer::Reset();
  window->Render();
  std::cout << "unfused frame: " << vtkPostFXStageTimer::GetNumberOfFullScreenPasses()
            << " passes\n";
  ok &= PostFXTest::Check(Passes("bloom.composite") == 1, "unfused: bloom composites");
  ok &= PostFXTest::Check(vtkPostFXStageTimer::GetNumberOfFullScreenPasses() == 4 + 2 * levels,
    "unfused frame: 4 + 2 levels");
  bloom->FuseWithAOOn();
  window->Render();
  vtkPostFXStageTimer::Reset();
  window->Render();
  untimed = PostFXTest::ReadWindow(window);

  // Timing on: the same image.
  vtkPostFXStageTimer::SetTimingEnabled(true);
  vtkPostFXStageTimer::Reset();
  window->Render();
  vtkSmartPointer<vtkImageData> timed = PostFXTest::ReadWindow(window);
  ok &= PostFXTest::Check(
    PostFXTest::MaxAbsDifference(timed, untimed) == 0.0, "timing changes no pixel");
  double total = 0.0;
  for (const vtkPostFXStageTimer::Stage& stage : vtkPostFXStageTimer::GetStages())
  {
    ok &= PostFXTest::Check(stage.Milliseconds >= 0.0, "stage " + stage.Name + " time >= 0");
    total += stage.Milliseconds;
  }
  ok &= PostFXTest::Check(total > 0.0, "a timed frame is charged time");

  // Self time: outer 30 ms of its own around an inner 60 ms.
  vtkPostFXStageTimer::Reset();
  {
    vtkPostFXStageTimer::Scope outer("test.outer");
    std::this_thread::sleep_for(std::chrono::milliseconds(15));
    {
      vtkPostFXStageTimer::Scope inner("test.inner");
      std::this_thread::sleep_for(std::chrono::milliseconds(60));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(15));
  }
  auto stages = StagesByName();
  const double outerMs = stages["test.outer"].Milliseconds;
  const double innerMs = stages["test.inner"].Milliseconds;
  std::cout << "self time: outer " << outerMs << " ms (30 slept), inner " << innerMs
            << " ms (60 slept)\n";
  ok &= PostFXTest::Check(outerMs >= 30.0 && outerMs < 55.0, "outer charged its own 30 ms only");
  ok &= PostFXTest::Check(innerMs >= 60.0 && innerMs < 85.0, "inner charged its 60 ms");
  vtkPostFXStageTimer::SetTimingEnabled(false);

  renderer->SetPass(nullptr);
  postfx->ReleaseGraphicsResources(window);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
