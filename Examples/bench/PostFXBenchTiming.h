/**
 * postfx-bench: fenced frame timing. AO time is that of a frame with the AO
 * pass minus that of the same frame without it, over repetitions
 * interleaved with the plain frames (see postfx-bench.cxx).
 */
#ifndef PostFXBenchTiming_h
#define PostFXBenchTiming_h

#include "PostFXBenchSettings.h"

#include <functional>
#include <utility>
#include <vector>

class PostFXTimedPass;
class vtkRenderPass;
class vtkRenderWindow;

namespace PostFXBench
{
struct Timing
{
  double GPUMedian = NaN, GPUMin = NaN, CPUMedian = NaN, CPUMin = NaN, FrameMedian = NaN;
};

/** The median of `v` (NaN when empty). */
double Median(std::vector<double> v);

/** The least of `v` (NaN when empty). */
double Min(const std::vector<double>& v);

/**
 * Interleave frames with and without the AO pass; AO time = difference: the
 * median of the paired differences and the difference of the minima.
 */
Timing Time(vtkRenderWindow* window, PostFXTimedPass* timed, vtkRenderPass* plain,
  vtkRenderPass* withAO, const Settings& settings);

/** Fenced frame times (median, min) of `pass`, warmed up. */
std::pair<double, double> FrameTime(vtkRenderWindow* window, PostFXTimedPass* timed,
  vtkRenderPass* pass, const Settings& settings,
  const std::function<void()>& beforeFrame = nullptr);
}

#endif
