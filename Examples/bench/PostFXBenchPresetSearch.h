/**
 * postfx-bench's preset search (`--preset-search`): a grid of Horizon and
 * Hemisphere sample counts at the error size, with vtkSSAOPass k32 and the
 * G-buffer floor as yardsticks, through the sweep (results.csv, no triangle
 * sweep, no effects), and presets.csv, the presets in force.
 * Examples/bench/preset_search.py reads both.
 */
#ifndef PostFXBenchPresetSearch_h
#define PostFXBenchPresetSearch_h

#include "PostFXBenchConfigurations.h"
#include "PostFXBenchSettings.h"

#include <string>
#include <vector>

class vtkRenderWindow;

namespace PostFXBench
{
/** The preset search's grid (custom sample counts) and its yardsticks. */
std::vector<Method> SearchMethods();

/** Write the presets of every method that has them (method,quality,preset). */
bool WritePresets(const std::string& path);

/** `--preset-search`. Returns the exit code. */
int RunPresetSearch(vtkRenderWindow* window, Settings settings);
}

#endif
