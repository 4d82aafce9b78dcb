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
PostFXBench::Timing PostFXBench::Time(vtkRenderWindow* window, PostFXTimedPass* timed,
  vtkRenderPass* plain, vtkRenderPass* withAO, const Settings& settings)
{
  std::vector<double> gpuPlain, gpuAO, cpuPlain, cpuAO;
  for (int i = 0; i < settings.WarmUp + settings.Repetitions; ++i)
  {
    timed->SetDelegatePass(plain);
    window->Render();
    const double gp = timed->GetLastGPUMilliseconds(), cp = timed->GetLastCPUMilliseconds();
    timed->SetDelegatePass(withAO);
    window->Render();
    if (i >= settings.WarmUp)
    {
      gpuPlain.push_back(gp);
      cpuPlain.push_back(cp);
      gpuAO.push_back(timed->GetLastGPUMilliseconds());
      cpuAO.push_back(timed->GetLastCPUMilliseconds());
    }
  }
  // The median of the paired differences: each AO frame against the plain
  // frame just before it, so that the machine's drift between pairs cancels.
  auto pairedMedian = [](const std::vector<double>& withAO, const std::vector<double>& without) {
    std::vector<double> differences(withAO.size());
    for (size_t i = 0; i < withAO.size(); ++i)
    {
      differences[i] = withAO[i] - without[i];
    }
    return Median(differences);
  };
  Timing t;
  t.GPUMedian = pairedMedian(gpuAO, gpuPlain);
  t.GPUMin = Min(gpuAO) - Min(gpuPlain);
  t.CPUMedian = pairedMedian(cpuAO, cpuPlain);
  t.CPUMin = Min(cpuAO) - Min(cpuPlain);
  t.FrameMedian = Median(cpuAO);
  return t;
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
