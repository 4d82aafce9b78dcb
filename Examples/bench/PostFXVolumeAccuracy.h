/**
 * postfx-volume-bench --accuracy: the volume AO of every PostFX method and
 * quality against vtkPostFXVolumeReferenceAO's two estimators (Surface and
 * BinaryIsosurface), with each configuration's frame time, on the sample
 * volumes and a procedural one. Writes volume-accuracy.csv, volume-references.csv,
 * volume-accuracy.png and, per scene, an image of the references beside the
 * most accurate configuration (docs/benchmarks/volume-accuracy.md).
 */
#ifndef PostFXVolumeAccuracy_h
#define PostFXVolumeAccuracy_h

#include <string>

namespace PostFXBench
{
struct VolumeAccuracySettings
{
  std::string Output;
  std::string Data;
  int Width = 320, Height = 240;
  int Rays = 64;  // per pixel, for each reference
  int Frames = 5; // timed frames per configuration and run (after 2 warm-up frames)
  int Runs = 3;
  std::string Only; // one scene by name, or all
  double Threshold =
    -1; // the capture's and the references' opacity threshold; < 0: the pass's default
};

/** Runs the accuracy benchmark; 0 on success, else prints the problem and returns 1. */
int RunVolumeAccuracy(const VolumeAccuracySettings& settings);
}

#endif
