// The second-depth-layer experiment (docs/algorithms.md, "A second
// depth layer"): vtkPostFXGBufferPass's depth peel and Horizon over it.
// 1. A unit sphere over an open floor, seen head-on from 8 units: the second
//    layer at the sphere's centre pixel is its back (9 units away, the first
//    layer 7), every pixel with a second layer has it behind the first, the
//    floor and the background have none (0), and the first layer is the same
//    with and without the peel (it draws into its own targets only).
// 2. The same sphere wound inward (vtkReverseSense): the peel compares depths,
//    not faces, so the second layer is unchanged (keeping back faces instead
//    gave the bunny, whose faces are wound inward, no second layer at all).
// 3. An unchanged frame peels nothing (the occlusion is reused, and the last
//    layer still holds); a moved camera peels again, and so does an unchanged
//    frame with ReuseUnchangedOcclusion off (every frame computed afresh).
// 4. Another method ignores the option (no peel, no target), and off again
//    the target is released and ReadSecondViewDepth() says so.
// 5. Horizon High on the default scene (320x240) against the ray-traced
//    reference (256 rays): over two layers the RMSE is at most 0.8x the
//    single layer's (measured here 0.0390 against 0.0535, 0.73x; 0.0383
//    against 0.0538 at 512x384: the spheres' undersides are known instead
//    of guessed), values finite in [0, 1].
// No GL error anywhere.
#include "PostFXTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkReverseSense.h"
#include "vtkSphereSource.h"

#include <cmath>
#include <iostream>

namespace
{
const int Width = 200, Height = 150;

struct Layers
{
  vtkNew<vtkImageData> Image;
  vtkDataArray* First = nullptr;
  vtkDataArray* Second = nullptr;
  double At(vtkDataArray* a, int i, int j) const { return a->GetComponent(j * Width + i, 0); }
};

bool ReadLayers(vtkPostFXSSAOPass* ao, Layers& layers)
{
  vtkPostFXGBufferPass* gbuffer = ao->GetGBuffer();
  bool ok = PostFXTest::Check(gbuffer->ReadViewDepth(layers.Image), "the first layer read back");
  ok &= PostFXTest::Check(
    gbuffer->ReadSecondViewDepth(layers.Image), "the second layer read back");
  layers.First = layers.Image->GetPointData()->GetArray("ViewDepth");
  layers.Second = layers.Image->GetPointData()->GetArray("SecondViewDepth");
  return ok && layers.First && layers.Second;
}

// Part 1 and 2's checks of a sphere scene's layers.
bool SphereLayersRight(const Layers& l, const std::string& what)
{
  const double centreFirst = l.At(l.First, Width / 2, Height / 2);
  const double centreSecond = l.At(l.Second, Width / 2, Height / 2);
  std::cout << what << ": centre pixel first layer " << centreFirst << ", second "
            << centreSecond << "\n";
  bool ok = PostFXTest::Check(std::abs(centreFirst - 7.0) < 0.01, what + ": front at 7");
  ok &= PostFXTest::Check(std::abs(centreSecond - 9.0) < 0.01, what + ": back at 9");
  int behind = 0, wrong = 0;
  for (int j = 0; j < Height; ++j)
  {
    for (int i = 0; i < Width; ++i)
    {
      const double first = l.At(l.First, i, j), second = l.At(l.Second, i, j);
      behind += second > 0.0 ? 1 : 0;
      wrong += second > 0.0 && !(second > first) ? 1 : 0;
    }
  }
  std::cout << what << ": " << behind << " pixels with a second layer, " << wrong
            << " not behind the first\n";
  ok &= PostFXTest::Check(behind > 2000 && wrong == 0, what + ": every second layer behind");
  // Floor below the sphere (row 5) and background (top row) have nothing behind.
  ok &= PostFXTest::Check(l.At(l.First, Width / 2, 5) > 0.0 && l.At(l.Second, Width / 2, 5) == 0.0,
    what + ": the open floor has no second layer");
  ok &= PostFXTest::Check(l.At(l.First, 5, Height - 1) == 0.0 && l.At(l.Second, 5, Height - 1) == 0.0,
    what + ": the background has none");
  return ok;
}
}

