/**
 * postfx-bench's profile mode (`--profile`): where a frame's time goes, stage
 * by stage, for the default chains at 512x384, 1280x720 and 1920x1080. Writes
 * DIR/profile.csv (columns chain,stage,width,height,ms_median,ms_min) and
 * DIR/profile.png (one stacked bar per chain and size).
 *
 * Each stage is timed by vtkPostFXStageTimer between two glFinish() fences
 * (self time: nested stages are charged to themselves); "scene" is the
 * vtkRenderStepsPass the chain captures, "other" the rest of the fenced frame
 * (state changes, program binds between the stages) and "total" the fenced
 * frame itself, which the stages and "other" add up to.
 */
#ifndef PostFXBenchProfile_h
#define PostFXBenchProfile_h

#include "PostFXBenchSettings.h"

#include <string>
#include <vector>

class vtkRenderWindow;

namespace PostFXBench
{
/** One row of profile.csv. */
struct ProfileRow
{
  std::string Chain, Stage;
  int Width = 0, Height = 0;
  double Median = NaN, Min = NaN;
  double FullScreenPasses = 0; // per frame (not in the CSV: the count of quad draws)
};

/** The chains profiled: name and what they are, in the order of the CSV. */
std::vector<std::pair<std::string, std::string>> ProfileChains();

/** Profile every chain at every size of `sizes` (width, height). */
std::vector<ProfileRow> MeasureProfile(
  vtkRenderWindow* window, const Settings& settings, const std::vector<std::pair<int, int>>& sizes);

void WriteProfileCSV(const std::string& path, const std::vector<ProfileRow>& rows);

/** `--profile`. Returns the exit code. */
int RunProfile(vtkRenderWindow* window, const Settings& settings);
}

#endif
