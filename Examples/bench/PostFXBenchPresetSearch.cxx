#include "PostFXBenchPresetSearch.h"

#include "PostFXBenchSweep.h"

#include "vtkPostFXSSAOPass.h"

//------------------------------------------------------------------------------
std::vector<PostFXBench::Method> PostFXBench::SearchMethods()
{
  std::vector<Method> methods;
  for (int method : { vtkPostFXSSAOPass::Horizon, vtkPostFXSSAOPass::Hemisphere })
  {
    const bool horizon = method == vtkPostFXSSAOPass::Horizon;
    const std::vector<int> directions =
      horizon ? std::vector<int>{ 1, 2, 3, 4, 6 } : std::vector<int>{ 4, 8, 12, 16, 24, 32 };
    const std::vector<int> steps =
      horizon ? std::vector<int>{ 2, 4, 6, 8, 12, 16 } : std::vector<int>{ 2, 3, 4, 6, 8 };
    for (int d : directions)
    {
      for (int st : steps)
      {
        AOConfiguration c;
        c.Method = method;
        c.Directions = d;
        c.Steps = st;
        methods.push_back(AOMethod(std::to_string(d) + "x" + std::to_string(st),
          CountName(method) + "=" + std::to_string(d) + ";steps=" + std::to_string(st) + ";blur=1",
          c));
      }
    }
  }
  for (const Method& m : Methods())
  {
    if (m.Preset == "k32" || m.Name == "GBufferReadFloor")
    {
      methods.push_back(m);
    }
  }
  return methods;
}

//------------------------------------------------------------------------------
int PostFXBench::RunPresetSearch(vtkRenderWindow* window, Settings settings)
{
  settings.TriangleCounts.clear();
  settings.Resolutions = { settings.ErrorWidth };
  return RunSweep(window, settings, SearchMethods());
}
