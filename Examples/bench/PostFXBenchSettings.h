/**
 * postfx-bench: what a run measures (sizes, frame counts, the mode), set from
 * the command line by main (postfx-bench.cxx) and read by every mode.
 */
#ifndef PostFXBenchSettings_h
#define PostFXBenchSettings_h

#include "PostFXDataRoot.h"

#include <limits>
#include <string>
#include <vector>

namespace PostFXBench
{
const double NaN = std::numeric_limits<double>::quiet_NaN();

struct Settings
{
  bool Quick = false;
  std::string Output;
  std::string Data = PostFXDemo::DefaultDataRoot();
  // Timing
  std::vector<int> Resolutions = { 512, 1024, 2048 };
  int WarmUp = 3;
  int Repetitions = 9;
  // The sweep's AO timing (MeasureTimes, TimeInterleaved): the configurations
  // of a scene and size take turns in TimingRounds rounds, after one untimed
  // turn each of WarmUp pairs; a turn is TurnWarmUp untimed (plain, AO) pairs,
  // then TurnPairs timed ones. --rounds sets TimingRounds.
  int TimingRounds = 3;
  int TurnPairs = 5;
  int TurnWarmUp = 1;
  // Error
  int ErrorWidth = 512;
  int ErrorHeight = 384;
  int ReferenceRays = 256;
  // --limit-thickness: the screen-space limit's Thickness, in AO radii (0: what
  // the G-buffer saw is a shell; vtkPostFXScreenSpaceReferenceAO).
  double LimitThickness = 0.0;
  // --limit-layers 2: the limit over two depth layers (each pixel solid back to
  // the G-buffer's second layer; LimitThickness where nothing lies behind).
  int LimitLayers = 1;
  std::vector<long> TriangleCounts = { 10000, 100000, 1000000, 10000000 };
  bool Images = false;       // also write the AO images compared (PNG, white = open)
  bool EffectsOnly = false;  // only the effects and skipping measurements
  bool PresetSearch = false; // a grid of Horizon/Hemisphere sample counts at the error size
  bool Profile = false;      // only the per-stage profile of the default chains
  // Progressive mode: error against frames averaged (--progressive-only)
  bool ProgressiveOnly = false;
  // --methods: only these configurations ("Method Preset", comma-separated),
  // no triangle sweep and no effects: a quick look at a few methods.
  std::vector<std::string> OnlyMethods;
  // --scenes: only these scenes (of SceneNames()), e.g. the held-out "boxes",
  // which no default run includes; empty: the four benchmark scenes.
  std::vector<std::string> OnlyScenes;
  // --camera-path: AO along a camera path, each frame against its reference
  // (PostFXBenchCameraPath.h); empty: no path.
  std::string CameraPath;
  int PathFrames = 24;
  int PathWidth = 256, PathHeight = 192; // --quick: the error size
  int ProgressiveFrames = 32;
  int ProgressiveReferenceRays = 1024; // its own noise floor must sit below the curves
};
}

#endif
