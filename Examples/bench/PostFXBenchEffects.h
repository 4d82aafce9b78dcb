/**
 * postfx-bench's effects measurements (`--effects-only`, and after the sweep):
 * bloom methods (time and spread), enabled effects with nothing to do,
 * unchanged frames, and the price of capturing; written to effects.csv.
 */
#ifndef PostFXBenchEffects_h
#define PostFXBenchEffects_h

#include "PostFXBenchReport.h"
#include "PostFXBenchSettings.h"

#include <vector>

class vtkRenderWindow;

namespace PostFXBench
{
/** Every effects measurement, at 1920x1080 (320x180 with --quick). */
std::vector<EffectRow> MeasureEffects(vtkRenderWindow* window, const Settings& settings);

/** Measure the effects and write DIR/effects.csv. */
void WriteEffects(vtkRenderWindow* window, const Settings& settings);

/** `--effects-only`. Returns the exit code. */
int RunEffects(vtkRenderWindow* window, const Settings& settings);
}

#endif
