#include "PostFXBenchReport.h"

#include "PostFXCharts.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

namespace
{
using PostFXBench::ProgressiveRow;

// One line per configuration of `scene`: `y` against the frames averaged.
void ProgressiveChart(const std::string& path, const std::string& scene,
  const std::vector<ProgressiveRow>& rows, const std::string& title, const std::string& yLabel,
  const std::function<double(const ProgressiveRow&)>& y)
{
  std::map<std::string, PostFXBench::Series> byConfiguration;
  for (const ProgressiveRow& r : rows)
  {
    if (r.Scene != scene)
    {
      continue;
    }
    const std::string name = r.Method + " " + r.Preset + (r.Blur ? "" : " no blur");
    PostFXBench::Series& s = byConfiguration[name];
    s.Name = name;
    s.Line = true;
    s.X.push_back(r.Frame);
    s.Y.push_back(y(r));
  }
  std::vector<PostFXBench::Series> series;
  for (auto& entry : byConfiguration)
  {
    series.push_back(entry.second);
  }
  PostFXBench::ChartSpec spec;
  spec.Title = title;
  spec.XLabel = "frames averaged";
  spec.YLabel = yLabel;
  spec.LogX = true;
  spec.LogY = true;
  std::string error;
  if (!PostFXBench::WriteChart(path, spec, series, error))
  {
    std::cerr << "postfx-bench: " << error << "\n";
  }
}
}

