// No halos: a sphere (radius 1) in front of a wall, with an AO radius R = 0.5,
// and the wall 1.5 R and 6 R (three sphere radii) behind the sphere. Every
// wall pixel is then farther than R from the sphere, so the wall's reference
// AO is exactly 0; a method without a range check (or falloff) darkens the
// wall around the sphere's silhouette, where screen-space samples land on the
// sphere far in front.
//
// Pixels are classified analytically (PostFXTest::PixelRay against the sphere
// and the wall plane). Statistics (mean, max) over the wall pixels whose
// distance in view (= world) units from the sphere's surface exceeds R:
// "interior" (at least 20 px from the image's edge), "band" (interior pixels
// whose ray passes within 1 + R of the sphere's centre: the ring around the
// silhouette where a halo shows) and "border" (the 20 px next to the edge,
// where samples fall off screen).
//
// Measured (200x160, default settings, Blur on), gap 1.5 R / 6 R:
//   Hemisphere: 0 everywhere (mean and max), both gaps.
//   Horizon: at most 5e-6 anywhere (rounding), both gaps. Its samples read
//     depth at texel centres: bilinearly filtered depth, as it read before,
//     returns depths between sphere and wall across the silhouette, within R
//     of the wall, and left a 1-2 pixel ring (band mean 0.019 / 0.0085,
//     interior max 0.26 / 0.16).
//   DepthOnly: 0 in the interior at both gaps (its range check ends at 3 radii
//     in front of the tangent plane, and the silhouette is 1 + gap = 3.5 R
//     and more in front of the wall). Separately, it darkens the left and
//     bottom image edges whatever the scene (border mean 0.07 / 0.06, max
//     0.56 / 0.59: off-screen samples read clamped edge depth while the
//     tangent plane is extrapolated): printed, not asserted here.
//   Crytek: a halo at both gaps (band mean 0.019 / 0.0087, max 0.083 / 0.044):
//     the seed algorithm has no range check, only the 1 / (1 + d) falloff.
// Half resolution (Hemisphere and Horizon again, HalfResolution on): 0 (to
//   rounding) everywhere for both (the ring was twice as wide there).
// Checked to fail: with the range check (Hemisphere, DepthOnly) or the falloff
// (Horizon) removed, band means were 0.087-0.105 (Hemisphere), 0.014-0.031
// (DepthOnly) and 0.136-0.157 (Horizon), maxima 0.61-0.63, 0.047-0.086 and
// 0.65, against the bounds below (Hemisphere, Horizon and DepthOnly interior
// max < 0.02). Crytek's halo is asserted present
// and bounded, so a change either way is noticed.
#include "PostFXTestUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

namespace
{
const double SphereRadius = 1.0; // centred at the origin
const double AORadius = 0.5;
const int Width = 200, Height = 160;
// Pixels this close to the image's edge have samples off screen: measured apart.
const int BorderMargin = 20;

// Wall pixels farther than AORadius from the sphere.
struct WallPixels
{
  std::vector<vtkIdType> Interior; // at least BorderMargin from the image's edge
  std::vector<vtkIdType> Band;     // interior, ray within SphereRadius + AORadius of the centre
  std::vector<vtkIdType> Border;   // within BorderMargin of the image's edge
};

// Distance along the unit ray to the sphere, or a negative value for a miss.
double HitSphere(const double o[3], const double d[3])
{
  const double b = o[0] * d[0] + o[1] * d[1] + o[2] * d[2];
  const double c = o[0] * o[0] + o[1] * o[1] + o[2] * o[2] - SphereRadius * SphereRadius;
  const double discriminant = b * b - c;
  return discriminant < 0.0 ? -1.0 : -b - std::sqrt(discriminant);
}

WallPixels ClassifyWall(vtkRenderer* renderer, double wallZ, double wallHalfSize)
{
  WallPixels wall;
  for (int j = 0; j < Height; ++j)
  {
    for (int i = 0; i < Width; ++i)
    {
      double o[3], d[3];
      PostFXTest::PixelRay(renderer, Width, Height, i, j, o, d);
      if (HitSphere(o, d) >= 0.0 || !(d[2] < 0.0))
      {
        continue;
      }
      const double t = (wallZ - o[2]) / d[2];
      const double p[3] = { o[0] + t * d[0], o[1] + t * d[1], wallZ };
      if (std::abs(p[0]) > wallHalfSize || std::abs(p[1]) > wallHalfSize)
      {
        continue;
      }
      const double distanceToSphere =
        std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - SphereRadius;
      if (!(distanceToSphere > AORadius))
      {
        continue;
      }
      const vtkIdType index = static_cast<vtkIdType>(j) * Width + i;
      if (std::min(std::min(i, Width - 1 - i), std::min(j, Height - 1 - j)) < BorderMargin)
      {
        wall.Border.push_back(index);
        continue;
      }
      wall.Interior.push_back(index);
      // Closest approach of the ray to the sphere's centre.
      const double along = -(o[0] * d[0] + o[1] * d[1] + o[2] * d[2]);
      const double c[3] = { o[0] + along * d[0], o[1] + along * d[1], o[2] + along * d[2] };
      if (std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) < SphereRadius + AORadius)
      {
        wall.Band.push_back(index);
      }
    }
  }
  return wall;
}

