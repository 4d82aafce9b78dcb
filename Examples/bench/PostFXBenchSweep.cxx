#include "PostFXBenchSweep.h"

#include "PostFXBenchAccuracy.h"
#include "PostFXBenchEffects.h"
#include "PostFXBenchTiming.h"
#include "PostFXImageWriter.h"
#include "PostFXTimedPass.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <iomanip>
#include <iostream>

//------------------------------------------------------------------------------
void PostFXBench::MeasureErrors(vtkRenderWindow* window, Scene& scene,
  const std::vector<Method>& methods, const Settings& settings, std::map<std::string, Row>& errors)
{
  const int w = settings.ErrorWidth, h = settings.ErrorHeight;
  window->SetSize(w, h);
  window->AddRenderer(scene.Renderer);
  vtkNew<vtkRenderStepsPass> steps;
  const Comparison comparison = Compare(window, scene, steps, settings, settings.ReferenceRays);
  std::string imageError;
  // The best a single-layer screen-space method can do on this scene and size.
  vtkSmartPointer<vtkImageData> limit =
    ScreenSpaceLimit(
      window, scene, steps, settings.ReferenceRays, settings.LimitThickness, settings.LimitLayers);
  const double limitRMSE = ErrorOf(limit, comparison)->GetRMSE();
  std::cout << "  screen-space limit rmse " << std::setprecision(4) << limitRMSE << "\n";
  if (settings.Images)
  {
    vtkNew<vtkFloatArray> values;
    values->DeepCopy(limit->GetPointData()->GetArray("Occlusion"));
    PostFXDemo::WriteGrayImage(values->GetPointer(0), w, h, true,
      settings.Output + "/ao-" + scene.Name + "-screen-limit.png", imageError);
  }

  for (const Method& method : methods)
  {
    if (!method.HasOcclusion)
    {
      continue;
    }
    vtkSmartPointer<vtkRenderPass> chain = method.Make(steps, scene.Radius);
    scene.Renderer->SetPass(chain);
    window->Render();
    vtkNew<vtkImageData> occlusion;
    if (auto* ours = vtkPostFXSSAOPass::SafeDownCast(chain))
    {
      ours->ReadOcclusion(occlusion);
    }
    else
    {
      occlusion->DeepCopy(
        ScalarImage(w, h, OcclusionFromRatio(ReadColor(window), comparison.Plain)));
    }
    if (settings.Images)
    {
      vtkNew<vtkFloatArray> values;
      values->DeepCopy(occlusion->GetPointData()->GetScalars());
      std::string name = method.Name + "-" + method.Preset +
        (method.Params.find("blur=0") != std::string::npos ? "-noblur" : "");
      PostFXDemo::WriteGrayImage(values->GetPointer(0), w, h, true,
        settings.Output + "/ao-" + scene.Name + "-" + name + ".png", imageError);
    }
    vtkSmartPointer<vtkPostFXImageError> error = ErrorOf(occlusion, comparison);
    Row& r = errors[method.Name + "|" + method.Preset + "|" + method.Params];
    r.RMSE = error->GetRMSE();
    r.MAE = error->GetMeanAbsoluteError();
    r.MaxError = error->GetMaxError();
    r.PSNR = error->GetPSNR();
    r.SSIM = error->GetSSIM();
    r.ReferenceRays = settings.ReferenceRays;
    r.NoiseRMS = NoiseRMS(occlusion, comparison);
    r.ScreenLimitRMSE = limitRMSE;
    std::cout << "  " << std::left << std::setw(12) << method.Name << std::setw(6) << method.Preset
              << std::setw(22) << method.Params << " rmse " << std::setprecision(4) << r.RMSE
              << "  ssim " << r.SSIM << "  noise " << r.NoiseRMS << "\n";
    scene.Renderer->SetPass(nullptr);
    chain->ReleaseGraphicsResources(window);
  }
  scene.Renderer->SetPass(nullptr);
  steps->ReleaseGraphicsResources(window);
  window->RemoveRenderer(scene.Renderer);
}

