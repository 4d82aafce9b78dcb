/**
 * postfx-bench's progressive mode (`--progressive-only`): the progressive
 * mode's error against the reference, and its noise, against the number of
 * frames averaged; writes progressive.csv, progressive-<scene>.png and
 * progressive-noise-<scene>.png.
 */
#ifndef PostFXBenchProgressive_h
#define PostFXBenchProgressive_h

#include "PostFXBenchReport.h"
#include "PostFXBenchScenes.h"
#include "PostFXBenchSettings.h"

#include <vector>

class vtkRenderWindow;

namespace PostFXBench
{
/**
 * Each method (seed methods, Hemisphere and Horizon at High), blur on and
 * off, in progressive mode over settings.ProgressiveFrames still frames: the
 * error against the reference, and the noise left (the distance to the
 * average of twice as many frames, which the average converges to).
 */
void MeasureProgressive(vtkRenderWindow* window, Scene& scene, const Settings& settings,
  std::vector<ProgressiveRow>& rows);

/** `--progressive-only`. Returns the exit code. */
int RunProgressive(vtkRenderWindow* window, const Settings& settings);
}

#endif
