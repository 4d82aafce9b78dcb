// postfx-bench: time against error for every AO method, against a ray-traced
// reference, with VTK's own vtkSSAOPass as the yardstick, all in one process.
//
//   postfx-bench [--quick] [--images] [--effects-only | --progressive-only | --profile |
//                --methods 'Method Preset,...' | --camera-path orbit|dolly|pan [--frames N]]
//                [--scenes 'name,...'] [--rounds N] --output DIR [--data DIR]
//   postfx-bench --list-methods | --help
//
// Writes DIR/results.csv and PNG charts: pareto-<scene>.png (AO time against
// RMSE, Pareto front dashed), scaling-pixels.png and scaling-triangles.png;
// and DIR/effects.csv: bloom methods (time and spread), the cost of enabled
// effects with nothing to do, unchanged frames, and the price of capturing.
// --progressive-only writes DIR/progressive.csv and progressive-<scene>.png,
// progressive-noise-<scene>.png instead: the progressive mode's error against
// the reference, and its noise, against the number of frames averaged.
// --profile writes DIR/profile.csv (chain,stage,width,height,ms_median,ms_min),
// DIR/passes.csv (full-screen passes per frame) and DIR/profile.png instead: the
// glFinish-fenced self time of every stage of the default chains at 512x384,
// 1280x720 and 1920x1080 (PostFXBenchProfile.h).
// --camera-path writes DIR/temporal.csv and temporal-<scene>-<path>.png instead:
// AO along a camera path, each frame against its own reference (temporal AO
// against the frame alone; PostFXBenchCameraPath.h).
// --list-methods prints the PostFX AO methods' names (the rows they get), one a line.
//
// AO time is the glFinish-fenced time of a frame with the AO pass minus that of
// the same frame without it: the median of the paired differences (each AO
// frame against the mean of the plain frames just before and after it) and the
// difference of the minima. The configurations of a scene and size take turns
// in rounds (--rounds, 3 by default; each turn 1 untimed and 5 timed pairs,
// after an untimed turn of 3 pairs each), so that the machine's drift is shared
// between them (PostFXBenchTiming.h). The GL_TIME_ELAPSED times are written
// too (gpu_ms_*), but on Mesa's llvmpipe they miss rendering that is still binned when the query
// ends (a plain frame reads 0.01 ms there), so the fenced time leads. Errors are measured on
// occlusion (not composited color) over pixels the reference covers and the plain render lights.
//
// The work is split by job under Examples/bench/: PostFXBenchConfigurations
// (the AO configurations and their one factory), PostFXBenchScenes,
// PostFXBenchTiming, PostFXBenchAccuracy, PostFXBenchReport (CSV and charts),
// and one file per mode: PostFXBenchSweep, PostFXBenchPresetSearch,
// PostFXBenchProgressive, PostFXBenchEffects, PostFXBenchProfile, PostFXBenchCameraPath.
// This file parses and dispatches.
#include "PostFXBenchCameraPath.h"
#include "PostFXBenchConfigurations.h"
#include "PostFXBenchEffects.h"
#include "PostFXBenchPresetSearch.h"
#include "PostFXBenchProfile.h"
#include "PostFXBenchScenes.h"
#include "PostFXBenchProgressive.h"
#include "PostFXBenchSettings.h"
#include "PostFXBenchSweep.h"

#include "vtkNew.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderWindow.h"

#include <algorithm>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>

namespace
{
const char* const UsageText =
  "usage: postfx-bench [--quick] [--images] [--effects-only | --progressive-only |\n"
  "                    --profile | --preset-search | --methods 'Method Preset,...']\n"
  "                    [--scenes 'name,...'] [--limit-thickness T] [--limit-layers 1|2]\n"
  "                    [--camera-path orbit|dolly|pan [--frames N]] [--rounds N]\n"
  "                    --output DIR [--data DIR]\n"
  "       postfx-bench --list-methods | --help\n"
  "  --rounds N  rounds of the sweep's AO timing: the configurations of a scene\n"
  "              and size take turns N times, 5 timed (plain, AO) pairs a turn\n"
  "              (default 3; --quick: 1 round of 3 pairs)\n"
  "  --scenes L  only these scenes (comma-separated): default, bunny, horse,\n"
  "              human (the four of a default run) and boxes (held out)\n"
  "  --limit-thickness T  the screen-space limit (screen_limit_rmse) with each\n"
  "              visible patch solid T AO radii behind it (default 0: a shell;\n"
  "              'inf' for a height field)\n"
  "  --limit-layers 2  the screen-space limit over two depth layers: each pixel\n"
  "              solid back to the second layer (T where nothing is behind)\n"
  "  --camera-path P  AO in motion along path P, each frame against its own\n"
  "              reference, temporal AO against the frame alone: temporal.csv\n"
  "  --frames N  frames of the camera path (default 24; --quick: 8)\n";

int Usage(const std::string& problem)
{
  std::cerr << "postfx-bench: " << problem << "\n" << UsageText;
  return 2;
}

// The setting a flag without a value turns on, or nullptr.
bool PostFXBench::Settings::*Switch(const std::string& flag)
{
  using Settings = PostFXBench::Settings;
  static const std::pair<const char*, bool Settings::*> switches[] = {
    { "--quick", &Settings::Quick },
    { "--images", &Settings::Images },
    { "--effects-only", &Settings::EffectsOnly },
    { "--progressive-only", &Settings::ProgressiveOnly },
    { "--profile", &Settings::Profile },
    { "--preset-search", &Settings::PresetSearch },
  };
  for (const auto& entry : switches)
  {
    if (flag == entry.first)
    {
      return entry.second;
    }
  }
  return nullptr;
}
}

