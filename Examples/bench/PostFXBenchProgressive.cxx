#include "PostFXBenchProgressive.h"

#include "PostFXBenchAccuracy.h"
#include "PostFXBenchConfigurations.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <iomanip>
#include <iostream>

//------------------------------------------------------------------------------
void PostFXBench::MeasureProgressive(vtkRenderWindow* window, Scene& scene,
  const Settings& settings, std::vector<ProgressiveRow>& rows)
{
  const int w = settings.ErrorWidth, h = settings.ErrorHeight;
  window->SetSize(w, h);
  window->AddRenderer(scene.Renderer);
  vtkNew<vtkRenderStepsPass> steps;
  const Comparison comparison =
    Compare(window, scene, steps, settings, settings.ProgressiveReferenceRays);
  for (int method = 0; method < vtkPostFXSSAOPass::GetNumberOfMethods(); ++method)
  {
    for (bool blur : { true, false })
    {
      AOConfiguration c;
      c.Method = method;
      c.Quality = vtkPostFXSSAOPass::High;
      c.Blur = blur ? 1 : 0;
      c.ComputeEveryFrame = false;
      c.ProgressiveFrames = 2 * settings.ProgressiveFrames;
      vtkSmartPointer<vtkPostFXSSAOPass> ao = MakeAO(c, steps, scene.Radius);
      scene.Renderer->SetPass(ao);
      ProgressiveRow r;
      r.Scene = scene.Name;
      r.Method = vtkPostFXSSAOPass::GetMethodName(method);
      r.Preset = vtkPostFXSSAOPass::GetMethodUsesQuality(method) ? "High" : "seed";
      r.Blur = blur;
      std::vector<vtkSmartPointer<vtkImageData>> averages;
      for (int frame = 1; frame <= 2 * settings.ProgressiveFrames; ++frame)
      {
        window->Render();
        vtkNew<vtkImageData> occlusion;
        ao->ReadOcclusion(occlusion);
        if (frame > settings.ProgressiveFrames)
        {
          continue;
        }
        averages.push_back(occlusion);
        vtkSmartPointer<vtkPostFXImageError> error = ErrorOf(occlusion, comparison);
        r.Frame = frame;
        r.Accumulated = ao->GetStatistics().AccumulatedFrames;
        r.RMSE = error->GetRMSE();
        r.SSIM = error->GetSSIM();
        rows.push_back(r);
      }
      vtkNew<vtkImageData> converged;
      ao->ReadOcclusion(converged);
      Comparison own = comparison;
      own.Reference = converged;
      for (int frame = 1; frame <= settings.ProgressiveFrames; ++frame)
      {
        rows[rows.size() - settings.ProgressiveFrames + frame - 1].Noise =
          ErrorOf(averages[frame - 1], own)->GetRMSE();
      }
      const ProgressiveRow& first = rows[rows.size() - settings.ProgressiveFrames];
      const ProgressiveRow& last = rows.back();
      std::cout << "  " << std::left << std::setw(11) << r.Method
                << (blur ? "blur    " : "no blur ") << "rmse " << std::setprecision(4) << first.RMSE
                << " (1 frame) -> " << last.RMSE << " (" << last.Accumulated << " frames); noise "
                << first.Noise << " -> " << last.Noise << "\n";
      scene.Renderer->SetPass(nullptr);
      ao->ReleaseGraphicsResources(window);
    }
  }
  steps->ReleaseGraphicsResources(window);
  window->RemoveRenderer(scene.Renderer);
}

//------------------------------------------------------------------------------
int PostFXBench::RunProgressive(vtkRenderWindow* window, const Settings& settings)
{
  std::vector<ProgressiveRow> rows;
  std::vector<Scene> scenes = Scenes(settings);
  for (Scene& scene : scenes)
  {
    std::cout << "scene " << scene.Name << " (AO radius " << scene.Radius << "), progressive\n";
    MeasureProgressive(window, scene, settings, rows);
    ProgressiveCharts(settings.Output, scene.Name, rows, settings);
  }
  WriteProgressiveCSV(settings.Output + "/progressive.csv", rows);
  std::cout << "wrote " << settings.Output << "/progressive.csv and charts\n";
  return 0;
}
