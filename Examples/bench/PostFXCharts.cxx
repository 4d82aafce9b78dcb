#include "PostFXCharts.h"

#include "PostFXImageWriter.h"

#include "vtkAxis.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPen.h"
#include "vtkPlot.h"
#include "vtkPlotPoints.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"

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
