// Half-resolution AO on the default scene (320x240): the occlusion computed
// on a quarter of the pixels and upsampled (depth-aware) must stay
// close to the full-resolution one against the ray-traced reference
// (vtkPostFXReferenceAO, 256 rays, the same radius): RMSE at most 1.15x the
// full-resolution RMSE for Hemisphere and Horizon, values finite and in
// [0, 1], background 0, the output the viewport's size; and it must cost
// less (frame times printed, not asserted: the machine is shared). The upsample
// must not carry occlusion across a silhouette: a sphere floating in front of
// a dark crease keeps max AO < 0.05 at half resolution (a plain bilinear
// upsample gave 0.27 there). Progressive mode works at half resolution too.
// The composite, which upsamples as it draws, shows exactly what ReadOcclusion
// returns (OcclusionOnly view against ReadOcclusion, within one 8-bit step).
// Measured (RMSE full -> half): Crytek 0.1299 -> 0.1307, DepthOnly 0.1301 ->
// 0.1300, Hemisphere 0.0512 -> 0.0511 (1.00x), Horizon 0.0637 -> 0.0647
// (1.02x); floating sphere max AO 0 (Hemisphere) and 0.010 / 0.009 (Horizon,
// full / half: the sphere's own contact with the floor behind it). A plain bilinear
// upsample measured 0.99x and 1.02x here: whole-image RMSE does not see the
// bleeding (silhouette pixels are 7% of the image, and the methods' own error
// dominates there), the floating-sphere case does.
#include "PostFXDemoScene.h"
#include "PostFXTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPostFXReferenceAO.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <vector>

