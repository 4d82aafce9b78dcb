#include "PostFXBenchConfigurations.h"

#include "PostFXFloorPass.h"

#include "vtkNew.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkSSAOPass.h"

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPostFXSSAOPass> PostFXBench::MakeAO(
  const AOConfiguration& c, vtkRenderPass* delegate, double radius)
{
  vtkNew<vtkPostFXSSAOPass> ao;
  if (c.Method >= 0)
  {
    ao->SetMethod(c.Method);
  }
  if (c.Quality >= 0)
  {
    ao->SetQuality(c.Quality);
  }
  if (c.Directions > 0)
  {
    ao->SetCustomSampleCounts(c.Directions, c.Steps);
  }
  if (c.Blur >= 0)
  {
    ao->SetBlur(c.Blur != 0);
  }
  if (c.HalfResolution)
  {
    ao->SetHalfResolution(true);
  }
  if (c.SecondDepthLayer)
  {
    ao->SetSecondDepthLayer(true);
  }
  ao->SetRadius(radius);
  if (c.ProgressiveFrames > 0)
  {
    ao->ProgressiveOn();
    ao->SetMaximumAccumulatedFrames(c.ProgressiveFrames);
  }
  if (c.ComputeEveryFrame)
  {
    ao->ReuseUnchangedOcclusionOff();
  }
  ao->SetTemporal(c.Temporal);
  ao->SetDelegatePass(delegate);
  return ao.Get();
}

//------------------------------------------------------------------------------
std::function<vtkSmartPointer<vtkRenderPass>(vtkRenderPass*, double)> PostFXBench::AOMaker(
  const AOConfiguration& c)
{
  return [c](vtkRenderPass* steps, double radius) {
    return vtkSmartPointer<vtkRenderPass>(MakeAO(c, steps, radius).Get());
  };
}

//------------------------------------------------------------------------------
PostFXBench::Method PostFXBench::AOMethod(
  const std::string& preset, const std::string& params, const AOConfiguration& c)
{
  Method m;
  m.Name = vtkPostFXSSAOPass::GetMethodName(c.Method);
  m.Preset = preset;
  m.Params = params;
  m.Make = AOMaker(c);
  return m;
}

//------------------------------------------------------------------------------
std::string PostFXBench::CountName(int method)
{
  return method == vtkPostFXSSAOPass::Horizon ? "slices" : "directions";
}

//------------------------------------------------------------------------------
std::vector<PostFXBench::Method> PostFXBench::Methods()
{
  std::vector<Method> methods;
  // Every method of the table: those without presets (the seed's) with their
  // own parameters, blur on and off; the others at every preset.
  for (int method = 0; method < vtkPostFXSSAOPass::GetNumberOfMethods(); ++method)
  {
    const bool presets = vtkPostFXSSAOPass::GetMethodUsesQuality(method);
    const std::vector<std::pair<int, bool>> configurations = presets // (quality, blur)
      ? std::vector<std::pair<int, bool>>{ { vtkPostFXSSAOPass::Low, true },
          { vtkPostFXSSAOPass::Medium, true }, { vtkPostFXSSAOPass::High, true },
          { vtkPostFXSSAOPass::Ultra, true } }
      : std::vector<std::pair<int, bool>>{ { vtkPostFXSSAOPass::High, true },
          { vtkPostFXSSAOPass::High, false } };
    for (const auto& configuration : configurations)
    {
      const int quality = configuration.first;
      const bool blur = configuration.second;
      static const char* const names[] = { "Low", "Medium", "High", "Ultra" };
      vtkNew<vtkPostFXSSAOPass> probe;
      probe->SetMethod(method);
      probe->SetQuality(quality);
      int directions = 0, steps = 0;
      probe->GetSampleCounts(directions, steps);
      const std::string params = (presets ? CountName(method) + "=" + std::to_string(directions) +
                                       ";steps=" + std::to_string(steps)
                                          : "samples=" + std::to_string(directions * steps)) +
        ";blur=" + (blur ? "1" : "0");
      AOConfiguration c;
      c.Method = method;
      c.Quality = quality;
      c.Blur = blur ? 1 : 0;
      methods.push_back(AOMethod(presets ? names[quality] : "seed", params, c));
    }
  }
  // Half resolution: High for each method with presets, and Horizon Low (the
  // fastest candidate).
  std::vector<std::pair<int, int>> halves; // (method, quality)
  for (int method = 0; method < vtkPostFXSSAOPass::GetNumberOfMethods(); ++method)
  {
    if (vtkPostFXSSAOPass::GetMethodUsesQuality(method))
    {
      halves.emplace_back(method, vtkPostFXSSAOPass::High);
    }
  }
  halves.emplace_back(vtkPostFXSSAOPass::Horizon, vtkPostFXSSAOPass::Low);
  for (const auto& half : halves)
  {
    const int method = half.first, quality = half.second;
    AOConfiguration c;
    c.Method = method;
    c.Quality = quality;
    c.HalfResolution = true;
    methods.push_back(AOMethod(
      quality == vtkPostFXSSAOPass::Low ? "Low-half" : "High-half", "half resolution;blur=1", c));
  }
  // The second-depth-layer experiment (docs/algorithms.md): Horizon with a
  // depth peel, each sample solid from the first layer to the second.
  for (int quality : { vtkPostFXSSAOPass::Low, vtkPostFXSSAOPass::Medium, vtkPostFXSSAOPass::High })
  {
    static const char* const names[] = { "Low-2layer", "Medium-2layer", "High-2layer" };
    AOConfiguration c;
    c.Method = vtkPostFXSSAOPass::Horizon;
    c.Quality = quality;
    c.SecondDepthLayer = true;
    methods.push_back(AOMethod(names[quality], "second depth layer;blur=1", c));
  }
  for (int kernel : { 32, 64, 128, 256 })
  {
    Method m;
    m.Name = "vtkSSAOPass";
    m.Preset = "k" + std::to_string(kernel);
    m.Params = "kernel=" + std::to_string(kernel) + ";blur=1;bias=0.01";
    m.Make = [kernel](vtkRenderPass* steps, double radius) {
      vtkNew<vtkSSAOPass> ao;
      ao->SetKernelSize(kernel);
      ao->SetBlur(true);
      ao->SetRadius(radius);
      ao->SetDelegatePass(steps);
      return vtkSmartPointer<vtkRenderPass>(ao.Get());
    };
    methods.push_back(m);
  }
  Method floor;
  floor.Name = "GBufferReadFloor";
  floor.Preset = "-";
  floor.Params = "reads color+depth+normal once";
  floor.HasOcclusion = false;
  floor.Make = [](vtkRenderPass* steps, double) {
    vtkNew<PostFXFloorPass> pass;
    pass->SetDelegatePass(steps);
    return vtkSmartPointer<vtkRenderPass>(pass.Get());
  };
  methods.push_back(floor);
  return methods;
}
