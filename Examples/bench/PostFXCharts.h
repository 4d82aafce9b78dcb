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

/** One panel of stacked bars: Values[stack][bar]. */
struct StackedBars
{
  std::string Title;
  std::vector<std::string> Bars;   // the x axis' labels
  std::vector<std::string> Stacks; // the legend, bottom to top
  std::vector<std::vector<double>> Values;
  std::vector<std::vector<unsigned char>> Colors; // RGB per stack; empty: a qualitative palette
};

/**
 * Render the panels one above the other into one PNG (each its own chart,
 * y = `yLabel`); returns false with `error` set on failure.
 */
bool WriteStackedBarCharts(const std::string& path, const std::string& yLabel,
  const std::vector<StackedBars>& panels, std::string& error, int width = 1400,
  int panelHeight = 420);

/** Render the series into a PNG; returns false with `error` set on failure. */
bool WriteChart(const std::string& path, const ChartSpec& spec, const std::vector<Series>& series,
  std::string& error);
}

#endif
