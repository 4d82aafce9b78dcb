#include "PostFXBenchEffects.h"

#include "PostFXBenchAccuracy.h"
#include "PostFXBenchConfigurations.h"
#include "PostFXBenchScenes.h"
#include "PostFXBenchTiming.h"
#include "PostFXDemoScene.h"
#include "PostFXFloorPass.h"
#include "PostFXTimedPass.h"

#include "vtkActor.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkProperty.h"
#include "vtkRenderState.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>

namespace
{
using namespace PostFXBench;

// How far a bloom spreads: the diameter (pixels) of the disc about a 4x4
// block of HDR light that holds 90% of the light the bloom adds. (A width at a
// fraction of the peak would say little: an energy-conserving chain puts its
// widest levels at a low amplitude.) The block's own pixels are left out.
double SpreadWidth(
  vtkRenderWindow* window, vtkRenderer* renderer, vtkRenderPass* bloom, vtkRenderPass* plain)
{
  const int* size = window->GetSize();
  renderer->SetPass(plain);
  window->Render();
  vtkSmartPointer<vtkFloatArray> before = ReadColor(window);
  renderer->SetPass(bloom);
  window->Render();
  vtkSmartPointer<vtkFloatArray> after = ReadColor(window);
  renderer->SetPass(nullptr);
  const double cx = 0.5 * size[0], cy = 0.5 * size[1];
  std::vector<std::pair<double, double>> light; // (distance, added light)
  double total = 0.0;
  for (int y = 0; y < size[1]; ++y)
  {
    for (int x = 0; x < size[0]; ++x)
    {
      const vtkIdType i = static_cast<vtkIdType>(y) * size[0] + x;
      const double added = after->GetComponent(i, 1) - before->GetComponent(i, 1);
      const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
      if (added > 0.0 && d > 2.5)
      {
        light.emplace_back(d, added);
        total += added;
      }
    }
  }
  std::sort(light.begin(), light.end());
  double sum = 0.0;
  for (const auto& entry : light)
  {
    sum += entry.second;
    if (sum >= 0.9 * total)
    {
      return 2.0 * entry.first;
    }
  }
  return 0.0;
}

// A pass that draws a 4x4 block of value 20 at the centre of a black target.
class BlockPass : public vtkRenderPass
{
public:
  static BlockPass* New();
  vtkTypeMacro(BlockPass, vtkRenderPass);
  void Render(const vtkRenderState* s) override
  {
    int w = 0, h = 0;
    if (auto* fbo = vtkOpenGLFramebufferObject::SafeDownCast(s->GetFrameBuffer()))
    {
      fbo->GetLastSize(w, h);
    }
    else
    {
      s->GetRenderer()->GetTiledSize(&w, &h);
    }
    vtkOpenGLState* ostate =
      static_cast<vtkOpenGLRenderWindow*>(s->GetRenderer()->GetRenderWindow())->GetState();
    vtkOpenGLState::ScopedglEnableDisable scissorSaver(ostate, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglScissor boxSaver(ostate);
    vtkOpenGLState::ScopedglClearColor colorSaver(ostate);
    ostate->vtkglEnable(GL_SCISSOR_TEST);
    ostate->vtkglScissor(0, 0, w, h);
    ostate->vtkglClearColor(0.f, 0.f, 0.f, 1.f);
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
    ostate->vtkglScissor(w / 2 - 2, h / 2 - 2, 4, 4);
    ostate->vtkglClearColor(20.f, 20.f, 20.f, 1.f);
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT);
    this->NumberOfRenderedProps = 1;
  }
};
vtkStandardNewMacro(BlockPass);

// A bloom pass over `delegate`: the seed's method, or the default (MipChain).
vtkSmartPointer<vtkPostFXBloomPass> Bloom(bool seedMethod, vtkRenderPass* delegate)
{
  vtkNew<vtkPostFXBloomPass> bloom;
  if (seedMethod)
  {
    bloom->SetMethodToSeed();
  }
  bloom->SetDelegatePass(delegate);
  return bloom.Get();
}
}

