#include "PostFXBenchTiming.h"

#include "PostFXTimedPass.h"

#include "vtkRenderWindow.h"

#include <algorithm>

//------------------------------------------------------------------------------
double PostFXBench::Median(std::vector<double> v)
{
  if (v.empty())
  {
    return NaN;
  }
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

//------------------------------------------------------------------------------
double PostFXBench::Min(const std::vector<double>& v)
{
  return v.empty() ? NaN : *std::min_element(v.begin(), v.end());
}

//------------------------------------------------------------------------------
std::vector<PostFXBench::Timing> PostFXBench::TimeInterleaved(vtkRenderWindow* window,
  PostFXTimedPass* timed, vtkRenderPass* plain, const std::vector<vtkRenderPass*>& withAO,
  const Settings& settings)
{
  // Per chain: its timed frames, and each AO frame minus its plain neighbours.
  struct Frames
  {
    std::vector<double> GPUPlain, CPUPlain, GPUAO, CPUAO, GPUDifference, CPUDifference;
  };
  std::vector<Frames> frames(withAO.size());
  struct Frame
  {
    double GPU = 0.0, CPU = 0.0;
  };
  auto render = [window, timed](vtkRenderPass* pass) {
    timed->SetDelegatePass(pass);
    window->Render();
    return Frame{ timed->GetLastGPUMilliseconds(), timed->GetLastCPUMilliseconds() };
  };
  // One turn of chain `c`: `warmUp` untimed pairs, then `pairs` timed AO
  // frames with a plain frame before, between and after them.
  auto turn = [&](size_t c, int warmUp, int pairs) {
    for (int i = 0; i < warmUp; ++i)
    {
      render(plain);
      render(withAO[c]);
    }
    if (pairs <= 0)
    {
      return;
    }
    Frame before = render(plain);
    Frames& f = frames[c];
    for (int i = 0; i < pairs; ++i)
    {
      const Frame ao = render(withAO[c]);
      const Frame after = render(plain);
      f.GPUPlain.push_back(before.GPU);
      f.CPUPlain.push_back(before.CPU);
      f.GPUAO.push_back(ao.GPU);
      f.CPUAO.push_back(ao.CPU);
      f.GPUDifference.push_back(ao.GPU - 0.5 * (before.GPU + after.GPU));
      f.CPUDifference.push_back(ao.CPU - 0.5 * (before.CPU + after.CPU));
      before = after;
    }
  };
  const size_t n = withAO.size();
  for (size_t c = 0; c < n; ++c)
  {
    turn(c, settings.WarmUp, 0);
  }
  const int rounds = std::max(1, settings.TimingRounds);
  for (int round = 0; round < rounds; ++round)
  {
    for (size_t k = 0; k < n; ++k)
    {
      turn(round % 2 ? n - 1 - k : k, std::max(0, settings.TurnWarmUp),
        std::max(1, settings.TurnPairs));
    }
  }
  timed->SetDelegatePass(nullptr);
  std::vector<Timing> timings(n);
  for (size_t c = 0; c < n; ++c)
  {
    const Frames& f = frames[c];
    Timing& t = timings[c];
    t.GPUMedian = Median(f.GPUDifference);
    t.GPUMin = Min(f.GPUAO) - Min(f.GPUPlain);
    t.CPUMedian = Median(f.CPUDifference);
    t.CPUMin = Min(f.CPUAO) - Min(f.CPUPlain);
    t.FrameMedian = Median(f.CPUAO);
  }
  return timings;
}

//------------------------------------------------------------------------------
PostFXBench::Timing PostFXBench::Time(vtkRenderWindow* window, PostFXTimedPass* timed,
  vtkRenderPass* plain, vtkRenderPass* withAO, const Settings& settings)
{
  return TimeInterleaved(window, timed, plain, { withAO }, settings).front();
}

//------------------------------------------------------------------------------
std::pair<double, double> PostFXBench::FrameTime(vtkRenderWindow* window, PostFXTimedPass* timed,
  vtkRenderPass* pass, const Settings& settings, const std::function<void()>& beforeFrame)
{
  std::vector<double> gpu;
  timed->SetDelegatePass(pass);
  for (int i = 0; i < settings.WarmUp + settings.Repetitions; ++i)
  {
    if (beforeFrame)
    {
      beforeFrame();
    }
    window->Render();
    if (i >= settings.WarmUp)
    {
      gpu.push_back(timed->GetLastCPUMilliseconds());
    }
  }
  timed->SetDelegatePass(nullptr);
  return { Median(gpu), Min(gpu) };
}