struct Bound
{
  double Mean = 0.0;
  double Max = 0.0;
  vtkIdType MaxAt = -1; // pixel index j * Width + i
};

std::ostream& operator<<(std::ostream& os, const Bound& b)
{
  return os << "mean " << b.Mean << " max " << b.Max << " at (" << b.MaxAt % Width << ", "
            << b.MaxAt / Width << ")";
}

Bound Measure(vtkImageData* occlusion, const std::vector<vtkIdType>& pixels)
{
  vtkDataArray* values = occlusion->GetPointData()->GetScalars();
  Bound b;
  for (vtkIdType index : pixels)
  {
    const double v = values->GetComponent(index, 0);
    b.Mean += v;
    if (v > b.Max || b.MaxAt < 0)
    {
      b.Max = v;
      b.MaxAt = index;
    }
  }
  b.Mean = pixels.empty() ? 0.0 : b.Mean / pixels.size();
  return b;
}

// The bounds stated at the top of the file, per method.
bool CheckBounds(const PostFXTest::AOConfiguration& c, const Bound& interior, const Bound& band,
  const Bound& border)
{
  switch (c.Method)
  {
    case vtkPostFXSSAOPass::Hemisphere:
    case vtkPostFXSSAOPass::Horizon:
      return interior.Max < 0.02 && border.Max < 0.02;
    case vtkPostFXSSAOPass::DepthOnly:
      // The image-edge darkening is a separate defect (see above): printed only.
      return interior.Max < 0.02;
    default:
      // Crytek: the seed has no range check; its halo is there, and bounded.
      return band.Max > 0.02 && band.Mean < 0.05;
  }
}

vtkSmartPointer<vtkActor> MakeSphere()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(SphereRadius);
  sphere->SetThetaResolution(96);
  sphere->SetPhiResolution(64);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  return actor;
}
}

int TestAONoHaloOnDistantWall(int, char*[])
{
  bool ok = true;
  for (double gapInRadii : { 1.5, 6.0 })
  {
    vtkNew<vtkRenderer> renderer;
    renderer->AddActor(MakeSphere());
    const double wallZ = -SphereRadius - gapInRadii * AORadius, half = 20.0;
    const double o[3] = { -half, -half, wallZ }, p1[3] = { half, -half, wallZ },
                 p2[3] = { -half, half, wallZ };
    renderer->AddActor(PostFXTest::MakePlane(o, p1, p2));
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(2.0, 1.3, 8.0);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
    renderer->ResetCameraClippingRange();

    PostFXTest::AOView view(renderer, Width, Height, AORadius);
    vtkRenderWindow* window = view.Window;
    vtkPostFXSSAOPass* ao = view.AO;
    window->Render(); // the camera's aspect and clipping range as rendered

    const WallPixels wall = ClassifyWall(renderer, wallZ, half);
    std::cout << "gap " << gapInRadii << " R: wall pixels " << wall.Interior.size() << " interior ("
              << wall.Band.size() << " in the band), " << wall.Border.size() << " border\n";
    ok &= PostFXTest::Check(wall.Interior.size() > 15000 && wall.Band.size() > 1500,
      "the wall fills the view around the sphere");
    const auto checkHalo = [&](const PostFXTest::AOConfiguration& c, vtkImageData* occlusion) {
      const Bound all = Measure(occlusion, wall.Interior);
      const Bound band = Measure(occlusion, wall.Band);
      const Bound border = Measure(occlusion, wall.Border);
      std::cout << "gap " << gapInRadii << " R, " << vtkPostFXSSAOPass::GetMethodName(c.Method)
                << (c.HalfResolution ? " half resolution" : "") << ": interior " << all << ", band "
                << band << ", border " << border << "\n";
      return PostFXTest::Check(CheckBounds(c, all, band, border), "halo bounds");
    };
    ok &= PostFXTest::ForEachConfiguration(window, ao, PostFXTest::AOConfigurations(), checkHalo);
    ok &= PostFXTest::CountGLErrors(window, "after rendering") == 0;
    renderer->SetPass(nullptr);
    ao->ReleaseGraphicsResources(window);
  }
  return ok ? 0 : 1;
}
