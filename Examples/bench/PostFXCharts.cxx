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

bool PostFXBench::WriteChart(
  const std::string& path, const ChartSpec& spec, const std::vector<Series>& series, std::string& error)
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
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(spec.XLabel);
  chart->GetAxis(vtkAxis::LEFT)->SetTitle(spec.YLabel);
  chart->GetAxis(vtkAxis::BOTTOM)->SetLogScale(spec.LogX);
  chart->GetAxis(vtkAxis::LEFT)->SetLogScale(spec.LogY);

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
      if (std::isfinite(s.X[i]) && std::isfinite(s.Y[i]))
      {
        x->InsertNextValue(s.X[i]);
        y->InsertNextValue(s.Y[i]);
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
