#include "PostFXBenchPresetSearch.h"

#include "PostFXBenchSweep.h"

#include "vtkNew.h"
#include "vtkPostFXSSAOPass.h"

#include <fstream>
#include <iostream>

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
// presets.csv (method,quality,preset): the presets in force, from the method
// table, so that preset_search.py compares the search with them.
bool PostFXBench::WritePresets(const std::string& path)
{
  std::ofstream csv(path);
  csv << "method,quality,preset\n";
  static const char* const qualities[] = { "Low", "Medium", "High", "Ultra" };
  vtkNew<vtkPostFXSSAOPass> ao;
  for (int method = 0; method < vtkPostFXSSAOPass::GetNumberOfMethods(); ++method)
  {
    if (!vtkPostFXSSAOPass::GetMethodUsesQuality(method))
    {
      continue;
    }
    ao->SetMethod(method);
    for (int quality = vtkPostFXSSAOPass::Low; quality <= vtkPostFXSSAOPass::Ultra; ++quality)
    {
      ao->SetQuality(quality);
      int directions = 0, steps = 0;
      ao->GetSampleCounts(directions, steps);
      csv << vtkPostFXSSAOPass::GetMethodName(method) << "," << qualities[quality] << ","
          << directions << "x" << steps << "\n";
    }
  }
  return static_cast<bool>(csv);
}

//------------------------------------------------------------------------------
int PostFXBench::RunPresetSearch(vtkRenderWindow* window, Settings settings)
{
  if (!WritePresets(settings.Output + "/presets.csv"))
  {
    std::cerr << "postfx-bench: cannot write " << settings.Output << "/presets.csv\n";
    return 1;
  }
  settings.TriangleCounts.clear();
  settings.Resolutions = { settings.ErrorWidth };
  return RunSweep(window, settings, SearchMethods());
}
