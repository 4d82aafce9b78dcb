#include "PostFXBenchProfile.h"

#include "PostFXBenchConfigurations.h"
#include "PostFXBenchReport.h"
#include "PostFXBenchScenes.h"
#include "PostFXBenchTiming.h"
#include "PostFXCharts.h"
#include "PostFXDemoScene.h"
#include "PostFXTimedPass.h"

#include "vtkActor.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkPostFXStageTimer.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>

namespace
{
using namespace PostFXBench;

// The scene pass of a chain, its render charged to the stage "scene". A
// vtkRenderStepsPass still (it draws the props and nothing else), so bloom's
// luminance bound applies as over the plain scene.
class SceneStagePass : public vtkRenderStepsPass
{
public:
  static SceneStagePass* New();
  vtkTypeMacro(SceneStagePass, vtkRenderStepsPass);
  void Render(const vtkRenderState* s) override
  {
    vtkPostFXStageTimer::Scope stage("scene");
    this->Superclass::Render(s);
  }
};
vtkStandardNewMacro(SceneStagePass);

// One chain of the profile over `scene`, on a scene of the default kind.
struct Chain
{
  std::string Name, Description;
  bool Dark = false; // the lamp made ordinary and bloom's threshold 2: nothing bright
  std::function<vtkSmartPointer<vtkRenderPass>(vtkRenderPass* scene, double radius)> Make;
};

vtkSmartPointer<vtkRenderPass> Facade(
  vtkRenderPass* scene, double radius, bool reuse, bool dark, bool luminanceBound = true)
{
  vtkNew<vtkPostFXPass> facade;
  facade->SetScenePass(scene);
  facade->GetSSAOPass()->SetRadius(radius);
  facade->GetSSAOPass()->SetReuseUnchangedOcclusion(reuse);
  if (dark)
  {
    facade->GetBloomPass()->SetThreshold(2.0);
    facade->GetBloomPass()->SetKnee(0.0);
  }
  facade->GetBloomPass()->SetUseLuminanceBound(luminanceBound);
  return facade.Get();
}

std::vector<Chain> Chains()
{
  std::vector<Chain> chains;
  chains.push_back({ "ao", "vtkPostFXSSAOPass defaults (Crytek), recomputed every frame", false,
    [](vtkRenderPass* scene, double radius) {
      return vtkSmartPointer<vtkRenderPass>(MakeAO(AOConfiguration(), scene, radius).Get());
    } });
  chains.push_back({ "horizon-high", "vtkPostFXSSAOPass Horizon High, recomputed every frame",
    false, [](vtkRenderPass* scene, double radius) {
      AOConfiguration c;
      c.Method = vtkPostFXSSAOPass::Horizon;
      c.Quality = vtkPostFXSSAOPass::High;
      return vtkSmartPointer<vtkRenderPass>(MakeAO(c, scene, radius).Get());
    } });
  chains.push_back({ "horizon-high-2layer",
    "vtkPostFXSSAOPass Horizon High over two depth layers (the experiment), recomputed", false,
    [](vtkRenderPass* scene, double radius) {
      AOConfiguration c;
      c.Method = vtkPostFXSSAOPass::Horizon;
      c.Quality = vtkPostFXSSAOPass::High;
      c.SecondDepthLayer = true;
      return vtkSmartPointer<vtkRenderPass>(MakeAO(c, scene, radius).Get());
    } });
  chains.push_back({ "bloom", "vtkPostFXBloomPass defaults (MipChain) alone", false,
    [](vtkRenderPass* scene, double) {
      vtkNew<vtkPostFXBloomPass> bloom;
      bloom->SetDelegatePass(scene);
      return vtkSmartPointer<vtkRenderPass>(bloom.Get());
    } });
  chains.push_back(
    { "ao+bloom", "vtkPostFXPass defaults (AO, MipChain bloom), AO recomputed", false,
      [](vtkRenderPass* scene, double radius) { return Facade(scene, radius, false, false); } });
  chains.push_back({ "ao+bloom-reused",
    "vtkPostFXPass defaults, an unchanged frame (AO reused, the default)", false,
    [](vtkRenderPass* scene, double radius) { return Facade(scene, radius, true, false); } });
  // The bloom targets (docs/benchmarks/targets.md): bloom with nothing bright
  // against the same AO alone, recomputed and reused, on the scene with nothing bright.
  chains.push_back({ "ao-dark", "vtkPostFXSSAOPass defaults, nothing bright, recomputed", true,
    [](vtkRenderPass* scene, double radius) {
      return vtkSmartPointer<vtkRenderPass>(MakeAO(AOConfiguration(), scene, radius).Get());
    } });
  chains.push_back({ "ao+bloom-dark", "vtkPostFXPass defaults, nothing bright, AO recomputed", true,
    [](vtkRenderPass* scene, double radius) { return Facade(scene, radius, false, true); } });
  // The same without the luminance bound (which proves this scene dark on the
  // CPU): the cost of the GPU's brightness test, for scenes the bound cannot prove.
  chains.push_back({ "ao+bloom-dark-tested",
    "vtkPostFXPass, nothing bright, AO recomputed, UseLuminanceBound off", true,
    [](vtkRenderPass* scene, double radius) { return Facade(scene, radius, false, true, false); } });
  chains.push_back({ "ao-dark-reused", "vtkPostFXSSAOPass defaults, nothing bright, AO reused",
    true, [](vtkRenderPass* scene, double radius) {
      AOConfiguration c;
      c.ComputeEveryFrame = false;
      return vtkSmartPointer<vtkRenderPass>(MakeAO(c, scene, radius).Get());
    } });
  chains.push_back({ "ao+bloom-dark-reused",
    "vtkPostFXPass defaults, nothing bright (threshold 2), AO reused", true,
    [](vtkRenderPass* scene, double radius) { return Facade(scene, radius, true, true); } });
  return chains;
}

// The frames of one chain: each stage's self time per timed frame, and the
// full-screen passes drawn over them.
struct ChainFrames
{
  const Chain* Of = nullptr;
  vtkSmartPointer<SceneStagePass> Scene;
  vtkSmartPointer<vtkRenderPass> Pass;
  std::vector<std::string> Order;                // stages in the order they first opened
  std::map<std::string, std::vector<double>> Ms; // per timed frame
  std::map<std::string, long long> Passes;
  int Timed = 0;

