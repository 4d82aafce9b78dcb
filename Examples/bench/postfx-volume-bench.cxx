// postfx-volume-bench: what PostFX costs on a volume rendering, and how
// accurate its volume AO is.
//
//   postfx-volume-bench --output DIR [--data DIR] [--size WxH] [--frames N] [--runs N]
//   postfx-volume-bench --accuracy --output DIR [--data DIR] [--size WxH] [--rays N]
//                       [--frames N] [--runs N] [--scene NAME] [--threshold T]
//
// --accuracy: every AO method and quality against vtkPostFXVolumeReferenceAO
// on five volumes, at 320x240 by default (PostFXVolumeAccuracy.h).
//
// The CT head (headsq, "bone" preset) at 1024x768 by default, rendered by
// VTK's GPU ray caster (a) without PostFX, (b) through the G-buffer capture
// only (the geometry targets written by the volume shader, then one
// full-screen copy to the window: PostFXFloorPass), (c) with Horizon AO
// (High), (d) the same with the volume occlusion traced (8 rays), and with
// VTK >= 9.4 (e) VTK's vtkSSAOPass, which gives volumes AO
// from that version on (VolumeOpacityThreshold), same radius. Frames interleave the configurations
// and turn the camera a little each time (nothing may be reused), each timed between glFinish()
// calls around the renderer's pass. Writes volume.csv (one row per configuration and run: median
// and min frame ms, ratio to (a)) and volume.png (a chart).
#include "PostFXBenchTiming.h"
#include "PostFXCharts.h"
#include "PostFXDataRoot.h"
#include "PostFXFloorPass.h"
#include "PostFXTimedPass.h"
#include "PostFXVolumeAccuracy.h"
#include "PostFXVolumeReader.h"
#include "PostFXVolumeScene.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSmartVolumeMapper.h"
#include "vtkVersionMacros.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"

// vtkSSAOPass occludes volumes from VTK 9.4 on: the other volume AO to time.
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
#define POSTFX_VTK_VOLUME_SSAO 1
#include "vtkSSAOPass.h"
#else
#define POSTFX_VTK_VOLUME_SSAO 0
#endif

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
const int WarmUpFrames = 2;

struct Settings
{
  std::string Output;
  std::string Data = PostFXDemo::DefaultDataRoot();
  int Width = 1024, Height = 768;
  int Frames = 8; // timed frames per configuration and run (after 2 warm-up frames)
  int Runs = 3;
};

int Usage(const std::string& problem)
{
  std::cerr << "postfx-volume-bench: " << problem << "\n"
            << "usage: postfx-volume-bench --output DIR [--data DIR] [--size WxH] [--frames N] "
               "[--runs N]\n"
            << "       postfx-volume-bench --accuracy --output DIR [--data DIR] [--size WxH] "
               "[--rays N] [--frames N] [--runs N] [--scene NAME] [--threshold T]\n";
  return 2;
}
}

