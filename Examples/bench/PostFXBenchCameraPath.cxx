#include "PostFXBenchCameraPath.h"

#include "PostFXBenchAccuracy.h"
#include "PostFXBenchConfigurations.h"
#include "PostFXBenchScenes.h"
#include "PostFXBenchTiming.h"
#include "PostFXCharts.h"
#include "PostFXDemoScene.h"
#include "PostFXTimedPass.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>

namespace
{
using namespace PostFXBench;

const int WarmUpFrames = 5; // frames 1-5 fill the history: left out of the means

struct PathRow
{
  std::string Scene, Config;
  int Frame = 0;
  double RMSE = NaN, Flicker = NaN, ChangingRMSE = NaN, Milliseconds = NaN;
};

// One configuration along the path: its chain lives for the whole path, so
// that a temporal history carries from frame to frame.
struct PathConfig
{
  std::string Name;
  vtkSmartPointer<vtkRenderPass> Chain;
  vtkSmartPointer<vtkImageData> Last; // the previous frame's occlusion
};

std::vector<PathConfig> MakeConfigs(vtkRenderPass* steps, double radius)
{
  std::vector<PathConfig> configs;
  for (const Method& m : Methods())
  {
    if (m.Name == "vtkSSAOPass" && m.Preset == "k32")
    {
      configs.push_back({ "vtkSSAOPass k32", m.Make(steps, radius), nullptr });
    }
  }
  for (int quality : { vtkPostFXSSAOPass::High, vtkPostFXSSAOPass::Low })
  {
    for (bool temporal : { false, true })
    {
      AOConfiguration c;
      c.Method = vtkPostFXSSAOPass::Horizon;
      c.Quality = quality;
      c.Temporal = temporal;
      const std::string name = std::string("Horizon ") +
        (quality == vtkPostFXSSAOPass::High ? "High" : "Low") + (temporal ? " + Temporal" : "");
      configs.push_back({ name, MakeAO(c, steps, radius).Get(), nullptr });
    }
  }
  // The cheapest candidate: a quarter of the pixels, and of the temporal pass's.
  AOConfiguration half;
  half.Method = vtkPostFXSSAOPass::Horizon;
  half.Quality = vtkPostFXSSAOPass::Low;
  half.HalfResolution = true;
  half.Temporal = true;
  configs.push_back({ "Horizon Low-half + Temporal", MakeAO(half, steps, radius).Get(), nullptr });
  return configs;
}

// The camera step of a path (and a clipping range that follows it).
std::function<void()> CameraStep(const std::string& path, vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  if (path == "orbit")
  {
    return [=] {
      camera->Azimuth(1.0);
      renderer->ResetCameraClippingRange();
    };
  }
  if (path == "dolly")
  {
    return [=] {
      camera->Dolly(1.015);
      renderer->ResetCameraClippingRange();
    };
  }
  return [=] {
    // Sideways by 1% of the viewing distance, the view direction kept.
    double right[3], up[3], position[3], focal[3];
    camera->GetViewUp(up);
    camera->GetDirectionOfProjection(position);
    right[0] = position[1] * up[2] - position[2] * up[1];
    right[1] = position[2] * up[0] - position[0] * up[2];
    right[2] = position[0] * up[1] - position[1] * up[0];
    const double step = 0.01 * camera->GetDistance();
    camera->GetPosition(position);
    camera->GetFocalPoint(focal);
    for (int i = 0; i < 3; ++i)
    {
      position[i] += step * right[i];
      focal[i] += step * right[i];
    }
    camera->SetPosition(position);
    camera->SetFocalPoint(focal);
    renderer->ResetCameraClippingRange();
  };
}

double Value(vtkImageData* image, vtkIdType i)
{
  return image->GetPointData()->GetScalars()->GetComponent(i, 0);
}

// flicker and changing_rmse of `now` after `before`, against their references.
void Motion(vtkImageData* now, vtkImageData* before, const Comparison& truth,
  const Comparison& lastTruth, PathRow& r)
{
  double flicker = 0.0, changing = 0.0;
  long steady = 0, moving = 0;
  const vtkIdType pixels = static_cast<vtkIdType>(truth.Width) * truth.Height;
  for (vtkIdType i = 0; i < pixels; ++i)
  {
    if (Value(truth.Mask, i) < 0.5 || Value(lastTruth.Mask, i) < 0.5)
    {
      continue;
    }
    const double referenceChange = Value(truth.Reference, i) - Value(lastTruth.Reference, i);
    if (std::abs(referenceChange) <= 0.1)
    {
      const double d = (Value(now, i) - Value(before, i)) - referenceChange;
      flicker += d * d;
      ++steady;
    }
    else
    {
      const double d = Value(now, i) - Value(truth.Reference, i);
      changing += d * d;
      ++moving;
    }
  }
  r.Flicker = steady ? std::sqrt(flicker / steady) : NaN;
  r.ChangingRMSE = moving ? std::sqrt(changing / moving) : NaN;
}

void RunScene(vtkRenderWindow* window, Scene& scene, const std::string& path, bool movingBall,
  const Settings& settings, std::vector<PathRow>& rows)
{
  window->SetSize(settings.ErrorWidth, settings.ErrorHeight);
  window->AddRenderer(scene.Renderer);
  vtkNew<vtkCamera> start;
  start->DeepCopy(scene.Renderer->GetActiveCamera());
  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<PostFXTimedPass> timed;
  std::vector<PathConfig> configs = MakeConfigs(steps, scene.Radius);
  const std::function<void()> moveCamera = CameraStep(path, scene.Renderer);
  vtkActor* ball = movingBall
    ? vtkActor::SafeDownCast(scene.Renderer->GetActors()->GetItemAsObject(1))
    : nullptr;
  const std::string name = scene.Name + (movingBall ? "-moving" : "");
  std::cout << "scene " << name << ", path " << path << ", " << settings.PathFrames << " frames\n";
  Comparison lastTruth;
  for (int frame = 1; frame <= settings.PathFrames; ++frame)
  {
    moveCamera();
    if (ball)
    {
      ball->AddPosition(0.08, 0.0, 0.0);
    }
    const Comparison truth = Compare(window, scene, steps, settings, settings.ReferenceRays);
    timed->SetDelegatePass(steps);
    scene.Renderer->SetPass(timed);
    window->Render();
    const double plainMs = timed->GetLastCPUMilliseconds();
    for (PathConfig& config : configs)
    {
      timed->SetDelegatePass(config.Chain);
      window->Render();
      PathRow r;
      r.Scene = name;
      r.Config = config.Name;
      r.Frame = frame;
      r.Milliseconds = timed->GetLastCPUMilliseconds() - plainMs;
      vtkNew<vtkImageData> occlusion;
      if (auto* ours = vtkPostFXSSAOPass::SafeDownCast(config.Chain))
      {
        ours->ReadOcclusion(occlusion);
      }
      else
      {
        occlusion->DeepCopy(ScalarImage(settings.ErrorWidth, settings.ErrorHeight,
          OcclusionFromRatio(ReadColor(window), truth.Plain)));
      }
      r.RMSE = ErrorOf(occlusion, truth)->GetRMSE();
      if (config.Last)
      {
        Motion(occlusion, config.Last, truth, lastTruth, r);
      }
      config.Last = occlusion;
      rows.push_back(r);
    }
    lastTruth = truth;
  }
  scene.Renderer->SetPass(nullptr);
  for (PathConfig& config : configs)
  {
    config.Chain->ReleaseGraphicsResources(window);
  }
  timed->ReleaseGraphicsResources(window);
  steps->ReleaseGraphicsResources(window);
  scene.Renderer->GetActiveCamera()->DeepCopy(start);
  if (ball)
  {
    ball->AddPosition(-0.08 * settings.PathFrames, 0.0, 0.0);
  }
  window->RemoveRenderer(scene.Renderer);
}

// Means over the frames after the warm-up, per scene and configuration.
void Summarize(const std::vector<PathRow>& rows, const std::string& path)
{
  struct Sums
  {
    double RMSE = 0, Flicker = 0, Changing = 0;
    std::vector<double> Ms;
    int N = 0, Changes = 0;
  };
  std::map<std::string, std::map<std::string, Sums>> table;
  for (const PathRow& r : rows)
  {
    if (r.Frame <= WarmUpFrames)
    {
      continue;
    }
    Sums& s = table[r.Scene][r.Config];
    s.RMSE += r.RMSE;
    s.Flicker += r.Flicker;
    if (!std::isnan(r.ChangingRMSE))
    {
      s.Changing += r.ChangingRMSE;
      ++s.Changes;
    }
    s.Ms.push_back(r.Milliseconds);
    ++s.N;
  }
  std::cout << "path " << path << ": means over frames " << WarmUpFrames + 1 << "+\n";
  for (const auto& scene : table)
  {
    for (const auto& config : scene.second)
    {
      const Sums& s = config.second;
      std::cout << "  " << std::left << std::setw(16) << scene.first << std::setw(26)
                << config.first << std::fixed << std::setprecision(4) << "rmse " << s.RMSE / s.N
                << "  flicker " << s.Flicker / s.N << "  changing "
                << (s.Changes ? s.Changing / s.Changes : NaN) << "  ms " << std::setprecision(2)
                << Median(s.Ms) << "\n";
    }
  }
}

void WriteCSV(const std::string& file, const std::vector<PathRow>& rows)
{
  std::ofstream out(file);
  out << "scene,config,frame,rmse,flicker,changing_rmse,ms\n";
  for (const PathRow& r : rows)
  {
    out << r.Scene << "," << r.Config << "," << r.Frame << "," << r.RMSE << "," << r.Flicker << ","
        << r.ChangingRMSE << "," << r.Milliseconds << "\n";
  }
}

void Chart(const std::string& dir, const std::string& scene, const std::string& path,
  const std::vector<PathRow>& rows, const Settings& settings)
{
  std::map<std::string, Series> byConfig;
  for (const PathRow& r : rows)
  {
    if (r.Scene != scene)
    {
      continue;
    }
    Series& s = byConfig[r.Config];
    s.Name = r.Config;
    s.Line = true;
    s.Highlight = r.Config.find("Temporal") != std::string::npos;
    s.X.push_back(r.Frame);
    s.Y.push_back(r.RMSE);
  }
  std::vector<Series> series;
  for (auto& entry : byConfig)
  {
    series.push_back(entry.second);
  }
  ChartSpec spec;
  spec.Title = "AO along a camera path: '" + scene + "', " + path + ", " +
    std::to_string(settings.ErrorWidth) + "x" + std::to_string(settings.ErrorHeight);
  spec.XLabel = "frame";
  spec.YLabel = "RMSE vs the frame's ray-traced reference";
  std::string error;
  if (!WriteChart(dir + "/temporal-" + scene + "-" + path + ".png", spec, series, error))
  {
    std::cerr << "postfx-bench: " << error << "\n";
  }
}
}

//------------------------------------------------------------------------------
int PostFXBench::RunCameraPath(vtkRenderWindow* window, const Settings& given)
{
  Settings settings = given;
  if (!settings.Quick)
  {
    settings.ErrorWidth = settings.PathWidth;
    settings.ErrorHeight = settings.PathHeight;
  }
  std::vector<PathRow> rows;
  std::vector<Scene> scenes = Scenes(settings);
  for (Scene& scene : scenes)
  {
    RunScene(window, scene, settings.CameraPath, false, settings, rows);
    Chart(settings.Output, scene.Name, settings.CameraPath, rows, settings);
  }
  Scene moving;
  moving.Name = "default";
  moving.Renderer = vtkSmartPointer<vtkRenderer>::New();
  moving.Radius = PostFXDemo::BuildDefaultScene(moving.Renderer);
  RunScene(window, moving, settings.CameraPath, true, settings, rows);
  Chart(settings.Output, "default-moving", settings.CameraPath, rows, settings);
  WriteCSV(settings.Output + "/temporal.csv", rows);
  Summarize(rows, settings.CameraPath);
  std::cout << "wrote " << settings.Output << "/temporal.csv and charts\n";
  return 0;
}