int TestHorizonSecondDepthLayer(int, char*[])
{
  bool ok = true;
  {
    vtkNew<vtkRenderer> renderer;
    const double floorOrigin[3] = { -4, 0, -4 }, floorX[3] = { 4, 0, -4 }, floorZ[3] = { -4, 0, 4 };
    renderer->AddActor(PostFXTest::MakePlane(floorOrigin, floorX, floorZ));
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(0, 1, 0);
    sphere->SetRadius(1.0);
    sphere->SetThetaResolution(96);
    sphere->SetPhiResolution(96);
    vtkNew<vtkReverseSense> inward;
    inward->SetInputConnection(sphere->GetOutputPort());
    inward->ReverseCellsOn();
    inward->ReverseNormalsOn();
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(0, 1, 8);
    camera->SetFocalPoint(0, 1, 0);
    camera->SetViewUp(0, 1, 0);
    renderer->ResetCameraClippingRange();
    PostFXTest::AOView view(renderer, Width, Height, 0.5);
    vtkPostFXSSAOPass* ao = view.AO;
    ao->SetMethodToHorizon();

    view.Window->Render();
    Layers single;
    ok &= PostFXTest::Check(ao->GetGBuffer()->ReadViewDepth(single.Image), "one layer read");
    ok &= PostFXTest::Check(!ao->GetGBuffer()->ReadSecondViewDepth(single.Image),
      "no second layer unless asked for");

    ao->SecondDepthLayerOn();
    view.Window->Render();
    ok &= PostFXTest::Check(
      (ao->GetGBuffer()->GetInputs() & vtkPostFXGBufferPass::SecondViewDepth) != 0,
      "Horizon asks the G-buffer for the second layer");
    Layers two;
    ok &= ReadLayers(ao, two) && SphereLayersRight(two, "outward sphere");
    ok &= PostFXTest::Check(PostFXTest::MaxAbsDifference(two.Image, single.Image) == 0.0,
      "the first layer is the same with the peel");

    vtkPostFXGBufferPass* gbuffer = ao->GetGBuffer();
    const int peels = gbuffer->GetStatistics().Peels;
    const int reused = ao->GetStatistics().ReusedOcclusions;
    view.Window->Render();
    ok &= PostFXTest::Check(gbuffer->GetStatistics().Peels == peels &&
        ao->GetStatistics().ReusedOcclusions == reused + 1,
      "an unchanged frame reuses the occlusion and peels nothing");
    camera->Azimuth(1.0);
    view.Window->Render();
    ok &= PostFXTest::Check(gbuffer->GetStatistics().Peels == peels + 1, "a moved camera peels again");
    camera->Azimuth(-1.0);
    view.Window->Render();
    ao->ReuseUnchangedOcclusionOff();
    view.Window->Render();
    view.Window->Render();
    ok &= PostFXTest::Check(gbuffer->GetStatistics().Peels == peels + 4,
      "without reuse, every frame peels");
    ao->ReuseUnchangedOcclusionOn();

    mapper->SetInputConnection(inward->GetOutputPort());
    view.Window->Render();
    Layers reversed;
    ok &= ReadLayers(ao, reversed) && SphereLayersRight(reversed, "inward sphere");

    ao->SetMethodToCrytek();
    view.Window->Render();
    ok &= PostFXTest::Check(ao->GetGBuffer()->GetSecondViewDepthTexture() == nullptr,
      "Crytek reads no second layer: none is captured");
    ao->SetMethodToHorizon();
    view.Window->Render();
    ok &= PostFXTest::Check(ao->GetGBuffer()->GetSecondViewDepthTexture() != nullptr,
      "back to Horizon: captured again");
    ao->SecondDepthLayerOff();
    view.Window->Render();
    ok &= PostFXTest::Check(ao->GetGBuffer()->GetSecondViewDepthTexture() == nullptr,
      "off again: the second layer's target is released");
    ok &= PostFXTest::CountGLErrors(view.Window, "the sphere scene") == 0;
    ao->ReleaseGraphicsResources(view.Window);
  }
  {
    PostFXTest::DefaultSceneReference scene(320, 240, 256);
    vtkPostFXSSAOPass* ao = scene.AO;
    ao->SetMethodToHorizon();
    ao->SetQuality(vtkPostFXSSAOPass::High);
    double rmse[2] = { 0.0, 0.0 };
    for (int layers = 1; layers <= 2; ++layers)
    {
      ao->SetSecondDepthLayer(layers == 2);
      scene.Window->Render();
      vtkSmartPointer<vtkImageData> occlusion = PostFXTest::Occlusion(ao);
      if (!PostFXTest::Check(occlusion != nullptr, "occlusion read back"))
      {
        return EXIT_FAILURE;
      }
      const PostFXTest::Statistics all = PostFXTest::Measure(occlusion, 0, 0, 319, 239);
      ok &= PostFXTest::Check(
        all.NonFinite == 0 && all.Min >= 0.0 && all.Max <= 1.0, "finite occlusion in [0, 1]");
      rmse[layers - 1] =
        PostFXTest::MaskedRMSE(occlusion, scene.Reference.Occlusion, scene.Reference.Covered);
    }
    std::cout << "default scene, Horizon High RMSE: one layer " << rmse[0] << ", two layers "
              << rmse[1] << " (" << rmse[1] / rmse[0] << "x)\n";
    ok &= PostFXTest::Check(rmse[1] <= 0.8 * rmse[0], "two layers: at most 0.8x the error");
    ok &= PostFXTest::CountGLErrors(scene.Window, "the default scene") == 0;
    ao->ReleaseGraphicsResources(scene.Window);
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