int main(int argc, char* argv[])
{
  Settings settings;
  PostFXBench::VolumeAccuracySettings accuracy;
  bool runAccuracy = false, sizeGiven = false, framesGiven = false;
  for (int i = 1; i < argc; ++i)
  {
    const std::string flag = argv[i];
    const bool hasValue = i + 1 < argc;
    if (flag == "--accuracy")
      runAccuracy = true;
    else if (flag == "--rays" && hasValue)
      accuracy.Rays = std::max(1, std::atoi(argv[++i]));
    else if (flag == "--scene" && hasValue)
      accuracy.Only = argv[++i];
    else if (flag == "--threshold" && hasValue)
    {
      accuracy.Threshold = std::atof(argv[++i]);
      if (!(accuracy.Threshold >= 0.01 && accuracy.Threshold <= 0.99))
        return Usage("--threshold takes an opacity in [0.01, 0.99]");
    }
    else if (flag == "--output" && hasValue)
      settings.Output = argv[++i];
    else if (flag == "--data" && hasValue)
      settings.Data = argv[++i];
    else if (flag == "--size" && hasValue)
    {
      char x = 0;
      std::istringstream in(argv[++i]);
      if (!(in >> settings.Width >> x >> settings.Height) || settings.Width < 1 ||
        settings.Height < 1)
        return Usage("bad --size");
      sizeGiven = true;
    }
    else if (flag == "--frames" && hasValue)
    {
      settings.Frames = std::max(1, std::atoi(argv[++i]));
      framesGiven = true;
    }
    else if (flag == "--runs" && hasValue)
      settings.Runs = std::max(1, std::atoi(argv[++i]));
    else
      return Usage("unknown or incomplete flag '" + flag + "'");
  }
  if (settings.Output.empty())
  {
    return Usage("--output DIR is required");
  }
  std::error_code error;
  std::filesystem::create_directories(settings.Output, error);
  if (error)
  {
    std::cerr << "postfx-volume-bench: cannot create '" << settings.Output
              << "': " << error.message() << "\n";
    return 1;
  }

  if (settings.Data.empty())
  {
    return Usage(
      "no sample data found beside the executable or in the source tree: give --data DIR");
  }
  std::cout << "postfx-volume-bench: data from " << settings.Data << "\n";
  if (runAccuracy)
  {
    accuracy.Output = settings.Output;
    accuracy.Data = settings.Data;
    accuracy.Runs = settings.Runs;
    if (sizeGiven)
    {
      accuracy.Width = settings.Width;
      accuracy.Height = settings.Height;
    }
    if (framesGiven)
    {
      accuracy.Frames = settings.Frames;
    }
    return PostFXBench::RunVolumeAccuracy(accuracy);
  }
  std::string problem;
  vtkSmartPointer<vtkImageData> image =
    PostFXDemo::ReadVolume(settings.Data + "/volumes/headsq/quarter.1", problem);
  vtkSmartPointer<vtkVolume> volume = image
    ? PostFXDemo::MakeVolume(image, "bone", vtkVolumeMapper::COMPOSITE_BLEND, problem)
    : nullptr;
  if (!volume)
  {
    std::cerr << "postfx-volume-bench: " << problem << "\n";
    return 1;
  }
  // A fixed sample distance (VTK's default of 1 world unit, here 1 mm): the
  // mapper must not trade samples for time between the configurations.
  if (auto* mapper = vtkVolumeMapper::SafeDownCast(volume->GetMapper()))
  {
    if (auto* smart = vtkSmartVolumeMapper::SafeDownCast(mapper))
    {
      smart->AutoAdjustSampleDistancesOff();
      smart->SetSampleDistance(1.0);
    }
  }
  vtkNew<vtkRenderer> renderer;
  const double radius = PostFXDemo::BuildVolumeScene(renderer, volume, nullptr, 2, -1);
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  window->SetSize(settings.Width, settings.Height);
  window->AddRenderer(renderer);

  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<PostFXFloorPass> capture;
  capture->ReadNormals = true; // the geometry targets, as the AO methods read them
  capture->SetDelegatePass(steps);
  vtkNew<vtkPostFXSSAOPass> ao;
  ao->SetMethod(vtkPostFXSSAOPass::Horizon);
  ao->SetQuality(vtkPostFXSSAOPass::High);
  ao->SetRadius(radius);
  ao->SetDelegatePass(steps);
  vtkNew<vtkPostFXSSAOPass> traced; // the same, with the volume occlusion traced in the capture
  traced->SetMethod(vtkPostFXSSAOPass::Horizon);
  traced->SetQuality(vtkPostFXSSAOPass::High);
  traced->SetRadius(radius);
  traced->SetVolumeOcclusionRays(8);
  traced->SetDelegatePass(steps);
  struct Configuration
  {
    const char* Name;
    vtkRenderPass* Pass;
    std::vector<double> Milliseconds;
  };
  std::vector<Configuration> configurations = { { "volume", steps, {} },
    { "volume+capture", capture, {} }, { "volume+capture+horizon_ao", ao, {} },
    { "volume+capture+horizon_ao+volume_occlusion_8", traced, {} } };
#if POSTFX_VTK_VOLUME_SSAO
  vtkNew<vtkSSAOPass> vtkAO;
  vtkAO->SetRadius(radius);
  vtkAO->SetVolumeOpacityThreshold(0.9); // VTK's default, stated: where the volume's surface is
  vtkAO->SetDelegatePass(steps);
  configurations.push_back({ "volume+vtkssaopass", vtkAO, {} });
#endif

  vtkNew<PostFXTimedPass> timed;
  renderer->SetPass(timed);
  std::ofstream csv(settings.Output + "/volume.csv");
  csv << "run,configuration,width,height,frames,median_ms,min_ms,ratio_median,ratio_min\n";
  std::vector<PostFXBench::Series> series;
  for (int run = 0; run < settings.Runs; ++run)
  {
    series.push_back({ "run " + std::to_string(run + 1), {}, {}, true, false });
  }
  for (int run = 0; run < settings.Runs; ++run)
  {
    for (Configuration& c : configurations)
    {
      c.Milliseconds.clear();
    }
    for (int frame = 0; frame < WarmUpFrames + settings.Frames; ++frame)
    {
      for (Configuration& c : configurations)
      {
        renderer->GetActiveCamera()->Azimuth(0.5); // a new view: nothing reusable
        timed->SetDelegatePass(c.Pass);
        window->Render();
        if (frame >= WarmUpFrames)
        {
          c.Milliseconds.push_back(timed->GetLastCPUMilliseconds());
        }
      }
    }
    const double baseMedian = PostFXBench::Median(configurations[0].Milliseconds);
    const double baseMin = *std::min_element(
      configurations[0].Milliseconds.begin(), configurations[0].Milliseconds.end());
    for (size_t i = 0; i < configurations.size(); ++i)
    {
      const Configuration& c = configurations[i];
      const double median = PostFXBench::Median(c.Milliseconds);
      const double min = *std::min_element(c.Milliseconds.begin(), c.Milliseconds.end());
      csv << run << "," << c.Name << "," << settings.Width << "," << settings.Height << ","
          << settings.Frames << "," << median << "," << min << "," << median / baseMedian << ","
          << min / baseMin << "\n";
      std::printf("run %d %-28s median %8.2f ms  min %8.2f ms  ratio %.3f (min %.3f)\n", run,
        c.Name, median, min, median / baseMedian, min / baseMin);
      series[run].X.push_back(static_cast<double>(i));
      series[run].Y.push_back(median / baseMedian);
    }
  }
  renderer->SetPass(nullptr);
  timed->SetDelegatePass(nullptr);
  capture->ReleaseGraphicsResources(window);
  ao->ReleaseGraphicsResources(window);
  traced->ReleaseGraphicsResources(window);
#if POSTFX_VTK_VOLUME_SSAO
  vtkAO->ReleaseGraphicsResources(window);
#endif
  steps->ReleaseGraphicsResources(window);

  PostFXBench::ChartSpec spec;
  spec.Title = "CT head volume, " + std::to_string(settings.Width) + "x" +
    std::to_string(settings.Height) + ": frame time / plain volume frame (median per run)";
  spec.XLabel = "0 = volume, 1 = + G-buffer capture, 2 = + Horizon AO (High), 3 = + volume "
                "occlusion (8 rays)";
  if (POSTFX_VTK_VOLUME_SSAO)
  {
    spec.XLabel += ", 4 = vtkSSAOPass";
  }
  spec.YLabel = "ratio to the volume alone";
  if (!PostFXBench::WriteChart(settings.Output + "/volume.png", spec, series, problem))
  {
    std::cerr << "postfx-volume-bench: " << problem << "\n";
    return 1;
  }
  std::cout << "wrote " << settings.Output << "/volume.csv and volume.png\n";
  return 0;
}