//------------------------------------------------------------------------------
std::vector<PostFXBench::EffectRow> PostFXBench::MeasureEffects(
  vtkRenderWindow* window, const Settings& settings)
{
  std::vector<EffectRow> rows;
  const int w = settings.Quick ? 320 : 1920, h = settings.Quick ? 180 : 1080;
  window->SetSize(w, h);
  vtkNew<PostFXTimedPass> timed;

  auto add = [&](const std::string& measure, const std::string& config, const std::string& baseline,
               std::pair<double, double> t, double baselineMedian, double extra = NaN,
               const std::string& extraName = "") {
    EffectRow r{ measure, config, baseline, w, h, t.first, t.second, baselineMedian, extra,
      extraName };
    std::cout << "  " << std::left << std::setw(26) << measure << std::setw(34) << config
              << std::fixed << std::setprecision(2) << t.first << " ms vs " << baselineMedian
              << " ms (" << baseline << "), ratio " << std::setprecision(3)
              << t.first / baselineMedian;
    if (std::isfinite(extra))
    {
      std::cout << ", " << extraName << " " << extra;
    }
    std::cout << "\n";
    rows.push_back(r);
  };

  // The price of capturing: G-buffer render + copy (without and with the
  // normal target), against rendering straight to the window.
  auto capturePrice = [&](const std::string& measure, vtkRenderer* renderer, vtkRenderPass* steps) {
    vtkNew<PostFXFloorPass> captureOnly;
    captureOnly->ReadNormals = false;
    captureOnly->SetDelegatePass(steps);
    vtkNew<PostFXFloorPass> captureNormals;
    captureNormals->SetDelegatePass(steps);
    const auto plain = FrameTime(window, timed, steps, settings);
    const auto capture = FrameTime(window, timed, captureOnly, settings);
    const auto withNormals = FrameTime(window, timed, captureNormals, settings);
    const double triangles = CountTriangles(renderer);
    add(measure, "capture + copy", "straight to window", capture, plain.first, triangles,
      "triangles");
    add(measure, "capture with normals + copy", "straight to window", withNormals, plain.first,
      triangles, "triangles");
    captureOnly->ReleaseGraphicsResources(window);
    captureNormals->ReleaseGraphicsResources(window);
  };

  // 1. Bloom methods on the default scene, and how far each spreads.
  {
    vtkNew<vtkRenderer> renderer;
    PostFXDemo::BuildDefaultScene(renderer);
    window->AddRenderer(renderer);
    renderer->SetPass(timed);
    vtkNew<vtkRenderStepsPass> steps;
    vtkSmartPointer<vtkPostFXBloomPass> seed = Bloom(true, steps), mip = Bloom(false, steps);
    const auto plain = FrameTime(window, timed, steps, settings);
    const auto seedTime = FrameTime(window, timed, seed, settings);
    const auto mipTime = FrameTime(window, timed, mip, settings);
    renderer->SetPass(nullptr);
    vtkNew<BlockPass> block;
    vtkSmartPointer<vtkPostFXBloomPass> seedOnBlock = Bloom(true, block),
                                        mipOnBlock = Bloom(false, block);
    const double seedSpread = SpreadWidth(window, renderer, seedOnBlock, block);
    const double mipSpread = SpreadWidth(window, renderer, mipOnBlock, block);
    add("bloom cost (added)", "Seed", "plain",
      { seedTime.first - plain.first, seedTime.second - plain.second }, plain.first, seedSpread,
      "spread_px");
    add("bloom cost (added)", "MipChain", "plain",
      { mipTime.first - plain.first, mipTime.second - plain.second }, plain.first, mipSpread,
      "spread_px");
    add("MipChain vs Seed", "MipChain bloom cost", "Seed bloom cost",
      { mipTime.first - plain.first, mipTime.second - plain.second }, seedTime.first - plain.first,
      mipSpread / std::max(seedSpread, 1.0), "spread_ratio");
    for (vtkRenderPass* p : { static_cast<vtkRenderPass*>(seed), static_cast<vtkRenderPass*>(mip),
           static_cast<vtkRenderPass*>(seedOnBlock), static_cast<vtkRenderPass*>(mipOnBlock) })
    {
      p->ReleaseGraphicsResources(window);
    }
    window->RemoveRenderer(renderer);
  }

  // 2. Enabled effects with nothing to do, and unchanged frames.
  {
    vtkNew<vtkRenderer> renderer;
    const double radius = PostFXDemo::BuildDefaultScene(renderer);
    // Nothing bright: the lamp is the only HDR object; make it ordinary.
    ForEachActor(renderer, [](vtkActor* actor) {
      if (actor->GetProperty()->GetColor()[0] > 1.0)
      {
        actor->GetProperty()->SetColor(0.9, 0.8, 0.6);
      }
    });
    window->AddRenderer(renderer);
    renderer->SetPass(timed);
    vtkNew<vtkRenderStepsPass> steps;
    // The default AO, computed every frame.
    vtkSmartPointer<vtkPostFXSSAOPass> ao = MakeAO(AOConfiguration(), steps, radius);
    vtkNew<vtkPostFXBloomPass> bloom;
    bloom->SetDelegatePass(ao);
    // Nothing above the threshold: a hard knee at 2 (lit highlights stay below).
    bloom->SetThreshold(2.0);
    bloom->SetKnee(0.0);
    const auto aoOnly = FrameTime(window, timed, ao, settings);
    const auto aoBloom = FrameTime(window, timed, bloom, settings);
    bloom->CollectStatistics();
    add("bloom on, nothing bright",
      "AO+MipChain (chain skipped " + std::to_string(bloom->GetStatistics().SkippedChains) + "/" +
        std::to_string(bloom->GetStatistics().CountedChains) + ")",
      "AO only", aoBloom, aoOnly.first);

    const auto recomputed = FrameTime(window, timed, ao, settings);
    ao->ReuseUnchangedOcclusionOn();
    const auto reused = FrameTime(window, timed, ao, settings);
    add("unchanged frame", "AO reused", "AO recomputed", reused, recomputed.first);

    capturePrice("capture price, light scene", renderer, steps);
    bloom->ReleaseGraphicsResources(window);
    renderer->SetPass(nullptr);
    window->RemoveRenderer(renderer);
  }

  // 3. AO on with nothing opaque (a translucent-only scene).
  {
    vtkNew<vtkRenderer> renderer;
    const double radius = PostFXDemo::BuildDefaultScene(renderer);
    ForEachActor(renderer, [](vtkActor* actor) { actor->GetProperty()->SetOpacity(0.5); });
    window->AddRenderer(renderer);
    renderer->SetPass(timed);
    vtkNew<vtkRenderStepsPass> steps;
    // The default AO, computed every frame.
    vtkSmartPointer<vtkPostFXSSAOPass> ao = MakeAO(AOConfiguration(), steps, radius);
    const auto plain = FrameTime(window, timed, steps, settings);
    const auto withAO = FrameTime(window, timed, ao, settings);
    add("AO on, nothing opaque",
      "AO (skipped " + std::to_string(ao->GetStatistics().SkippedOcclusions) + " frames)", "no AO",
      withAO, plain.first);
    ao->ReleaseGraphicsResources(window);
    renderer->SetPass(nullptr);
    window->RemoveRenderer(renderer);
  }

  // 4. The price of capturing on a heavy scene.
  {
    Scene heavy = TriangleScene(settings.Quick ? 20000 : 2000000);
    window->AddRenderer(heavy.Renderer);
    heavy.Renderer->SetPass(timed);
    vtkNew<vtkRenderStepsPass> steps;
    capturePrice("capture price, heavy scene", heavy.Renderer, steps);
    heavy.Renderer->SetPass(nullptr);
    window->RemoveRenderer(heavy.Renderer);
  }
  return rows;
}

//------------------------------------------------------------------------------
void PostFXBench::WriteEffects(vtkRenderWindow* window, const Settings& settings)
{
  std::cout << "effects and skipping\n";
  WriteEffectsCSV(settings.Output + "/effects.csv", MeasureEffects(window, settings));
}

//------------------------------------------------------------------------------
int PostFXBench::RunEffects(vtkRenderWindow* window, const Settings& settings)
{
  // As the sweep would: no effects with --methods or --preset-search.
  if (settings.OnlyMethods.empty() && !settings.PresetSearch)
  {
    WriteEffects(window, settings);
  }
  std::cout << "wrote " << settings.Output << "/effects.csv\n";
  return 0;
}