int main(int argc, char* argv[])
{
  PostFXBench::Settings settings;
  int rounds = 0; // --rounds, 0: the default
  int frames = 0; // --frames, 0: the default
  for (int i = 1; i < argc; ++i)
  {
    const std::string flag = argv[i];
    if (flag == "--help" || flag == "-h")
    {
      std::cout << UsageText;
      return 0;
    }
    else if (flag == "--list-methods")
    {
      for (int method = 0; method < vtkPostFXSSAOPass::GetNumberOfMethods(); ++method)
      {
        std::cout << vtkPostFXSSAOPass::GetMethodName(method) << "\n";
      }
      return 0;
    }
    else if (bool PostFXBench::Settings::*on = Switch(flag))
    {
      settings.*on = true;
    }
    else if (flag == "--methods" && i + 1 < argc)
    {
      std::stringstream list(argv[++i]);
      for (std::string name; std::getline(list, name, ',');)
      {
        settings.OnlyMethods.push_back(name);
      }
    }
    else if (flag == "--scenes" && i + 1 < argc)
    {
      std::stringstream list(argv[++i]);
      const std::vector<std::string> known = PostFXBench::SceneNames();
      for (std::string name; std::getline(list, name, ',');)
      {
        if (std::find(known.begin(), known.end(), name) == known.end())
        {
          return Usage("--scenes: no scene '" + name +
            "' (default, bunny, horse, human, boxes)");
        }
        settings.OnlyScenes.push_back(name);
      }
    }
    else if (flag == "--limit-thickness" && i + 1 < argc)
    {
      char* end = nullptr;
      settings.LimitThickness = std::strtod(argv[++i], &end);
      if (end == argv[i] || *end != '\0' || !(settings.LimitThickness >= 0.0))
      {
        return Usage("--limit-thickness needs a thickness >= 0 in AO radii, not '" +
          std::string(argv[i]) + "'");
      }
    }
    else if (flag == "--limit-layers" && i + 1 < argc)
    {
      const std::string layers = argv[++i];
      if (layers != "1" && layers != "2")
      {
        return Usage("--limit-layers needs 1 or 2, not '" + layers + "'");
      }
      settings.LimitLayers = layers == "2" ? 2 : 1;
    }
    else if (flag == "--camera-path" && i + 1 < argc)
    {
      settings.CameraPath = argv[++i];
      if (settings.CameraPath != "orbit" && settings.CameraPath != "dolly" &&
        settings.CameraPath != "pan")
      {
        return Usage("--camera-path needs orbit, dolly or pan, not '" + settings.CameraPath + "'");
      }
    }
    else if (flag == "--frames" && i + 1 < argc)
    {
      frames = std::atoi(argv[++i]);
      if (frames < 2 || frames > 10000)
      {
        return Usage("--frames needs 2 to 10000 frames, not '" + std::string(argv[i]) + "'");
      }
    }
    else if (flag == "--rounds" && i + 1 < argc)
    {
      rounds = std::atoi(argv[++i]);
      if (rounds < 1)
      {
        return Usage("--rounds needs a number of rounds >= 1, not '" + std::string(argv[i]) + "'");
      }
    }
    else if ((flag == "--output" || flag == "--data") && i + 1 < argc)
    {
      (flag == "--output" ? settings.Output : settings.Data) = argv[++i];
    }
    else
    {
      return Usage("bad argument '" + flag + "'");
    }
  }
  if (settings.Output.empty())
  {
    return Usage("--output DIR is required");
  }
  if (settings.Quick)
  {
    // A smoke test for CI: one scene, small images, few frames.
    settings.Resolutions = { 128, 256 };
    settings.WarmUp = 1;
    settings.Repetitions = 3;
    settings.TimingRounds = 1;
    settings.TurnPairs = 3;
    settings.ErrorWidth = 128;
    settings.ErrorHeight = 96;
    settings.ReferenceRays = 32;
    settings.TriangleCounts = { 1000, 10000 };
    settings.ProgressiveFrames = 4;
    settings.ProgressiveReferenceRays = 32;
    settings.PathFrames = 8;
  }
  if (frames > 0)
  {
    settings.PathFrames = frames;
  }
  if (rounds > 0)
  {
    settings.TimingRounds = rounds;
  }
  std::error_code ec;
  std::filesystem::create_directories(settings.Output, ec);
  if (ec)
  {
    return Usage("cannot create '" + settings.Output + "': " + ec.message());
  }

  // One window for every measurement: VTK 9.1 under Xvfb runs out of X
  // connections when many offscreen windows are created in one process.
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  if (!settings.CameraPath.empty())
  {
    return PostFXBench::RunCameraPath(window, settings);
  }
  if (settings.ProgressiveOnly)
  {
    return PostFXBench::RunProgressive(window, settings);
  }
  if (settings.Profile)
  {
    return PostFXBench::RunProfile(window, settings);
  }
  if (settings.EffectsOnly)
  {
    return PostFXBench::RunEffects(window, settings);
  }
  if (settings.PresetSearch)
  {
    return PostFXBench::RunPresetSearch(window, settings);
  }
  return PostFXBench::RunSweep(window, settings, PostFXBench::Methods());
}