namespace
{
const int Width = 320, Height = 240;

// Pixels within 2 of a depth jump larger than the AO radius (silhouettes),
// from the window's depth buffer, as a mask over the covered pixels.
vtkSmartPointer<vtkImageData> SilhouetteMask(
  vtkRenderWindow* window, vtkRenderer* renderer, vtkDataArray* covered, double radius)
{
  vtkNew<vtkFloatArray> windowDepth;
  window->GetZbufferData(0, 0, Width - 1, Height - 1, windowDepth);
  double range[2];
  renderer->GetActiveCamera()->GetClippingRange(range);
  std::vector<double> depth(Width * Height);
  for (vtkIdType i = 0; i < Width * Height; ++i)
  {
    const double d = windowDepth->GetValue(i);
    depth[i] = range[0] * range[1] / (range[1] - d * (range[1] - range[0]));
  }
  vtkNew<vtkUnsignedCharArray> mask;
  mask->SetNumberOfTuples(Width * Height);
  mask->Fill(0);
  for (int y = 2; y < Height - 2; ++y)
  {
    for (int x = 2; x < Width - 2; ++x)
    {
      const vtkIdType i = y * Width + x;
      bool edge = false;
      for (int dy = -2; dy <= 2; ++dy)
      {
        for (int dx = -2; dx <= 2; ++dx)
        {
          edge |= std::abs(depth[i + dy * Width + dx] - depth[i]) > radius;
        }
      }
      mask->SetValue(i, edge && covered->GetComponent(i, 0) > 0 ? 1 : 0);
    }
  }
  vtkNew<vtkImageData> image;
  image->SetDimensions(Width, Height, 1);
  image->GetPointData()->SetScalars(mask);
  return image;
}

struct Result
{
  double RMSE = 0.0;
  double SilhouetteRMSE = 0.0;
  double Milliseconds = 0.0; // median frame time
  bool Valid = true;
};

Result Measure(vtkRenderWindow* window, vtkPostFXSSAOPass* ao, vtkImageData* reference,
  vtkImageData* mask, vtkImageData* silhouettes)
{
  Result r;
  std::vector<double> times;
  for (int i = 0; i < 5; ++i)
  {
    const auto start = std::chrono::steady_clock::now();
    window->Render();
    window->WaitForCompletion();
    times.push_back(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  r.Milliseconds = times[times.size() / 2];
  vtkNew<vtkImageData> occlusion;
  r.Valid = ao->ReadOcclusion(occlusion);
  int dims[3];
  occlusion->GetDimensions(dims);
  r.Valid &= PostFXTest::Check(dims[0] == Width && dims[1] == Height, "the viewport's size");
  r.Valid &= PostFXTest::CheckOcclusionValues(occlusion, mask);
  r.RMSE = PostFXTest::MaskedRMSE(occlusion, reference, mask);
  r.SilhouetteRMSE = PostFXTest::MaskedRMSE(occlusion, reference, silhouettes);
  return r;
}
}

// A sphere floating in front of a floor-wall crease (radius 1, the sphere 1.5
// above the floor, so its reference AO is 0) covers part of the dark crease on
// screen: at half resolution, the sphere's pixels must not take the crease's
// occlusion (upsampling across the silhouette). Returns the sphere's max AO.
double BleedOntoFloatingSphere(int method, bool halfResolution)
{
  vtkNew<vtkRenderer> renderer;
  PostFXTest::AddCreaseScene(renderer, 0.3); // the sphere hides the crease's middle
  const double center[3] = { 0.0, 2.0, 3.0 }, sphereRadius = 0.5;
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(center[0], center[1], center[2]);
  sphere->SetRadius(sphereRadius);
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(48);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> ball;
  ball->SetMapper(mapper);
  renderer->AddActor(ball);
  renderer->ResetCameraClippingRange();

  const int size = 200;
  PostFXTest::AOView view(renderer, size, size, 1.0);
  vtkSmartPointer<vtkImageData> occlusion =
    PostFXTest::RenderOcclusion(view.Window, view.AO, { method, halfResolution });
  if (!occlusion)
  {
    return 1.0; // fails the caller's bound
  }
  vtkDataArray* values = occlusion->GetPointData()->GetScalars();
  double max = 0.0;
  for (int j = 0; j < size; ++j)
  {
    for (int i = 0; i < size; ++i)
    {
      double o[3], d[3];
      PostFXTest::PixelRay(renderer, size, size, i, j, o, d);
      // Inside 0.98 of the radius: surely the (tessellated) sphere's pixel.
      double toCenter[3], along = 0.0, distance2 = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        toCenter[k] = center[k] - o[k];
        along += toCenter[k] * d[k];
      }
      for (int k = 0; k < 3; ++k)
      {
        const double c = toCenter[k] - along * d[k];
        distance2 += c * c;
      }
      if (distance2 < 0.98 * 0.98 * sphereRadius * sphereRadius)
      {
        max = std::max(max, values->GetComponent(j * size + i, 0));
      }
    }
  }
  renderer->SetPass(nullptr);
  view.AO->ReleaseGraphicsResources(view.Window);
  return max;
}

int TestAOHalfResolution(int, char*[])
{
  PostFXTest::DefaultSceneReference scene(Width, Height, 256);
  scene.AO->ReuseUnchangedOcclusionOff(); // every timed frame computes

  vtkSmartPointer<vtkImageData> silhouettes = SilhouetteMask(scene.Window, scene.Renderer,
    scene.Reference.Covered->GetPointData()->GetScalars(), scene.Radius);
  std::cout << "silhouette pixels: "
            << PostFXTest::Measure(silhouettes, 0, 0, Width - 1, Height - 1).Mean * Width * Height
            << "\n";

  bool ok = true;
  for (int method : PostFXTest::AOMethods())
  {
    scene.AO->SetMethod(method);
    scene.AO->HalfResolutionOff();
    const Result full = Measure(
      scene.Window, scene.AO, scene.Reference.Occlusion, scene.Reference.Covered, silhouettes);
    scene.AO->HalfResolutionOn();
    const Result half = Measure(
      scene.Window, scene.AO, scene.Reference.Occlusion, scene.Reference.Covered, silhouettes);
    std::cout << std::fixed << std::setprecision(4) << vtkPostFXSSAOPass::GetMethodName(method)
              << ": RMSE full " << full.RMSE << ", half " << half.RMSE << " ("
              << std::setprecision(2) << half.RMSE / full.RMSE << "x); at silhouettes "
              << std::setprecision(4) << full.SilhouetteRMSE << ", " << half.SilhouetteRMSE << " ("
              << std::setprecision(2) << half.SilhouetteRMSE / full.SilhouetteRMSE << "x); frame "
              << std::setprecision(1) << full.Milliseconds << " -> " << half.Milliseconds
              << " ms\n";
    ok &= full.Valid && half.Valid;
    if (method == vtkPostFXSSAOPass::Hemisphere || method == vtkPostFXSSAOPass::Horizon)
    {
      ok &= PostFXTest::Check(half.RMSE <= 1.15 * full.RMSE, "half resolution: RMSE <= 1.15x full");
    }
  }
  // What is shown is what is read: the composite upsamples half-resolution AO
  // as it draws, ReadOcclusion through a separate full-size pass with the same
  // shader code. The OcclusionOnly view (1 - occlusion as gray, 8 bits) must
  // match ReadOcclusion at every pixel, for every method.
  scene.AO->SetOutputModeToOcclusionOnly();
  for (int method : PostFXTest::AOMethods())
  {
    scene.AO->SetMethod(method);
    scene.Window->Render();
    vtkNew<vtkImageData> occlusion;
    scene.AO->ReadOcclusion(occlusion);
    vtkNew<vtkFloatArray> shown;
    scene.Window->GetRGBAPixelData(0, 0, Width - 1, Height - 1, 0, shown);
    vtkDataArray* read = occlusion->GetPointData()->GetScalars();
    double largest = 0.0;
    for (vtkIdType i = 0; i < Width * Height; ++i)
    {
      largest =
        std::max(largest, std::abs(1.0 - read->GetComponent(i, 0) - shown->GetComponent(i, 0)));
    }
    std::cout << vtkPostFXSSAOPass::GetMethodName(method)
              << " half resolution: shown vs read, largest difference " << std::setprecision(4)
              << largest << "\n";
    ok &= PostFXTest::Check(
      largest <= 1.0 / 255.0, "the composite shows the occlusion ReadOcclusion returns");
  }
  scene.AO->SetOutputModeToComposite();

  // Progressive mode averages at half resolution and upsamples the average.
  scene.AO->SetMethodToHorizon();
  scene.AO->ReuseUnchangedOcclusionOn();
  scene.AO->ProgressiveOn();
  std::vector<double> progressive;
  for (int frame = 0; frame < 8; ++frame)
  {
    scene.Window->Render();
    vtkNew<vtkImageData> occlusion;
    scene.AO->ReadOcclusion(occlusion);
    progressive.push_back(
      PostFXTest::MaskedRMSE(occlusion, scene.Reference.Occlusion, scene.Reference.Covered));
  }
  std::cout << "Horizon half resolution, progressive: RMSE " << std::setprecision(4)
            << progressive.front() << " (1 frame) -> " << progressive.back() << " (8 frames)\n";
  ok &=
    PostFXTest::Check(scene.AO->GetStatistics().AccumulatedFrames == 8, "half resolution accumulates");
  ok &= PostFXTest::Check(
    progressive.back() <= progressive.front() + 0.001, "and does not get worse with frames");
  scene.AO->ProgressiveOff();

  for (int method : { vtkPostFXSSAOPass::Hemisphere, vtkPostFXSSAOPass::Horizon })
  {
    const double full = BleedOntoFloatingSphere(method, false);
    const double half = BleedOntoFloatingSphere(method, true);
    std::cout << vtkPostFXSSAOPass::GetMethodName(method)
              << ": floating sphere before the crease, max AO " << std::setprecision(4) << full
              << " full, " << half << " half resolution\n";
    ok &= PostFXTest::Check(half < 0.05, "half resolution: no occlusion across the silhouette");
  }
  ok &= PostFXTest::CountGLErrors(scene.Window, "after rendering") == 0;
  scene.Renderer->SetPass(nullptr);
  scene.AO->ReleaseGraphicsResources(scene.Window);
  return ok ? 0 : 1;
}