//------------------------------------------------------------------------------
std::string PostFXBench::Number(double v)
{
  if (!std::isfinite(v))
  {
    return std::isinf(v) ? "inf" : "nan";
  }
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

//------------------------------------------------------------------------------
void PostFXBench::WriteCSV(const std::string& path, const std::vector<Row>& rows)
{
  std::ofstream csv(path);
  csv << "scene,method,preset,params,width,height,ao_ms_median,ao_ms_min,rmse,ssim,"
         "gpu_ms_median,gpu_ms_min,frame_ms_median,triangles,mae,max_error,psnr,reference_rays,"
         "noise_rms,screen_limit_rmse\n";
  for (const Row& r : rows)
  {
    csv << r.Scene << ',' << r.Method << ',' << r.Preset << ",\"" << r.Params << "\"," << r.Width
        << ',' << r.Height << ',' << Number(r.T.CPUMedian) << ',' << Number(r.T.CPUMin) << ','
        << Number(r.RMSE) << ',' << Number(r.SSIM) << ',' << Number(r.T.GPUMedian) << ','
        << Number(r.T.GPUMin) << ',' << Number(r.T.FrameMedian) << ',' << r.Triangles << ','
        << Number(r.MAE) << ',' << Number(r.MaxError) << ',' << Number(r.PSNR) << ','
        << r.ReferenceRays << ',' << Number(r.NoiseRMS) << ',' << Number(r.ScreenLimitRMSE) << '\n';
  }
}

//------------------------------------------------------------------------------
void PostFXBench::WriteProgressiveCSV(
  const std::string& path, const std::vector<ProgressiveRow>& rows)
{
  std::ofstream csv(path);
  csv << "scene,method,preset,blur,frame,accumulated,rmse,ssim,noise\n";
  for (const ProgressiveRow& r : rows)
  {
    csv << r.Scene << ',' << r.Method << ',' << r.Preset << ',' << (r.Blur ? 1 : 0) << ','
        << r.Frame << ',' << r.Accumulated << ',' << Number(r.RMSE) << ',' << Number(r.SSIM) << ','
        << Number(r.Noise) << '\n';
  }
}

//------------------------------------------------------------------------------
void PostFXBench::WriteEffectsCSV(const std::string& path, const std::vector<EffectRow>& rows)
{
  std::ofstream csv(path);
  csv << "measure,config,baseline,width,height,ms_median,ms_min,baseline_ms_median,ratio,extra,"
         "extra_name\n";
  for (const EffectRow& r : rows)
  {
    csv << '"' << r.Measure << "\",\"" << r.Config << "\",\"" << r.Baseline << "\"," << r.Width
        << ',' << r.Height << ',' << Number(r.Median) << ',' << Number(r.Min) << ','
        << Number(r.BaselineMedian) << ',' << Number(r.Median / r.BaselineMedian) << ','
        << Number(r.Extra) << ',' << r.ExtraName << '\n';
  }
}

//------------------------------------------------------------------------------
std::string PostFXBench::Label(const Row& r)
{
  return r.Method + " " + r.Preset +
    (r.Params.find("blur=0") != std::string::npos ? " no blur" : "");
}

//------------------------------------------------------------------------------
void PostFXBench::ParetoChart(const std::string& dir, const std::string& scene,
  const std::vector<Row>& rows, const Settings& settings)
{
  std::vector<const Row*> points;
  for (const Row& r : rows)
  {
    if (r.Scene == scene && r.Width == settings.ErrorWidth && std::isfinite(r.RMSE))
    {
      points.push_back(&r);
    }
  }
  std::vector<PostFXBench::Series> series;
  for (const Row* r : points)
  {
    series.push_back({ Label(*r), { std::max(r->T.CPUMedian, 0.1) }, { r->RMSE }, false, false });
  }
  std::vector<const Row*> front;
  for (const Row* r : points)
  {
    bool dominated = false;
    for (const Row* o : points)
    {
      dominated |= o != r && o->T.CPUMedian <= r->T.CPUMedian && o->RMSE <= r->RMSE &&
        (o->T.CPUMedian < r->T.CPUMedian || o->RMSE < r->RMSE);
    }
    if (!dominated)
    {
      front.push_back(r);
    }
  }
  std::sort(front.begin(), front.end(),
    [](const Row* a, const Row* b) { return a->T.CPUMedian < b->T.CPUMedian; });
  PostFXBench::Series frontSeries{ "Pareto front", {}, {}, true, true };
  for (const Row* r : front)
  {
    frontSeries.X.push_back(std::max(r->T.CPUMedian, 0.1));
    frontSeries.Y.push_back(r->RMSE);
  }
  series.push_back(frontSeries);
  PostFXBench::ChartSpec spec;
  spec.Title = "AO time vs error, scene '" + scene + "', " + std::to_string(settings.ErrorWidth) +
    "x" + std::to_string(settings.ErrorHeight);
  spec.XLabel = "AO time, ms (glFinish-fenced median)";
  spec.YLabel = "RMSE of occlusion vs ray-traced reference";
  spec.LogX = true;
  std::string error;
  if (!PostFXBench::WriteChart(dir + "/pareto-" + scene + ".png", spec, series, error))
  {
    std::cerr << "postfx-bench: " << error << "\n";
  }
}

//------------------------------------------------------------------------------
void PostFXBench::ScalingChart(const std::string& path, const std::string& title,
  const std::string& xLabel, const std::vector<Row>& rows,
  const std::function<bool(const Row&)>& select, const std::function<double(const Row&)>& x,
  bool logX)
{
  std::map<std::string, PostFXBench::Series> byMethod;
  for (const Row& r : rows)
  {
    if (!select(r))
    {
      continue;
    }
    PostFXBench::Series& s = byMethod[Label(r)];
    s.Name = Label(r);
    s.Line = true;
    s.X.push_back(x(r));
    s.Y.push_back(std::max(r.T.CPUMedian, 0.1));
  }
  std::vector<PostFXBench::Series> series;
  for (auto& entry : byMethod)
  {
    series.push_back(entry.second);
  }
  PostFXBench::ChartSpec spec;
  spec.Title = title;
  spec.XLabel = xLabel;
  spec.YLabel = "AO time, ms (fenced median)";
  spec.LogX = logX;
  spec.LogY = true;
  std::string error;
  if (!PostFXBench::WriteChart(path, spec, series, error))
  {
    std::cerr << "postfx-bench: " << error << "\n";
  }
}

//------------------------------------------------------------------------------
void PostFXBench::ProgressiveCharts(const std::string& dir, const std::string& scene,
  const std::vector<ProgressiveRow>& rows, const Settings& settings)
{
  const std::string size =
    std::to_string(settings.ErrorWidth) + "x" + std::to_string(settings.ErrorHeight);
  ProgressiveChart(dir + "/progressive-" + scene + ".png", scene, rows,
    "Progressive AO: error vs frames averaged, scene '" + scene + "', " + size,
    "RMSE vs ray-traced reference (" + std::to_string(settings.ProgressiveReferenceRays) + " rays)",
    [](const ProgressiveRow& r) { return r.RMSE; });
  ProgressiveChart(dir + "/progressive-noise-" + scene + ".png", scene, rows,
    "Progressive AO: noise left vs frames averaged, scene '" + scene + "', " + size,
    "RMS distance to the " + std::to_string(2 * settings.ProgressiveFrames) + "-frame average",
    [](const ProgressiveRow& r) { return std::max(r.Noise, 1e-5); });
}
