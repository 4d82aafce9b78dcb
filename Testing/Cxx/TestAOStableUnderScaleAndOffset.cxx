// Numerical stability: the same scene (floor, wall, sphere) in other units and
// far from the origin gives the same AO. The geometry itself is scaled by
// 1e-6 .. 1e6 (camera and radius with it) or translated by 1e4 .. 1e7 along
// (1, 1, 1), or seen with a near plane at 1e-3 and 1e-5 of the far one, or in
// a deep frustum (far = 1e7 near), and every AO method's occlusion image must
// match the one at scale 1 and the origin within PSNR >= 40 dB; the same with a
// parallel camera against the parallel image (docs/stability.md lists the
// measured values). Also checks that no value is NaN or infinite. A near plane
// at 1e-7 of the far one is measured and printed, not asserted: there the
// rasterizer's own depth test z-fights (see below and docs/stability.md).
#include "PostFXTestUtilities.h"

#include "vtkPostFXGBufferPass.h"
#include "vtkVolume.h"

#include "vtkActor.h"
#include "vtkAppendPolyData.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPostFXImageError.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
struct Placement
{
  std::string Name;
  double Scale;
  double Offset;
  double NearOverFar = 0.0; // > 0: clipping range [ratio * far, far] instead of VTK's fit
  double FarOverNear = 0.0; // > 0: clipping range [near, ratio * near], near = 0.5 (deep scene)
  bool Parallel = false;
  bool Asserted = true; // false: measured and printed only (a known limit, docs/stability.md)
  bool Volume = false;  // add a solid box volume on the floor (compared with the volume reference)
};

long NonFiniteViewDepths = 0; // over every render of the test

// Occlusion of the scene under `placement` for `method`, 160x120.
vtkSmartPointer<vtkImageData> Occlusion(vtkRenderWindow* window, int method, const Placement& p)
{
  vtkNew<vtkPlaneSource> floor;
  floor->SetOrigin(-4, 0, -4);
  floor->SetPoint1(4, 0, -4);
  floor->SetPoint2(-4, 0, 4);
  floor->SetResolution(16, 16);
  vtkNew<vtkPlaneSource> wall;
  wall->SetOrigin(-4, 0, -2);
  wall->SetPoint1(4, 0, -2);
  wall->SetPoint2(-4, 4, -2);
  wall->SetResolution(16, 8);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(0.5, 0.8, 0.0);
  sphere->SetRadius(0.8);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(32);
  vtkNew<vtkAppendPolyData> scene;
  scene->AddInputConnection(floor->GetOutputPort());
  scene->AddInputConnection(wall->GetOutputPort());
  scene->AddInputConnection(sphere->GetOutputPort());
  // Transform the data itself (in double), as far-away or oddly scaled data arrives.
  vtkNew<vtkTransform> transform;
  transform->Translate(p.Offset, p.Offset, p.Offset);
  transform->Scale(p.Scale, p.Scale, p.Scale);
  vtkNew<vtkTransformPolyDataFilter> placed;
  placed->SetInputConnection(scene->GetOutputPort());
  placed->SetTransform(transform);
  placed->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(placed->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  if (p.Volume)
  {
    // Scaled and placed by its bounds and spacing, as data in other units arrives.
    double bounds[6] = { -2.5, -1.5, 0.0, 1.0, -1.0, 0.0 };
    for (int i = 0; i < 6; ++i)
    {
      bounds[i] = bounds[i] * p.Scale + p.Offset;
    }
    renderer->AddVolume(PostFXTest::MakeBoxVolume(bounds, 0.05 * p.Scale, 1.0, 0.01 * p.Scale));
  }
  double eye[3] = { 0, 3, 7 }, focus[3] = { 0, 0.5, -1 };
  transform->TransformPoint(eye, eye);
  transform->TransformPoint(focus, focus);
  renderer->GetActiveCamera()->SetPosition(eye);
  renderer->GetActiveCamera()->SetFocalPoint(focus);
  renderer->GetActiveCamera()->SetViewUp(0, 1, 0);
  renderer->ResetCameraClippingRange();
  vtkCamera* camera = renderer->GetActiveCamera();
  if (p.NearOverFar > 0.0)
  {
    const double farPlane = 30.0 * p.Scale;
    camera->SetClippingRange(p.NearOverFar * farPlane, farPlane);
  }
  if (p.FarOverNear > 0.0)
  {
    const double nearPlane = 0.5 * p.Scale;
    camera->SetClippingRange(nearPlane, p.FarOverNear * nearPlane);
  }
  camera->SetParallelProjection(p.Parallel);
  camera->SetParallelScale(3.0 * p.Scale);

  vtkNew<vtkRenderStepsPass> steps;
  vtkNew<vtkPostFXSSAOPass> ao;
  ao->SetDelegatePass(steps);
  ao->SetMethod(method);
  ao->SetRadius(0.6 * p.Scale);
  renderer->SetPass(ao);
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkImageData> occlusion;
  ao->ReadOcclusion(occlusion);
  // The G-buffer's view depth must be finite too (read back, not assumed).
  vtkNew<vtkImageData> viewDepth;
  ao->GetGBuffer()->ReadViewDepth(viewDepth);
  const int* size = viewDepth->GetDimensions();
  NonFiniteViewDepths += PostFXTest::Measure(viewDepth, 0, 0, size[0] - 1, size[1] - 1).NonFinite;
  renderer->SetPass(nullptr);
  ao->ReleaseGraphicsResources(window);
  window->RemoveRenderer(renderer);
  return occlusion.Get();
}
}

