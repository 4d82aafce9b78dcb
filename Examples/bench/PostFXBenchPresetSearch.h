/**
 * postfx-bench's preset search (`--preset-search`): a grid of Horizon and
 * Hemisphere sample counts at the error size, with vtkSSAOPass k32 and the
 * G-buffer floor as yardsticks, through the sweep (results.csv, no triangle
 * sweep, no effects). Examples/bench/preset_search.py reads its results.
 */
#ifndef PostFXBenchPresetSearch_h
#define PostFXBenchPresetSearch_h

#include "PostFXBenchConfigurations.h"
#include "PostFXBenchSettings.h"

#include <vector>

class vtkRenderWindow;

namespace PostFXBench
{
/** The preset search's grid (custom sample counts) and its yardsticks. */
std::vector<Method> SearchMethods();

/** `--preset-search`. Returns the exit code. */
int RunPresetSearch(vtkRenderWindow* window, Settings settings);
}

#endif
