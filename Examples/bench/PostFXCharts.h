/**
 * Benchmark helper: simple charts (scatter or lines) written to PNG with VTK's
 * charts, offscreen, so results can be looked at rather than read.
 */
#ifndef PostFXCharts_h
#define PostFXCharts_h

#include <string>
#include <vector>

namespace PostFXBench
{
struct Series
{
  std::string Name;
  std::vector<double> X;
  std::vector<double> Y;
  bool Line = false;      // connect the points (in the given order)
  bool Highlight = false; // thicker, darker: e.g. a Pareto front
};

struct ChartSpec
{
  std::string Title;
  std::string XLabel;
  std::string YLabel;
  bool LogX = false;
  bool LogY = false;
  int Width = 900;
  int Height = 600;
};

/** Render the series into a PNG; returns false with `error` set on failure. */
bool WriteChart(const std::string& path, const ChartSpec& spec, const std::vector<Series>& series,
  std::string& error);
}

#endif