//------------------------------------------------------------------------------
void PostFXBench::MeasureTimes(vtkRenderWindow* window, Scene& scene,
  const std::vector<Method>& methods, const Settings& settings, const std::vector<int>& resolutions,
  const std::map<std::string, Row>& errors, std::vector<Row>& rows)
{
  window->AddRenderer(scene.Renderer);
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<PostFXTimedPass> timed;
  scene.Renderer->SetPass(timed);
  scene.Triangles = CountTriangles(scene.Renderer);

  for (int resolution : resolutions)
  {
    // Timing images keep the error image's aspect ratio.
    const int w = resolution;
    const int h = resolution * settings.ErrorHeight / settings.ErrorWidth;
    window->SetSize(w, h);
    // The configurations take turns in rounds (TimeInterleaved), so that they
    // share the machine's drift (docs/benchmarks/timing.md).
    std::vector<vtkSmartPointer<vtkRenderPass>> chains;
    std::vector<vtkRenderPass*> passes;
    for (const Method& method : methods)
    {
      chains.push_back(method.Make(steps, scene.Radius));
      passes.push_back(chains.back());
    }
    const std::vector<Timing> timings = TimeInterleaved(window, timed, steps, passes, settings);
    for (size_t m = 0; m < methods.size(); ++m)
    {
      const Method& method = methods[m];
      Row r;
      auto found = errors.find(method.Name + "|" + method.Preset + "|" + method.Params);
      if (found != errors.end() && w == settings.ErrorWidth && h == settings.ErrorHeight)
      {
        r = found->second;
      }
      r.Scene = scene.Name;
      r.Method = method.Name;
      r.Preset = method.Preset;
      r.Params = method.Params;
      r.Width = w;
      r.Height = h;
      r.Triangles = scene.Triangles;
      r.T = timings[m];
      std::cout << "  " << scene.Name << " " << w << "x" << h << " " << std::left << std::setw(17)
                << method.Name << std::setw(6) << method.Preset << " AO " << std::fixed
                << std::setprecision(2) << r.T.CPUMedian << " ms (fenced median), " << r.T.GPUMedian
                << " ms (GL timer)\n";
      rows.push_back(r);
    }
    for (vtkRenderPass* chain : passes)
    {
      chain->ReleaseGraphicsResources(window);
    }
  }
  scene.Renderer->SetPass(nullptr);
  timed->ReleaseGraphicsResources(window);
  steps->ReleaseGraphicsResources(window);
  window->RemoveRenderer(scene.Renderer);
}

//------------------------------------------------------------------------------
int PostFXBench::RunSweep(vtkRenderWindow* window, Settings settings, std::vector<Method> methods)
{
  if (!settings.OnlyMethods.empty())
  {
    const std::vector<std::string>& only = settings.OnlyMethods;
    methods.erase(std::remove_if(methods.begin(), methods.end(),
                    [&only](const Method& m) {
                      return std::find(only.begin(), only.end(), m.Name + " " + m.Preset) ==
                        only.end();
                    }),
      methods.end());
    settings.TriangleCounts.clear();
  }
  std::vector<Row> rows;
  std::vector<Scene> scenes = Scenes(settings);
  for (Scene& scene : scenes)
  {
    std::cout << "scene " << scene.Name << " (AO radius " << scene.Radius << ")\n";
    std::map<std::string, Row> errors;
    MeasureErrors(window, scene, methods, settings, errors);
    // Full resolution sweep on the default scene; the error size elsewhere.
    std::vector<int> resolutions = { settings.ErrorWidth };
    if (scene.Name == "default")
    {
      resolutions = settings.Resolutions;
      if (std::find(resolutions.begin(), resolutions.end(), settings.ErrorWidth) ==
        resolutions.end())
      {
        resolutions.insert(resolutions.begin(), settings.ErrorWidth);
      }
    }
    MeasureTimes(window, scene, methods, settings, resolutions, errors, rows);
  }

  // AO time against triangle count, at the error size (no error measured).
  std::vector<Method> scalingMethods;
  for (const Method& m : methods)
  {
    if ((m.Preset == "seed" && m.Params.find("blur=1") != std::string::npos) || m.Preset == "k32" ||
      m.Preset == "High" || m.Name == "GBufferReadFloor")
    {
      scalingMethods.push_back(m);
    }
  }
  for (long triangles : settings.TriangleCounts)
  {
    Scene scene = TriangleScene(triangles);
    std::cout << "scene " << scene.Name << "\n";
    MeasureTimes(window, scene, scalingMethods, settings, { settings.ErrorWidth }, {}, rows);
  }

  WriteCSV(settings.Output + "/results.csv", rows);
  if (settings.OnlyMethods.empty() && !settings.PresetSearch)
  {
    WriteEffects(window, settings);
  }
  for (const Scene& scene : scenes)
  {
    ParetoChart(settings.Output, scene.Name, rows, settings);
  }
  ScalingChart(
    settings.Output + "/scaling-pixels.png", "AO time vs pixel count (scene 'default')",
    "megapixels", rows, [](const Row& r) { return r.Scene == "default"; },
    [](const Row& r) { return r.Width * r.Height * 1e-6; }, true);
  ScalingChart(
    settings.Output + "/scaling-triangles.png",
    "AO time vs triangle count (" + std::to_string(settings.ErrorWidth) + "x" +
      std::to_string(settings.ErrorHeight) + ")",
    "triangles", rows, [](const Row& r) { return r.Scene.rfind("sphere-", 0) == 0; },
    [](const Row& r) { return static_cast<double>(r.Triangles); }, true);
  std::cout << "wrote " << settings.Output << "/results.csv"
            << (settings.OnlyMethods.empty() ? ", effects.csv" : "") << " and charts\n";
  return 0;
}