  void Record(PostFXTimedPass* timed)
  {
    double staged = 0.0;
    auto record = [this](const std::string& name, double value, long long draws) {
      if (!this->Ms.count(name))
      {
        this->Order.push_back(name);
        this->Ms[name].assign(this->Timed, 0.0); // absent from the earlier frames
      }
      this->Ms[name].push_back(value);
      this->Passes[name] += draws;
    };
    for (const vtkPostFXStageTimer::Stage& stage : vtkPostFXStageTimer::GetStages())
    {
      record(stage.Name, stage.Milliseconds, stage.FullScreenPasses);
      staged += stage.Milliseconds;
    }
    const double total = timed->GetLastCPUMilliseconds();
    record("other", total - staged, 0);
    record("total", total, vtkPostFXStageTimer::GetNumberOfFullScreenPasses());
    ++this->Timed;
    for (auto& entry : this->Ms)
    {
      entry.second.resize(this->Timed, 0.0); // stages absent from this frame: 0
    }
  }

  // Median and minimum of each stage, "other" and "total" last.
  std::vector<ProfileRow> Rows(int w, int h) const
  {
    std::vector<ProfileRow> rows;
    for (const std::string& pick : { std::string(), std::string("other"), std::string("total") })
    {
      for (const std::string& name : this->Order)
      {
        const bool special = name == "other" || name == "total";
        if ((pick.empty() && !special) || name == pick)
        {
          const std::vector<double>& v = this->Ms.at(name);
          rows.push_back({ this->Of->Name, name, w, h, Median(v), Min(v),
            static_cast<double>(this->Passes.at(name)) / std::max(this->Timed, 1) });
        }
      }
    }
    return rows;
  }
};

// Profile `chains` on the renderer's scene at the window's size. The chains
// take turns in rounds (so that the machine's drift is shared between them),
// each turn a few untimed frames (the first after a switch rebuilds the mapper
// shaders for the chain's G-buffer) and then timed ones; a first round is
// untimed, as the first frames of a process or size run slow.
std::vector<ProfileRow> MeasureGroup(vtkRenderWindow* window, vtkRenderer* renderer,
  const std::vector<const Chain*>& chains, double radius, int w, int h, const Settings& settings)
{
  const int rounds = settings.Quick ? 1 : 3;
  const int perRound = std::max(1, (settings.Repetitions + rounds - 1) / rounds);
  const int warmUp = std::max(1, settings.WarmUp - 1);
  std::vector<ChainFrames> frames(chains.size());
  for (size_t c = 0; c < chains.size(); ++c)
  {
    frames[c].Of = chains[c];
    frames[c].Scene = vtkSmartPointer<SceneStagePass>::New();
    frames[c].Pass = chains[c]->Make(frames[c].Scene, radius);
  }
  vtkNew<PostFXTimedPass> timed;
  renderer->SetPass(timed);
  for (int round = -1; round < rounds; ++round)
  {
    for (ChainFrames& chain : frames)
    {
      timed->SetDelegatePass(chain.Pass);
      for (int i = 0; i < warmUp + (round < 0 ? 0 : perRound); ++i)
      {
        vtkPostFXStageTimer::Reset();
        window->Render();
        if (round >= 0 && i >= warmUp)
        {
          chain.Record(timed);
        }
      }
    }
  }
  renderer->SetPass(nullptr);
  timed->SetDelegatePass(nullptr);
  std::vector<ProfileRow> rows;
  for (ChainFrames& chain : frames)
  {
    const std::vector<ProfileRow> chainRows = chain.Rows(w, h);
    std::cout << "  " << std::left << std::setw(22) << chain.Of->Name << w << "x" << h << ":";
    for (const ProfileRow& r : chainRows)
    {
      std::cout << " " << r.Stage << " " << std::fixed << std::setprecision(2) << r.Median;
    }
    std::cout << " ms; " << chainRows.back().FullScreenPasses << " full-screen passes\n";
    rows.insert(rows.end(), chainRows.begin(), chainRows.end());
    chain.Pass->ReleaseGraphicsResources(window);
  }
  timed->ReleaseGraphicsResources(window);
  return rows;
}

// One stacked bar per chain at each size; the stages are the stacks.
void ProfileChart(const std::string& path, const std::vector<ProfileRow>& rows,
  const std::vector<std::pair<int, int>>& sizes)
{
  // The stages in pipeline order, each with its colour (scene grey, AO blues
  // and greens, bloom oranges and reds); stages that never ran are left out.
  static const struct
  {
    const char* Name;
    unsigned char Color[3];
  } known[] = { { "scene", { 170, 170, 170 } }, { "ao.capture", { 198, 219, 239 } },
    { "ao.clear", { 222, 235, 247 } }, { "ao.occlusion", { 33, 113, 181 } },
    { "ao.blur-x", { 107, 174, 214 } }, { "ao.blur-y", { 158, 202, 225 } },
    { "ao.accumulate", { 116, 196, 118 } }, { "ao.composite", { 35, 139, 69 } },
    { "bloom.capture", { 253, 208, 162 } }, { "bloom.extract", { 253, 141, 60 } },
    { "bloom.down", { 230, 85, 13 } }, { "bloom.up", { 166, 54, 3 } },
    { "bloom.composite", { 203, 24, 29 } }, { "bloom.seed", { 251, 106, 74 } },
    { "other", { 90, 90, 90 } } };
  std::vector<std::string> stages;
  std::vector<std::vector<unsigned char>> colors;
  auto ran = [&rows](const std::string& name) {
    return std::any_of(
      rows.begin(), rows.end(), [&name](const ProfileRow& r) { return r.Stage == name; });
  };
  for (const auto& stage : known)
  {
    if (ran(stage.Name))
    {
      stages.push_back(stage.Name);
      colors.push_back({ stage.Color[0], stage.Color[1], stage.Color[2] });
    }
  }
  for (const ProfileRow& r : rows) // any stage not in the list, in black
  {
    if (r.Stage != "total" && std::find(stages.begin(), stages.end(), r.Stage) == stages.end())
    {
      stages.push_back(r.Stage);
      colors.push_back({ 0, 0, 0 });
    }
  }
  std::vector<StackedBars> panels;
  for (const auto& size : sizes)
  {
    StackedBars panel;
    panel.Title = "PostFX per-stage profile, " + std::to_string(size.first) + "x" +
      std::to_string(size.second) + " (glFinish-fenced self time, median of frames)";
    panel.Stacks = stages;
    panel.Colors = colors;
    panel.Values.assign(stages.size(), {});
    for (const Chain& chain : Chains())
    {
      panel.Bars.push_back(chain.Name);
      for (size_t s = 0; s < stages.size(); ++s)
      {
        double value = 0.0;
        for (const ProfileRow& r : rows)
        {
          if (r.Chain == chain.Name && r.Stage == stages[s] && r.Width == size.first &&
            r.Height == size.second)
          {
            value = std::max(r.Median, 0.0);
          }
        }
        panel.Values[s].push_back(value);
      }
    }
    panels.push_back(panel);
  }
  std::string error;
  if (!WriteStackedBarCharts(path, "ms per frame", panels, error))
  {
    std::cerr << "postfx-bench: " << error << "\n";
  }
}
}

