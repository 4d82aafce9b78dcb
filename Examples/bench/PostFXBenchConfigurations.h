/**
 * postfx-bench: the AO configurations measured (every method of
 * vtkPostFXSSAOPass's table at its presets, half resolution, vtkSSAOPass
 * kernels and the G-buffer floor), each with the factory that builds its
 * pass chain.
 */
#ifndef PostFXBenchConfigurations_h
#define PostFXBenchConfigurations_h

#include "vtkSmartPointer.h"

#include <functional>
#include <string>
#include <vector>

class vtkPostFXSSAOPass;
class vtkRenderPass;

namespace PostFXBench
{
// One AO configuration of the sweep.
struct Method
{
  std::string Name;   // Crytek, DepthOnly, vtkSSAOPass, GBufferReadFloor
  std::string Preset; // PostFX quality preset ("seed": the seed's parameters) or kNN
  std::string Params;
  // Builds the chain over `steps` for AO radius `radius`.
  std::function<vtkSmartPointer<vtkRenderPass>(vtkRenderPass* steps, double radius)> Make;
  bool HasOcclusion = true; // false for the floor pass
};

/**
 * One vtkPostFXSSAOPass configuration: what MakeAO sets. A negative Quality
 * (or Blur), zero Directions or HalfResolution false leave the pass's
 * default. ComputeEveryFrame turns ReuseUnchangedOcclusion off, so that every
 * timed frame computes (the same frame again would otherwise be reused, and
 * the benchmark would time nothing). ProgressiveFrames above 0 turns the
 * progressive mode on, averaging that many frames at most.
 */
struct AOConfiguration
{
  int Method = -1;
  int Quality = -1;
  int Blur = -1;                 // -1: default, 0: off, 1: on
  int Directions = 0, Steps = 0; // custom sample counts when Directions > 0
  bool HalfResolution = false;
  bool SecondDepthLayer = false; // the experiment: Horizon over two depth layers
  bool ComputeEveryFrame = true;
  int ProgressiveFrames = 0;
  bool Temporal = false; // temporal AO (vtkPostFXSSAOPass::SetTemporal)
};

/** The one AO factory: a vtkPostFXSSAOPass as `c` says, over `delegate`. */
vtkSmartPointer<vtkPostFXSSAOPass> MakeAO(
  const AOConfiguration& c, vtkRenderPass* delegate, double radius);

/** A Method's Make for configuration `c` (MakeAO, as a vtkRenderPass). */
std::function<vtkSmartPointer<vtkRenderPass>(vtkRenderPass*, double)> AOMaker(
  const AOConfiguration& c);

/** A vtkPostFXSSAOPass row: named after c.Method, built by AOMaker(c). */
Method AOMethod(const std::string& preset, const std::string& params, const AOConfiguration& c);

/** What the first sample count of a method with presets counts (the params column). */
std::string CountName(int method);

/** Every configuration of the sweep (the rows of results.csv). */
std::vector<Method> Methods();
}

#endif
