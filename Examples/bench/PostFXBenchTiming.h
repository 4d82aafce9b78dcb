/**
 * postfx-bench: fenced frame timing. AO time is that of a frame with the AO
 * pass minus that of the same frame without it, over (plain, AO) pairs
 * interleaved frame by frame, the configurations taking turns in rounds
 * (see postfx-bench.cxx).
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
 * Time every chain of `withAO` against the same `plain` pass. Each chain
 * first gets an untimed turn of settings.WarmUp (plain, AO) pairs; then the
 * chains take turns in settings.TimingRounds rounds (forward, then backward,
 * so that no chain always follows the same one), so that the machine's drift
 * over the measurement is shared between them. A turn is
 * settings.TurnWarmUp untimed pairs (the first frames after a switch of
 * chain), then settings.TurnPairs timed AO frames, each between two plain
 * frames. AO time = difference: the median over the turns' AO frames of the
 * AO frame minus the mean of the plain frames either side of it (so that a
 * drift within the pair cancels too), and the difference of the minima.
 */
std::vector<Timing> TimeInterleaved(vtkRenderWindow* window, PostFXTimedPass* timed,
  vtkRenderPass* plain, const std::vector<vtkRenderPass*>& withAO, const Settings& settings);

/** TimeInterleaved for one chain. */
Timing Time(vtkRenderWindow* window, PostFXTimedPass* timed, vtkRenderPass* plain,
  vtkRenderPass* withAO, const Settings& settings);

/** Fenced frame times (median, min) of `pass`, warmed up. */
std::pair<double, double> FrameTime(vtkRenderWindow* window, PostFXTimedPass* timed,
  vtkRenderPass* pass, const Settings& settings,
  const std::function<void()>& beforeFrame = nullptr);
}

#endif
