#include "PostFXCharts.h"

#include "PostFXImageWriter.h"

#include "vtkAxis.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkColorSeries.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPen.h"
#include "vtkPlot.h"
#include "vtkPlotBar.h"
#include "vtkPlotPoints.h"
#include "vtkRect.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"

#include <algorithm>
#include <cmath>

bool PostFXBench::WriteChart(const std::string& path, const ChartSpec& spec,
  const std::vector<Series>& series, std::string& error)
{
  // A qualitative palette that stays readable in print.
  static const unsigned char palette[][3] = { { 31, 119, 180 }, { 255, 127, 14 }, { 44, 160, 44 },
    { 214, 39, 40 }, { 148, 103, 189 }, { 140, 86, 75 }, { 227, 119, 194 }, { 127, 127, 127 },
    { 188, 189, 34 }, { 23, 190, 207 } };

  vtkNew<vtkContextView> view;
  view->GetRenderer()->SetBackground(1, 1, 1);
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetMultiSamples(0);
  view->GetRenderWindow()->SetSize(spec.Width, spec.Height);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(spec.Title);
  chart->GetTitleProperties()->SetFontSize(16);
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  // VTK 9.1's log axes misplace points drawn from several tables, so log
  // scales are drawn as log10 of the values on linear axes.
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(spec.LogX ? "log10 " + spec.XLabel : spec.XLabel);
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(spec.LogY ? "log10 " + spec.YLabel : spec.YLabel);

  std::vector<vtkSmartPointer<vtkTable>> tables;
  int colorIndex = 0;
  for (const Series& s : series)
  {
    vtkNew<vtkTable> table;
    vtkNew<vtkDoubleArray> x, y;
    x->SetName("x");
    y->SetName(s.Name.c_str());
    for (size_t i = 0; i < s.X.size(); ++i)
    {
      const double xv = spec.LogX ? std::log10(s.X[i]) : s.X[i];
      const double yv = spec.LogY ? std::log10(s.Y[i]) : s.Y[i];
      if (std::isfinite(xv) && std::isfinite(yv))
      {
        x->InsertNextValue(xv);
        y->InsertNextValue(yv);
      }
    }
    if (x->GetNumberOfTuples() == 0)
    {
      continue;
    }
    table->AddColumn(x);
    table->AddColumn(y);
    tables.push_back(table.Get());
    vtkPlot* plot = chart->AddPlot(s.Line ? vtkChart::LINE : vtkChart::POINTS);
    plot->SetInputData(table, 0, 1);
    const unsigned char* c = s.Highlight ? palette[7] : palette[colorIndex++ % 10];
    plot->SetColor(c[0], c[1], c[2], 255);
    plot->SetWidth(s.Highlight ? 3.0f : (s.Line ? 2.0f : 1.0f));
    if (s.Highlight)
    {
      plot->GetPen()->SetLineType(vtkPen::DASH_LINE);
    }
    if (auto* points = vtkPlotPoints::SafeDownCast(plot))
    {
      points->SetMarkerStyle(vtkPlotPoints::CIRCLE);
      points->SetMarkerSize(11.0f);
    }
  }
  view->GetRenderWindow()->Render();
  return PostFXDemo::WriteWindowImage(view->GetRenderWindow(), path, error);
}

bool PostFXBench::WriteStackedBarCharts(const std::string& path, const std::string& yLabel,
  const std::vector<StackedBars>& panels, std::string& error, int width, int panelHeight)
{
  vtkNew<vtkContextView> view;
  view->GetRenderer()->SetBackground(1, 1, 1);
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetMultiSamples(0);
  const int height = panelHeight * static_cast<int>(std::max<size_t>(panels.size(), 1));
  view->GetRenderWindow()->SetSize(width, height);
  std::vector<vtkSmartPointer<vtkTable>> tables;
  for (size_t p = 0; p < panels.size(); ++p)
  {
    const StackedBars& panel = panels[p];
    vtkNew<vtkChartXY> chart;
    view->GetScene()->AddItem(chart);
    chart->SetAutoSize(false);
    // The first panel at the top.
    chart->SetSize(vtkRectf(0.f, static_cast<float>(height - (p + 1) * panelHeight),
      static_cast<float>(width), static_cast<float>(panelHeight)));
    chart->SetTitle(panel.Title);
    chart->GetTitleProperties()->SetFontSize(14);
    chart->SetShowLegend(true);
    chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
    chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
    chart->GetAxis(vtkAxis::LEFT)->SetTitle(yLabel);
    chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("");

    vtkNew<vtkTable> table;
    vtkNew<vtkDoubleArray> x;
    x->SetName("x");
    vtkNew<vtkDoubleArray> positions;
    vtkNew<vtkStringArray> labels;
    for (size_t b = 0; b < panel.Bars.size(); ++b)
    {
      x->InsertNextValue(static_cast<double>(b));
      positions->InsertNextValue(static_cast<double>(b));
      labels->InsertNextValue(panel.Bars[b]);
    }
    table->AddColumn(x);
    for (size_t s = 0; s < panel.Stacks.size(); ++s)
    {
      vtkNew<vtkDoubleArray> column;
      column->SetName(panel.Stacks[s].c_str());
      for (size_t b = 0; b < panel.Bars.size(); ++b)
      {
        column->InsertNextValue(
          s < panel.Values.size() && b < panel.Values[s].size() ? panel.Values[s][b] : 0.0);
      }
      table->AddColumn(column);
    }
    tables.push_back(table.Get());
    if (panel.Stacks.empty() || panel.Bars.empty())
    {
      continue;
    }
    auto* bars = vtkPlotBar::SafeDownCast(chart->AddPlot(vtkChart::BAR));
    bars->SetInputData(table, "x", panel.Stacks[0]);
    for (size_t s = 1; s < panel.Stacks.size(); ++s)
    {
      bars->SetInputArray(static_cast<int>(s) + 1, panel.Stacks[s]);
    }
    vtkNew<vtkColorSeries> colors;
    colors->SetColorScheme(vtkColorSeries::BREWER_QUALITATIVE_SET3);
    if (panel.Colors.size() >= panel.Stacks.size())
    {
      colors->ClearColors();
      for (const std::vector<unsigned char>& c : panel.Colors)
      {
        colors->AddColor(vtkColor3ub(c[0], c[1], c[2]));
      }
    }
    bars->SetColorSeries(colors);
    bars->SetWidth(0.6f);
    vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
    bottom->SetCustomTickPositions(positions, labels);
    bottom->SetBehavior(vtkAxis::FIXED);
    // Room on the right for the legend.
    bottom->SetRange(-0.6, static_cast<double>(panel.Bars.size()) + 0.9);
  }
  view->GetRenderWindow()->Render();
  return PostFXDemo::WriteWindowImage(view->GetRenderWindow(), path, error);
}