//------------------------------------------------------------------------------
std::vector<std::pair<std::string, std::string>> PostFXBench::ProfileChains()
{
  std::vector<std::pair<std::string, std::string>> names;
  for (const Chain& chain : Chains())
  {
    names.emplace_back(chain.Name, chain.Description);
  }
  return names;
}

//------------------------------------------------------------------------------
std::vector<PostFXBench::ProfileRow> PostFXBench::MeasureProfile(
  vtkRenderWindow* window, const Settings& settings, const std::vector<std::pair<int, int>>& sizes)
{
  vtkPostFXStageTimer::SetTimingEnabled(true);
  const std::vector<Chain> chains = Chains();
  std::vector<ProfileRow> rows;
  for (bool dark : { false, true })
  {
    vtkNew<vtkRenderer> renderer;
    const double radius = PostFXDemo::BuildDefaultScene(renderer);
    if (dark)
    {
      // Nothing bright: the lamp is the only HDR object; make it ordinary.
      ForEachActor(renderer, [](vtkActor* actor) {
        if (actor->GetProperty()->GetColor()[0] > 1.0)
        {
          actor->GetProperty()->SetColor(0.9, 0.8, 0.6);
        }
      });
    }
    window->AddRenderer(renderer);
    std::vector<const Chain*> group;
    for (const Chain& chain : chains)
    {
      if (chain.Dark == dark)
      {
        group.push_back(&chain);
      }
    }
    for (const auto& size : sizes)
    {
      window->SetSize(size.first, size.second);
      const std::vector<ProfileRow> groupRows =
        MeasureGroup(window, renderer, group, radius, size.first, size.second, settings);
      rows.insert(rows.end(), groupRows.begin(), groupRows.end());
    }
    window->RemoveRenderer(renderer);
  }
  vtkPostFXStageTimer::SetTimingEnabled(false);
  // In the order of the chains, then sizes (the dark chain was measured last).
  std::vector<ProfileRow> ordered;
  for (const Chain& chain : Chains())
  {
    for (const auto& size : sizes)
    {
      for (const ProfileRow& r : rows)
      {
        if (r.Chain == chain.Name && r.Width == size.first && r.Height == size.second)
        {
          ordered.push_back(r);
        }
      }
    }
  }
  return ordered;
}

