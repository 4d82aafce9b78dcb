// Bad input never crashes, never raises a GL error and never shows a black
// frame: an empty renderer, a 1x1 window, resizes between frames, a missing
// delegate (warned), a zero or negative radius (clamped to 0, warned) and a
// mesh with NaN points.
#include "PostFXTestUtilities.h"
#include "PostFXWarningCounter.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyDataMapper.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"

#include <cmath>
#include <limits>

namespace
{
using PostFXTest::WarningCounter;

struct Chain
{
  vtkNew<vtkRenderStepsPass> Steps;
  vtkNew<vtkPostFXSSAOPass> AO;
  vtkNew<vtkPostFXBloomPass> Bloom;
  Chain()
  {
    this->AO->SetDelegatePass(this->Steps);
    this->Bloom->SetDelegatePass(this->AO);
  }
};
}

int TestPassesBadInput(int, char*[])
{
  bool ok = true;

  // 1. No props: the background must come through (dark gray, not black).
  {
    vtkNew<vtkRenderer> renderer;
    renderer->SetBackground(0.2, 0.3, 0.4);
    Chain chain;
    vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(renderer, 64, 48);
    renderer->SetPass(chain.Bloom);
    window->Render();
    vtkSmartPointer<vtkImageData> pixels = PostFXTest::ReadWindow(window);
    const double blue = pixels->GetScalarComponentAsDouble(32, 24, 0, 2);
    std::cout << "empty scene, blue channel " << blue << "\n";
    ok &= PostFXTest::Check(blue > 0.39, "empty scene shows its background");
    ok &= PostFXTest::CountGLErrors(window, "empty scene") == 0;
    renderer->SetPass(nullptr);
    chain.Bloom->ReleaseGraphicsResources(window);
  }

  // 2. and 3. A 1x1 window, then resizes between frames, with a sphere.
  {
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkSphereSource> sphere;
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
    Chain chain;
    vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(renderer, 1, 1);
    renderer->SetPass(chain.Bloom);
    const int sizes[][2] = { { 1, 1 }, { 300, 200 }, { 173, 97 }, { 2, 301 }, { 400, 300 } };
    for (const auto& size : sizes)
    {
      window->SetSize(size[0], size[1]);
      window->Render();
      vtkNew<vtkImageData> occlusion;
      ok &= PostFXTest::Check(chain.AO->ReadOcclusion(occlusion), "occlusion after resize");
      int dims[3];
      occlusion->GetDimensions(dims);
      std::cout << "window " << size[0] << "x" << size[1] << ", AO " << dims[0] << "x" << dims[1]
                << "\n";
      ok &=
        PostFXTest::Check(dims[0] == size[0] && dims[1] == size[1], "AO buffer follows the window");
      ok &= PostFXTest::CountGLErrors(window, "after a resize") == 0;
    }
    renderer->SetPass(nullptr);
    chain.Bloom->ReleaseGraphicsResources(window);
  }

  // 4. No delegate: a warning, an empty frame, no error.
  {
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkPostFXSSAOPass> ao;
    WarningCounter warnings(ao);
    vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(renderer, 32, 32);
    renderer->SetPass(ao);
    window->Render();
    window->Render();
    ok &= PostFXTest::Check(warnings.Count == 1, "missing delegate reported, once not every frame");
    ok &= PostFXTest::CountGLErrors(window, "no delegate") == 0;
    renderer->SetPass(nullptr);
    ao->ReleaseGraphicsResources(window);
  }

  // 5. Radius 0 / negative: clamped to 0, warned once, no occlusion.
  // 6. A mesh with NaN points.
  {
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkSphereSource> sphere;
    sphere->Update();
    vtkNew<vtkPolyData> broken;
    broken->DeepCopy(sphere->GetOutput());
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (vtkIdType id : { 0, 5, 17 })
    {
      broken->GetPoints()->SetPoint(id, nan, nan, nan);
    }
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(broken);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
    renderer->ResetCamera(-0.5, 0.5, -0.5, 0.5, -0.5, 0.5);

    Chain chain;
    WarningCounter warnings(chain.AO);
    chain.AO->SetRadius(-3.0);
    ok &= PostFXTest::Check(chain.AO->GetRadius() == 0.0, "negative radius clamped to 0");
    vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(renderer, 96, 96);
    renderer->SetPass(chain.Bloom);
    window->Render();
    ok &= PostFXTest::Check(warnings.Count == 1, "zero radius is reported");
    vtkNew<vtkImageData> occlusion;
    chain.AO->ReadOcclusion(occlusion);
    PostFXTest::Statistics none = PostFXTest::Measure(occlusion, 0, 0, 95, 95);
    ok &= PostFXTest::Check(none.Max == 0.0 && none.NonFinite == 0, "radius 0 occludes nothing");

    chain.AO->SetRadius(0.2);
    window->Render();
    chain.AO->ReadOcclusion(occlusion);
    PostFXTest::Statistics stats = PostFXTest::Measure(occlusion, 0, 0, 95, 95);
    std::cout << "NaN mesh: occlusion in [" << stats.Min << ", " << stats.Max << "], "
              << stats.NonFinite << " non-finite\n";
    ok &= PostFXTest::Check(stats.NonFinite == 0 && stats.Min >= 0 && stats.Max <= 1,
      "NaN points give finite occlusion in [0, 1]");
    ok &= PostFXTest::CountGLErrors(window, "NaN mesh") == 0;
    renderer->SetPass(nullptr);
    chain.Bloom->ReleaseGraphicsResources(window);
  }
  return ok ? 0 : 1;
}
