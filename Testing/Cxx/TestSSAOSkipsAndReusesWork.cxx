// Work a frame does not need is skipped, observably: a translucent-only scene
// computes no AO; an unchanged frame reuses the last occlusion (identical
// values); each kind of change (camera, actor transform, the mesh's source,
// window size, a setting) recomputes it; with reuse off every frame computes.
#include "PostFXTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"

#include <functional>

int TestSSAOSkipsAndReusesWork(int, char*[])
{
  bool ok = true;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(0, 1, 0);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> ball;
  ball->SetMapper(mapper);
  renderer->AddActor(ball);
  const double o[3] = { -3, 0.5, -3 }, p1[3] = { 3, 0.5, -3 }, p2[3] = { -3, 0.5, 3 };
  vtkSmartPointer<vtkActor> floor = PostFXTest::MakePlane(o, p1, p2);
  renderer->AddActor(floor);
  renderer->GetActiveCamera()->SetPosition(0, 4, 6);
  renderer->GetActiveCamera()->SetFocalPoint(0, 0.5, 0);
  renderer->ResetCameraClippingRange();

  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkPostFXSSAOPass> ao;
  ao->SetDelegatePass(steps);
  ao->SetRadius(0.4);
  renderer->SetPass(ao);
  vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(renderer, 120, 90);

  // Translucent only: no AO work at all.
  ball->GetProperty()->SetOpacity(0.5);
  floor->GetProperty()->SetOpacity(0.5);
  window->Render();
  std::cout << "translucent only: computed " << ao->GetStatistics().OcclusionComputations
            << ", skipped " << ao->GetStatistics().SkippedOcclusions << "\n";
  ok &= PostFXTest::Check(
    ao->GetStatistics().OcclusionComputations == 0 && ao->GetStatistics().SkippedOcclusions == 1,
    "a translucent-only scene runs no AO");
  vtkNew<vtkImageData> none;
  ao->ReadOcclusion(none);
  ok &= PostFXTest::Check(PostFXTest::Measure(none, 0, 0, 119, 89).Max == 0.0, "and shows none");

  ball->GetProperty()->SetOpacity(1.0);
  floor->GetProperty()->SetOpacity(1.0);
  int expected = 0;
  auto expectComputed = [&](const std::string& what, bool computes) {
    window->Render();
    expected += computes ? 1 : 0;
    const bool right = ao->GetStatistics().OcclusionComputations == expected;
    std::cout << what << ": computations " << ao->GetStatistics().OcclusionComputations << ", reused "
              << ao->GetStatistics().ReusedOcclusions << (right ? "" : "  <-- wrong") << "\n";
    ok &= PostFXTest::Check(right, what);
  };
  expectComputed("first opaque frame", true);
  vtkNew<vtkImageData> first;
  ao->ReadOcclusion(first);
  expectComputed("unchanged frame", false);
  expectComputed("unchanged frame again", false);
  vtkNew<vtkImageData> reused;
  ao->ReadOcclusion(reused);
  bool identical = true;
  for (vtkIdType i = 0; i < 120 * 90; ++i)
  {
    identical &= first->GetPointData()->GetScalars()->GetComponent(i, 0) ==
      reused->GetPointData()->GetScalars()->GetComponent(i, 0);
  }
  ok &= PostFXTest::Check(identical, "reused occlusion is the computed one");
  ok &= PostFXTest::Check(PostFXTest::Measure(first, 0, 0, 119, 89).Max > 0.05, "there is AO");

  renderer->GetActiveCamera()->Azimuth(10);
  expectComputed("camera moved", true);
  ball->SetPosition(0.2, 0, 0);
  expectComputed("actor moved", true);
  sphere->SetRadius(0.7);
  expectComputed("mesh source changed", true);
  window->SetSize(100, 80);
  expectComputed("window resized", true);
  ao->SetRadius(0.5);
  expectComputed("setting changed", true);
  floor->VisibilityOff();
  expectComputed("prop hidden", true);
  floor->VisibilityOn();
  expectComputed("prop shown", true);
  expectComputed("unchanged again", false);
  ao->ReuseUnchangedOcclusionOff();
  expectComputed("reuse off (a setting change)", true);
  expectComputed("reuse off, unchanged frame", true);

  ok &= PostFXTest::CountGLErrors(window, "after rendering") == 0;
  renderer->SetPass(nullptr);
  ao->ReleaseGraphicsResources(window);
  return ok ? 0 : 1;
}