//------------------------------------------------------------------------------
void PostFXBench::WriteProfileCSV(const std::string& path, const std::vector<ProfileRow>& rows)
{
  std::ofstream csv(path);
  csv << "chain,stage,width,height,ms_median,ms_min\n";
  for (const ProfileRow& r : rows)
  {
    csv << r.Chain << ',' << r.Stage << ',' << r.Width << ',' << r.Height << ',' << Number(r.Median)
        << ',' << Number(r.Min) << '\n';
  }
}

//------------------------------------------------------------------------------
int PostFXBench::RunProfile(vtkRenderWindow* window, const Settings& settings)
{
  std::vector<std::pair<int, int>> sizes = { { 512, 384 }, { 1280, 720 }, { 1920, 1080 } };
  if (settings.Quick)
  {
    sizes = { { 160, 120 }, { 320, 180 } };
  }
  std::cout << "per-stage profile\n";
  for (const auto& chain : ProfileChains())
  {
    std::cout << "  " << chain.first << ": " << chain.second << "\n";
  }
  const std::vector<ProfileRow> rows = MeasureProfile(window, settings, sizes);
  WriteProfileCSV(settings.Output + "/profile.csv", rows);
  // The full-screen passes (quad draws) per frame of each chain, beside it.
  std::ofstream passes(settings.Output + "/passes.csv");
  passes << "chain,width,height,full_screen_passes\n";
  for (const ProfileRow& r : rows)
  {
    if (r.Stage == "total")
    {
      passes << r.Chain << ',' << r.Width << ',' << r.Height << ',' << Number(r.FullScreenPasses)
             << '\n';
    }
  }
  ProfileChart(settings.Output + "/profile.png", rows, sizes);
  std::cout << "wrote " << settings.Output << "/profile.csv, passes.csv and profile.png\n";
  return 0;
}
