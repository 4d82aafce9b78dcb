/**
 * postfx-bench's sweep (the default mode): every configuration's error on
 * each scene at the error size, its AO time at every resolution (the full
 * sweep on the default scene) and against triangle count; writes
 * results.csv, pareto-<scene>.png, scaling-pixels.png, scaling-triangles.png
 * (and, unless `--methods` or the preset search, effects.csv).
 */
#ifndef PostFXBenchSweep_h
#define PostFXBenchSweep_h

#include "PostFXBenchConfigurations.h"
#include "PostFXBenchReport.h"
#include "PostFXBenchScenes.h"

#include <map>
#include <string>
#include <vector>

class vtkRenderWindow;

namespace PostFXBench
{
/** Each method's error against the scene's reference, keyed Name|Preset|Params. */
void MeasureErrors(vtkRenderWindow* window, Scene& scene, const std::vector<Method>& methods,
  const Settings& settings, std::map<std::string, Row>& errors);

/**
 * Time every method at every resolution (and attach the errors measured at
 * the error resolution to the rows of the same size).
 */
void MeasureTimes(vtkRenderWindow* window, Scene& scene, const std::vector<Method>& methods,
  const Settings& settings, const std::vector<int>& resolutions,
  const std::map<std::string, Row>& errors, std::vector<Row>& rows);

/** The sweep over `methods` (those `--methods` names, when given). Returns the exit code. */
int RunSweep(vtkRenderWindow* window, Settings settings, std::vector<Method> methods);
}

#endif