int TestAOStableUnderScaleAndOffset(int, char*[])
{
  const std::vector<Placement> placements = { { "scale 1e-6", 1e-6, 0 }, { "scale 1e-3", 1e-3, 0 },
    { "scale 1e3", 1e3, 0 }, { "scale 1e6", 1e6, 0 }, { "offset 1e4", 1, 1e4 },
    { "offset 1e6", 1, 1e6 }, { "offset 1e7", 1, 1e7 }, { "near/far 1e-3", 1, 0, 1e-3 },
    { "near/far 1e-5", 1, 0, 1e-5 }, { "deep 1e7", 1, 0, 0.0, 1e7 },
    { "deep 1e7 x1e6", 1e6, 0, 0.0, 1e7 }, { "par. x1e3", 1e3, 0, 0.0, 0.0, true },
    { "par. +1e6", 1, 1e6, 0.0, 0.0, true }, { "par. deep 1e7", 1, 0, 0.0, 1e7, true },
    // Known limit of the rasterizer, not of PostFX: with the near plane at
    // 3e-6 the 32-bit depth test itself resolves depth to about one unit at
    // the scene, so surfaces near each other z-fight and the visible surfaces
    // differ from the reference (docs/stability.md).
    { "near/far 1e-7", 1, 0, 1e-7, 0.0, false, false },
    // The same with a box volume on the floor, against the volume scene at scale 1.
    { "vol. x1e-3", 1e-3, 0, 0.0, 0.0, false, true, true },
    { "vol. x1e3", 1e3, 0, 0.0, 0.0, false, true, true },
    { "vol. +1e4", 1, 1e4, 0.0, 0.0, false, true, true },
    { "vol. n/f 1e-5", 1, 0, 1e-5, 0.0, false, true, true },
    // Known limit of VTK 9.1's ray caster, not of PostFX: it marches in float
    // data coordinates, and 1e6 from the origin its own color image of the
    // box is already speckled (docs/stability.md).
    { "vol. +1e6", 1, 1e6, 0.0, 0.0, false, false, true } };
  vtkSmartPointer<vtkRenderWindow> window = PostFXTest::MakeWindow(nullptr, 160, 120);
  bool ok = true;
  std::printf("%-12s", "PSNR dB");
  for (int method : PostFXTest::AOMethods())
  {
    std::printf("%12s", vtkPostFXSSAOPass::GetMethodName(method));
  }
  std::printf("\n");
  std::vector<vtkSmartPointer<vtkImageData>> reference;
  std::vector<vtkSmartPointer<vtkImageData>> parallelReference;
  std::vector<vtkSmartPointer<vtkImageData>> volumeReference;
  for (int method : PostFXTest::AOMethods())
  {
    parallelReference.push_back(Occlusion(window, method, { "reference", 1, 0, 0.0, 0.0, true }));
    reference.push_back(Occlusion(window, method, { "reference", 1, 0 }));
    volumeReference.push_back(
      Occlusion(window, method, { "reference", 1, 0, 0.0, 0.0, false, true, true }));
    PostFXTest::Statistics s = PostFXTest::Measure(reference.back(), 0, 0, 159, 119);
    ok &= PostFXTest::Check(s.Max > 0.1,
      std::string(vtkPostFXSSAOPass::GetMethodName(method)) + " shows occlusion at scale 1");
  }
  for (const Placement& p : placements)
  {
    std::printf("%-12s", p.Name.c_str());
    for (int method : PostFXTest::AOMethods())
    {
      vtkSmartPointer<vtkImageData> occlusion = Occlusion(window, method, p);
      PostFXTest::Statistics s = PostFXTest::Measure(occlusion, 0, 0, 159, 119);
      vtkNew<vtkPostFXImageError> error;
      error->SetInputData(occlusion);
      error->SetReferenceData(p.Volume ? volumeReference[method]
          : p.Parallel                 ? parallelReference[method]
                                       : reference[method]);
      error->Update();
      std::printf("%12.1f", std::min(error->GetPSNR(), 999.0));
      ok &= PostFXTest::Check(s.NonFinite == 0, p.Name + ": finite occlusion");
      if (error->GetPSNR() < 40.0)
      {
        std::printf(p.Asserted ? "<" : "?");
        ok = ok && !p.Asserted;
      }
    }
    std::printf(p.Asserted ? "\n" : "   (measured, not asserted)\n");
  }
  ok &= PostFXTest::Check(NonFiniteViewDepths == 0, "finite G-buffer view depth everywhere");
  ok &= PostFXTest::CountGLErrors(window, "after rendering") == 0;
  return ok ? 0 : 1;
}
