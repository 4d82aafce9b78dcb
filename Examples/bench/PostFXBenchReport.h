/**
 * postfx-bench: what the modes write. The rows of results.csv,
 * progressive.csv and effects.csv (columns as docs/benchmarks/ao-accuracy.md lists them),
 * and the PNG charts drawn from them.
 */
#ifndef PostFXBenchReport_h
#define PostFXBenchReport_h

#include "PostFXBenchSettings.h"
#include "PostFXBenchTiming.h"

#include <functional>
#include <string>
#include <vector>

namespace PostFXBench
{
/** One row of results.csv: a configuration's time (and error) on a scene at a size. */
struct Row
{
  std::string Scene, Method, Preset, Params;
  int Width = 0, Height = 0;
  long Triangles = 0;
  Timing T;
  double RMSE = NaN, MAE = NaN, MaxError = NaN, PSNR = NaN, SSIM = NaN;
  int ReferenceRays = 0;
  double NoiseRMS = NaN;        // AO minus its 7x7 Gaussian blur, where the reference is smooth
  double ScreenLimitRMSE = NaN; // the scene's screen-space limit against the reference
};

/** One row of progressive.csv: error against the number of frames averaged. */
struct ProgressiveRow
{
  std::string Scene, Method, Preset;
  bool Blur = true;
  int Frame = 0;       // frames rendered since the view stopped changing
  int Accumulated = 0; // GetStatistics().AccumulatedFrames after it
  double RMSE = NaN, SSIM = NaN;
  double Noise = NaN; // RMS distance to the same configuration's converged average
};

/** One row of effects.csv: effects and skipping (bloom methods, work skipped, capturing). */
struct EffectRow
{
  std::string Measure, Config, Baseline;
  int Width = 0, Height = 0;
  double Median = NaN, Min = NaN, BaselineMedian = NaN, Extra = NaN;
  std::string ExtraName;
};

/** `v` as the CSV files write it (6 significant digits, "nan", "inf"). */
std::string Number(double v);

void WriteCSV(const std::string& path, const std::vector<Row>& rows);
void WriteProgressiveCSV(const std::string& path, const std::vector<ProgressiveRow>& rows);
void WriteEffectsCSV(const std::string& path, const std::vector<EffectRow>& rows);

/** A row's name in the charts' legends: method, preset, "no blur". */
std::string Label(const Row& r);

/**
 * DIR/pareto-<scene>.png: time against error for one scene, with the Pareto
 * front (no configuration both faster and more accurate) dashed.
 */
void ParetoChart(const std::string& dir, const std::string& scene, const std::vector<Row>& rows,
  const Settings& settings);

/** AO time of the rows `select` takes against `x`, one line per configuration. */
void ScalingChart(const std::string& path, const std::string& title, const std::string& xLabel,
  const std::vector<Row>& rows, const std::function<bool(const Row&)>& select,
  const std::function<double(const Row&)>& x, bool logX);

/** DIR/progressive-<scene>.png and DIR/progressive-noise-<scene>.png. */
void ProgressiveCharts(const std::string& dir, const std::string& scene,
  const std::vector<ProgressiveRow>& rows, const Settings& settings);
}

#endif
