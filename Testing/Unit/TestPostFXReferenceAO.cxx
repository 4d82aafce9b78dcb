// vtkPostFXReferenceAO against closed forms (docs/algorithms.md, "Reference
// ambient occlusion"): planes, the base of a wall, an inside corner, with
// binomial Monte Carlo bounds; plus determinism, progress and bad input.
#include "PostFXAOImage.h"

#include "vtkActor.h"
#include "vtkAssembly.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPostFXReferenceAO.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace
{
using Vec = glm::dvec3;

// The parallelogram origin + s u + t v (s, t in [0, 1]) as n x n four-sided
// polygons, which the filter has to triangulate. Its normal is u x v.
vtkSmartPointer<vtkPolyData> Quad(const Vec& origin, const Vec& u, const Vec& v, int n = 1)
{
  vtkNew<vtkPoints> points;
  for (int b = 0; b <= n; ++b)
  {
    for (int a = 0; a <= n; ++a)
    {
      const double s = static_cast<double>(a) / n, t = static_cast<double>(b) / n;
      points->InsertNextPoint(glm::value_ptr(origin + s * u + t * v));
    }
  }
  vtkNew<vtkCellArray> polys;
  for (int b = 0; b < n; ++b)
  {
    for (int a = 0; a < n; ++a)
    {
      const vtkIdType k = b * (n + 1) + a;
      const vtkIdType quad[4] = { k, k + 1, k + n + 2, k + n + 1 };
      polys->InsertNextCell(4, quad);
    }
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

// A latitude-longitude sphere: triangle strips between the rings, triangle
// fans (as polygons) at the poles, so that strips are exercised too.
vtkSmartPointer<vtkPolyData> Sphere(const Vec& centre, double radius, int rings, int segments)
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(centre[0], centre[1], centre[2] + radius); // 0: north pole
  for (int k = 1; k < rings; ++k)
  {
    const double theta = vtkMath::Pi() * k / rings;
    for (int m = 0; m < segments; ++m)
    {
      const double phi = 2.0 * vtkMath::Pi() * m / segments;
      points->InsertNextPoint(centre[0] + radius * std::sin(theta) * std::cos(phi),
        centre[1] + radius * std::sin(theta) * std::sin(phi), centre[2] + radius * std::cos(theta));
    }
  }
  const vtkIdType south = points->InsertNextPoint(centre[0], centre[1], centre[2] - radius);
  auto ring = [segments](
                int k, int m) -> vtkIdType { return 1 + (k - 1) * segments + m % segments; };
  vtkNew<vtkCellArray> strips;
  for (int k = 1; k + 1 < rings; ++k)
  {
    std::vector<vtkIdType> strip;
    for (int m = 0; m <= segments; ++m)
    {
      strip.push_back(ring(k, m));
      strip.push_back(ring(k + 1, m));
    }
    strips->InsertNextCell(static_cast<vtkIdType>(strip.size()), strip.data());
  }
  vtkNew<vtkCellArray> fans;
  for (int m = 0; m < segments; ++m)
  {
    const vtkIdType north[3] = { 0, ring(1, m), ring(1, m + 1) };
    const vtkIdType bottom[3] = { south, ring(rings - 1, m + 1), ring(rings - 1, m) };
    fans->InsertNextCell(3, north);
    fans->InsertNextCell(3, bottom);
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetStrips(strips);
  mesh->SetPolys(fans);
  return mesh;
}

vtkActor* AddActor(vtkRenderer* renderer, vtkPolyData* mesh)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  return actor; // the renderer holds it
}

// Straight down -z onto (x, y), parallel projection, halfHeight world units
// from the image centre to its top edge; image x = world x, image y = world y.
void LookDown(vtkCamera* camera, double x, double y, double halfHeight)
{
  camera->SetPosition(x, y, 10.0);
  camera->SetFocalPoint(x, y, 0.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(halfHeight);
  camera->SetClippingRange(1.0, 20.0);
}

using PostFXUnit::AOImage;

AOImage Trace(vtkPostFXReferenceAO* ao)
{
  if (!ao->GetExecutive()->Update())
  {
    ADD_FAILURE() << "the update failed";
    return AOImage();
  }
  vtkImageData* output = ao->GetOutput();
  EXPECT_EQ(output->GetPointData()->GetScalars(), output->GetPointData()->GetArray("Occlusion"));
  return PostFXUnit::ReadAOImage(output);
}

// ---- Closed forms (derived in docs/algorithms.md) --------------------------

// Area of the segment {x >= a} of the unit disk, a >= 0.
double Segment(double a)
{
  return a >= 1.0 ? 0.0 : std::acos(a) - a * std::sqrt(1.0 - a * a);
}

// Area of {x >= a, y >= b} inside the unit disk, a, b >= 0.
double QuarterRegion(double a, double b)
{
  if (a * a + b * b >= 1.0)
  {
    return 0.0;
  }
  // F' = sqrt(1 - x^2): the area under the circle.
  auto F = [](double x) { return 0.5 * (x * std::sqrt(1.0 - x * x) + std::asin(x)); };
  const double xEnd = std::sqrt(1.0 - b * b);
  return F(xEnd) - F(a) - b * (xEnd - a);
}

// AO on a floor at distance d from an infinite wall, radius r.
double WallAO(double d, double r)
{
  return Segment(d / r) / vtkMath::Pi();
}

// AO on a floor at distances dx, dy from two walls meeting at a right angle.
double CornerAO(double dx, double dy, double r)
{
  const double a = dx / r, b = dy / r;
  return (Segment(a) + Segment(b) - QuarterRegion(a, b)) / vtkMath::Pi();
}

// ---- Monte Carlo bounds ---------------------------------------------------

// min(1, 2 min(P(K <= k), P(K >= k))) for K ~ Binomial(n, p), 0 < p < 1: the
// exact two-sided tail, valid where the normal approximation is not (p near 0).
double BinomialTwoSidedTail(int k, int n, double p)
{
  double lower = 0.0, upper = 0.0;
  for (int m = 0; m <= n; ++m)
  {
    const double pmf = std::exp(std::lgamma(n + 1.0) - std::lgamma(m + 1.0) -
      std::lgamma(n - m + 1.0) + m * std::log(p) + (n - m) * std::log1p(-p));
    lower += m <= k ? pmf : 0.0;
    upper += m >= k ? pmf : 0.0;
  }
  return std::min(1.0, 2.0 * std::min(lower, upper));
}

struct Agreement
{
  int Compared = 0;     // covered pixels
  int ExactMisses = 0;  // expected 0 (or 1) exactly, got something else
  double MinTail = 1.0; // smallest two-sided binomial tail probability
  double MeanZ = 0.0;   // over pixels where N p (1 - p) >= 10 (z is then ~ N(0, 1))
  double RmsZ = 0.0;
  int ZPixels = 0;
  double RowCorrelation = 0.0;    // of z between horizontal neighbours
  double ColumnCorrelation = 0.0; // of z between vertical neighbours
  double RMSE = 0.0;              // against the closed form, over covered pixels
};

// The hit count k = AO * N of every covered pixel is Binomial(N, p) with p
// the closed form, if the estimator is right.
Agreement Compare(const AOImage& image, int rays, const std::function<double(int, int)>& expected)
{
  Agreement result;
  double sumZ = 0.0, sumZ2 = 0.0, sumE2 = 0.0;
  std::vector<double> z(image.Occlusion.size(), std::nan(""));
  for (int j = 0; j < image.Height; ++j)
  {
    for (int i = 0; i < image.Width; ++i)
    {
      if (!image.IsCovered(i, j))
      {
        continue;
      }
      ++result.Compared;
      const double p = expected(i, j);
      const double ao = image.AO(i, j);
      sumE2 += (ao - p) * (ao - p);
      const int k = static_cast<int>(std::lround(ao * rays));
      if (p <= 0.0 || p >= 1.0)
      {
        result.ExactMisses += k != (p <= 0.0 ? 0 : rays);
        continue;
      }
      result.MinTail = std::min(result.MinTail, BinomialTwoSidedTail(k, rays, p));
      const double variance = p * (1.0 - p) / rays;
      if (rays * p * (1.0 - p) >= 10.0)
      {
        sumZ += (ao - p) / std::sqrt(variance);
        sumZ2 += (ao - p) * (ao - p) / variance;
        ++result.ZPixels;
        z[static_cast<size_t>(j) * image.Width + i] = (ao - p) / std::sqrt(variance);
      }
    }
  }
  // z has mean 0 and variance 1, so the mean product of neighbours is their
  // correlation: 0 when every pixel has its own random sequence.
  auto correlation = [&](int di, int dj) {
    double sum = 0.0;
    int count = 0;
    for (int j = 0; j + dj < image.Height; ++j)
    {
      for (int i = 0; i + di < image.Width; ++i)
      {
        const double product = z[static_cast<size_t>(j) * image.Width + i] *
          z[static_cast<size_t>(j + dj) * image.Width + i + di];
        if (!std::isnan(product))
        {
          sum += product;
          ++count;
        }
      }
    }
    return count ? sum / count : 0.0;
  };
  result.RowCorrelation = correlation(1, 0);
  result.ColumnCorrelation = correlation(0, 1);
  result.MeanZ = result.ZPixels ? sumZ / result.ZPixels : 0.0;
  result.RmsZ = result.ZPixels ? std::sqrt(sumZ2 / result.ZPixels) : 0.0;
  result.RMSE = result.Compared ? std::sqrt(sumE2 / result.Compared) : 0.0;
  return result;
}

// Per pixel the tail must exceed 1e-7: with the ~4000 pixels a test compares,
// a correct estimator fails with probability below 4e-4 for any seed (union
// bound). Over the ~2000 pixels with N p (1 - p) >= 10, z is close to
// N(0, 1): its mean has a standard deviation of ~0.023, so |mean| < 0.12 is
// 5 sigma, and catches a bias of an eighth of a pixel's sigma (~0.002 in AO
// at 1024 rays) that no single pixel shows; the RMS of z (1 for any
// binomial) has a standard deviation of ~0.016, so [0.9, 1.1] is a 6-sigma
// band that still catches a variance off by 20% (e.g. stratified rays);
// neighbours' correlation, like the mean, must stay within 0.12 of 0.
void ExpectAgreement(const Agreement& a)
{
  EXPECT_GT(a.Compared, 0);
  EXPECT_EQ(a.ExactMisses, 0) << "pixels with an exact expectation (0 or 1) that missed it";
  EXPECT_GT(a.MinTail, 1e-7) << "a pixel's hit count is implausible under the closed form";
  EXPECT_GT(a.ZPixels, 500);
  EXPECT_LT(std::abs(a.MeanZ), 0.12);
  EXPECT_GT(a.RmsZ, 0.9);
  EXPECT_LT(a.RmsZ, 1.1);
  EXPECT_LT(std::abs(a.RowCorrelation), 0.12);
  EXPECT_LT(std::abs(a.ColumnCorrelation), 0.12);
  if (std::getenv("POSTFX_PRINT_STATISTICS")) // the numbers docs/algorithms.md quotes
  {
    std::cout << "compared " << a.Compared << ", min tail " << a.MinTail << ", mean z " << a.MeanZ
              << ", RMS z " << a.RmsZ << " over " << a.ZPixels << ", neighbour correlation "
              << a.RowCorrelation << " / " << a.ColumnCorrelation << "\n";
  }
}

// ---- Scenes -------------------------------------------------------------

// Floor z = 0 for x in [0, 4] and a wall x = 0 (4 high), both spanning y in
// [-4, 4] (at least a radius beyond every pixel), radius 1. The camera looks down at
// x in [-0.25, 1.75], y in [-1, 1]: the first eighth of the columns sees
// nothing, the rest sees the floor at d = x from the wall.
struct WallScene
{
  static constexpr double Radius = 1.0;
  static constexpr double MinX = -0.25, MaxX = 1.75;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkPostFXReferenceAO> AO;
  int Size;

  explicit WallScene(int size = 64)
    : Size(size)
  {
    // The floor's u x v is -z, away from the camera: the filter must turn it.
    AddActor(this->Renderer, Quad({ 0, -4, 0 }, { 0, 8, 0 }, { 4, 0, 0 }, 8));
    AddActor(this->Renderer, Quad({ 0, -4, 0 }, { 0, 8, 0 }, { 0, 0, 4 }, 2));
    LookDown(this->Renderer->GetActiveCamera(), 0.5 * (MinX + MaxX), 0.0, 0.5 * (MaxX - MinX));
    this->AO->SetRenderer(this->Renderer);
    this->AO->SetImageSize(size, size);
    this->AO->SetRadius(Radius);
  }

  // World x of column i's centre.
  double X(int i) const { return MinX + (i + 0.5) * (MaxX - MinX) / this->Size; }
  double Expected(int i, int) const { return WallAO(this->X(i), Radius); }
};

// Floor z = 0 for x, y in [0, 4] and walls x = 0 and y = 0 (4 high), radius 1;
// the camera looks down at [0, 1.2] x [0, 1.2].
struct CornerScene
{
  static constexpr double Radius = 1.0;
  static constexpr double Extent = 1.2;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkPostFXReferenceAO> AO;
  int Size;

  explicit CornerScene(int size)
    : Size(size)
  {
    AddActor(this->Renderer, Quad({ 0, 0, 0 }, { 4, 0, 0 }, { 0, 4, 0 }, 8));
    AddActor(this->Renderer, Quad({ 0, 0, 0 }, { 0, 4, 0 }, { 0, 0, 4 }));
    AddActor(this->Renderer, Quad({ 0, 0, 0 }, { 0, 0, 4 }, { 4, 0, 0 }));
    LookDown(this->Renderer->GetActiveCamera(), 0.5 * Extent, 0.5 * Extent, 0.5 * Extent);
    this->AO->SetRenderer(this->Renderer);
    this->AO->SetImageSize(size, size);
    this->AO->SetRadius(Radius);
  }

  double Coordinate(int k) const { return (k + 0.5) * Extent / this->Size; }
  double Expected(int i, int j) const
  {
    return CornerAO(this->Coordinate(i), this->Coordinate(j), Radius);
  }
};

// Records the filter's errors and warnings, and its executive's, instead of
// printing them.
struct Messages
{
  std::string Errors;
  std::string Warnings;
  vtkNew<vtkCallbackCommand> Callback;

  explicit Messages(vtkAlgorithm* algorithm)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback([](vtkObject*, unsigned long event, void* self, void* text) {
      auto* messages = static_cast<Messages*>(self);
      (event == vtkCommand::ErrorEvent ? messages->Errors : messages->Warnings) +=
        static_cast<const char*>(text);
    });
    for (vtkObject* object :
      { static_cast<vtkObject*>(algorithm), static_cast<vtkObject*>(algorithm->GetExecutive()) })
    {
      object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
      object->AddObserver(vtkCommand::WarningEvent, this->Callback);
    }
  }
};
}

TEST(PostFXReferenceAO, ClosedFormsAtKnownPoints)
{
  EXPECT_NEAR(WallAO(0.0, 1.0), 0.5, 1e-15);
  EXPECT_EQ(WallAO(1.0, 1.0), 0.0);
  EXPECT_NEAR(CornerAO(0.0, 0.0, 1.0), 0.75, 1e-15);
  EXPECT_NEAR(QuarterRegion(0.0, 0.0), vtkMath::Pi() / 4, 1e-15);
  // Far from one wall, the corner is the base of the other wall.
  EXPECT_NEAR(CornerAO(0.3, 2.0, 1.0), WallAO(0.3, 1.0), 1e-15);
  // The quarter region by counting the points of a fine grid.
  const int n = 2000;
  for (auto ab : { std::array<double, 2>{ 0.2, 0.5 }, { 0.6, 0.1 }, { 0.0, 0.9 } })
  {
    int inside = 0;
    for (int b = 0; b < n; ++b)
    {
      for (int a = 0; a < n; ++a)
      {
        const double x = (a + 0.5) / n, y = (b + 0.5) / n;
        inside += x >= ab[0] && y >= ab[1] && x * x + y * y <= 1.0;
      }
    }
    EXPECT_NEAR(QuarterRegion(ab[0], ab[1]), static_cast<double>(inside) / (n * n), 2e-3);
  }
}

TEST(PostFXReferenceAO, DefaultsClampsAndPrintSelf)
{
  vtkNew<vtkPostFXReferenceAO> ao;
  EXPECT_EQ(ao->GetRenderer(), nullptr);
  EXPECT_EQ(ao->GetImageSize()[0], 0);
  EXPECT_EQ(ao->GetImageSize()[1], 0);
  EXPECT_DOUBLE_EQ(ao->GetRadius(), 0.5);
  EXPECT_EQ(ao->GetRaysPerPixel(), 64);
  EXPECT_EQ(ao->GetSeed(), 1u);
  ao->SetRadius(-1.0);
  EXPECT_DOUBLE_EQ(ao->GetRadius(), 0.0);
  ao->SetRadius(1e40);
  EXPECT_DOUBLE_EQ(ao->GetRadius(), 1e30);
  ao->SetRaysPerPixel(0);
  EXPECT_EQ(ao->GetRaysPerPixel(), 1);
  ao->SetRaysPerPixel(1 << 20);
  EXPECT_EQ(ao->GetRaysPerPixel(), 1 << 16);
  std::ostringstream text;
  ao->Print(text);
  for (const char* name : { "Renderer", "ImageSize", "Radius", "RaysPerPixel", "Seed" })
  {
    EXPECT_NE(text.str().find(name), std::string::npos) << name;
  }
}

// A plane alone occludes nothing: every covered pixel is exactly 0, seen from
// either side. Float rounding makes rays hit their own triangle unless they
// start off the surface by enough; the two cases need the offset's two
// scale terms: a plane far from the origin (coordinates of 1e4), and two
// huge triangles seen up close with a small radius (corners 5e3 away).
TEST(PostFXReferenceAO, PlaneIsUnoccluded)
{
  struct Case
  {
    const char* Name;
    Vec Offset;     // of the plane's centre from the origin
    double Size;    // edge of the square plane
    int Resolution; // n x n quads
    double Radius;
    double Height; // of the camera over the plane
  };
  for (const Case& c : { Case{ "far", { 1e4, -7e3, 3e3 }, 40, 16, 0.5, 12 },
         Case{ "huge triangles", { 30, 20, 10 }, 1e4, 1, 0.01, 0.3 } })
  {
    for (double side : { 1.0, -1.0 })
    {
      vtkNew<vtkRenderer> renderer;
      const double h = 0.5 * c.Size;
      vtkActor* plane =
        AddActor(renderer, Quad({ -h, -h, 0 }, { c.Size, 0, 0 }, { 0, c.Size, 0 }, c.Resolution));
      plane->SetPosition(c.Offset[0], c.Offset[1], c.Offset[2]);
      plane->RotateX(35);
      plane->RotateZ(20);
      // The camera in the plane's own frame, above (or below) it, looking obliquely.
      auto toWorld = [plane](double x, double y, double z) {
        const double local[4] = { x, y, z, 1.0 };
        double world[4];
        plane->GetMatrix()->MultiplyPoint(local, world);
        return Vec{ world[0], world[1], world[2] };
      };
      const Vec eye = toWorld(0.4 * c.Height, -2 * c.Height, side * c.Height);
      const Vec target = toWorld(0.13, 0.07, 0);
      vtkCamera* camera = renderer->GetActiveCamera();
      camera->SetPosition(eye[0], eye[1], eye[2]);
      camera->SetFocalPoint(target[0], target[1], target[2]);
      camera->SetViewUp(0, 0, 1);
      camera->SetViewAngle(50);
      camera->SetClippingRange(0.01 * c.Height, 100 * c.Height);
      vtkNew<vtkPostFXReferenceAO> ao;
      ao->SetRenderer(renderer);
      ao->SetImageSize(64, 48);
      ao->SetRadius(c.Radius);
      ao->SetRaysPerPixel(64);
      const AOImage image = Trace(ao);
      ASSERT_EQ(image.Width, 64);
      ASSERT_EQ(image.Height, 48);
      const auto covered = std::count(image.Covered.begin(), image.Covered.end(), 1);
      EXPECT_GT(covered, image.Width * image.Height / 3) << c.Name << ", side " << side;
      EXPECT_LT(covered, image.Width * image.Height) << c.Name << ", side " << side; // horizon
      EXPECT_EQ(*std::max_element(image.Occlusion.begin(), image.Occlusion.end()), 0.0f)
        << c.Name << ", side " << side;
    }
  }
}

// The base of a wall: AO(d) = (acos(a) - a sqrt(1 - a^2)) / pi, a = d / R.
TEST(PostFXReferenceAO, WallBaseMatchesClosedForm)
{
  WallScene scene;
  const int rays = 1024;
  scene.AO->SetRaysPerPixel(rays);
  const AOImage image = Trace(scene.AO);
  ASSERT_EQ(image.Width, scene.Size);
  // Column i covers the floor exactly where its centre has x > 0: this pins
  // pixel centres and column 0 at the left (world -x).
  for (int j = 0; j < image.Height; ++j)
  {
    for (int i = 0; i < image.Width; ++i)
    {
      ASSERT_EQ(image.IsCovered(i, j), scene.X(i) > 0.0) << i << ", " << j;
    }
  }
  const Agreement a = Compare(image, rays, [&scene](int i, int j) { return scene.Expected(i, j); });
  ExpectAgreement(a);
}

// Inside corner: inclusion-exclusion of the two wall segments and the quarter
// region; 3/4 at the corner itself.
TEST(PostFXReferenceAO, InsideCornerMatchesClosedForm)
{
  CornerScene scene(48);
  const int rays = 1024;
  scene.AO->SetRaysPerPixel(rays);
  const AOImage image = Trace(scene.AO);
  ASSERT_EQ(image.Width, scene.Size);
  EXPECT_EQ(std::count(image.Covered.begin(), image.Covered.end(), 1), scene.Size * scene.Size);
  const Agreement a = Compare(image, rays, [&scene](int i, int j) { return scene.Expected(i, j); });
  ExpectAgreement(a);
  // The pixel nearest the corner (1/80 of a radius from each wall) is close
  // to 3/4, and so is its estimate (4 sigma at 1024 rays is 0.054).
  EXPECT_NEAR(scene.Expected(0, 0), 0.75, 0.01);
  EXPECT_NEAR(image.AO(0, 0), scene.Expected(0, 0), 0.054);
}

// The error falls as 1/sqrt(rays): a factor 2 for each factor 4 in rays.
TEST(PostFXReferenceAO, ErrorFallsAsOneOverSqrtRays)
{
  WallScene scene;
  std::vector<double> rmse;
  for (int rays : { 16, 64, 256 })
  {
    scene.AO->SetRaysPerPixel(rays);
    const AOImage image = Trace(scene.AO);
    rmse.push_back(
      Compare(image, rays, [&scene](int i, int j) { return scene.Expected(i, j); }).RMSE);
  }
  if (std::getenv("POSTFX_PRINT_STATISTICS"))
  {
    std::cout << "RMSE at 16, 64, 256 rays: " << rmse[0] << ", " << rmse[1] << ", " << rmse[2]
              << "\n";
  }
  for (size_t k = 1; k < rmse.size(); ++k)
  {
    const double ratio = rmse[k - 1] / rmse[k];
    EXPECT_GT(ratio, 1.6) << "RMSE " << rmse[k - 1] << " -> " << rmse[k];
    EXPECT_LT(ratio, 2.5) << "RMSE " << rmse[k - 1] << " -> " << rmse[k];
  }
}

// Same seed, same bits, whatever the backend and thread count; another seed
// gives other noise.
TEST(PostFXReferenceAO, DeterministicForASeed)
{
  WallScene scene(32);
  scene.AO->SetRaysPerPixel(64);
  const AOImage first = Trace(scene.AO);

  WallScene again(32);
  again.AO->SetRaysPerPixel(64);
  const AOImage second = Trace(again.AO);
  EXPECT_EQ(first.Occlusion, second.Occlusion);
  EXPECT_EQ(first.Covered, second.Covered);

  // As many threads as cores: TBB warns when asked for more.
  const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (const auto& config : { vtkSMPTools::Config{ 1, "Sequential", false },
         vtkSMPTools::Config{ threads, "STDThread", true },
         vtkSMPTools::Config{ threads, "TBB", true } })
  {
    WallScene threaded(32);
    threaded.AO->SetRaysPerPixel(64);
    AOImage image;
    vtkSMPTools::LocalScope(config, [&]() { image = Trace(threaded.AO); });
    EXPECT_EQ(image.Occlusion, first.Occlusion)
      << config.Backend << ", " << config.MaxNumberOfThreads;
  }

  again.AO->SetSeed(2);
  const AOImage other = Trace(again.AO);
  int differing = 0;
  for (size_t k = 0; k < first.Occlusion.size(); ++k)
  {
    differing += first.Occlusion[k] != other.Occlusion[k];
  }
  // About half the pixels have 0 < AO < 1; nearly all of those differ.
  EXPECT_GT(differing, static_cast<int>(first.Occlusion.size() / 4));
}

// Progress rises in steps to 1, reported on the calling thread.
TEST(PostFXReferenceAO, ReportsProgress)
{
  WallScene scene(64);
  scene.AO->SetRaysPerPixel(4);
  struct Record
  {
    std::vector<double> Values;
    bool OffThread = false;
    std::thread::id Caller = std::this_thread::get_id();
  } record;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetClientData(&record);
  observer->SetCallback([](vtkObject*, unsigned long, void* data, void* progress) {
    auto* r = static_cast<Record*>(data);
    r->Values.push_back(*static_cast<double*>(progress));
    r->OffThread = r->OffThread || std::this_thread::get_id() != r->Caller;
  });
  scene.AO->AddObserver(vtkCommand::ProgressEvent, observer);
  Trace(scene.AO);
  ASSERT_FALSE(record.Values.empty());
  EXPECT_FALSE(record.OffThread);
  EXPECT_TRUE(std::is_sorted(record.Values.begin(), record.Values.end()));
  EXPECT_EQ(record.Values.back(), 1.0);
  // 64 rows in chunks of 16: 1/4, 1/2 and 3/4 on the way.
  EXPECT_GE(std::count_if(record.Values.begin(), record.Values.end(),
              [](double v) { return v > 0.0 && v < 1.0; }),
    3);
}

// Aborting from a progress observer stops before the next chunk of rows.
TEST(PostFXReferenceAO, AbortStopsBetweenChunks)
{
  WallScene scene(64);
  scene.AO->SetRaysPerPixel(4);
  vtkNew<vtkCallbackCommand> observer;
  observer->SetCallback([](vtkObject* caller, unsigned long, void*, void* progress) {
    if (*static_cast<double*>(progress) > 0.0)
    {
      static_cast<vtkAlgorithm*>(caller)->AbortExecuteOn();
    }
  });
  scene.AO->AddObserver(vtkCommand::ProgressEvent, observer);
  scene.AO->GetExecutive()->Update();
  auto* covered =
    vtkUnsignedCharArray::SafeDownCast(scene.AO->GetOutput()->GetPointData()->GetArray("Covered"));
  ASSERT_NE(covered, nullptr);
  for (int j = 0; j < 64; ++j)
  {
    // Column 40 sees the floor; rows past the first chunk were never traced.
    EXPECT_EQ(covered->GetValue(j * 64 + 40), j < 16 ? 1 : 0) << "row " << j;
  }
}

// Row 0 is the bottom of the image. An off-axis camera (window centre) moves
// the image as the GPU's projection does: VTK shifts the view window by the
// window centre, so the scene moves the other way.
TEST(PostFXReferenceAO, RowZeroIsAtTheBottom)
{
  vtkNew<vtkRenderer> renderer;
  AddActor(renderer, Quad({ -4, -4, 0 }, { 8, 0, 0 }, { 0, 4, 0 })); // y < 0 only
  LookDown(renderer->GetActiveCamera(), 0.0, 0.0, 1.0);
  vtkNew<vtkPostFXReferenceAO> ao;
  ao->SetRenderer(renderer);
  ao->SetImageSize(16, 32);
  ao->SetRaysPerPixel(1);
  for (double windowCentreY : { 0.0, 0.5 })
  {
    renderer->GetActiveCamera()->SetWindowCenter(0.0, windowCentreY);
    const AOImage image = Trace(ao);
    // World y = 0 lands at NDC y = -windowCentreY: row 16, or row 8.
    const int firstUncovered = windowCentreY == 0.0 ? 16 : 8;
    for (int j = 0; j < 32; ++j)
    {
      EXPECT_EQ(image.IsCovered(5, j), j < firstUncovered) << "row " << j;
    }
  }
}

// A sphere resting on a floor, in perspective from above: the floor around
// the contact is occluded, the floor further than sqrt(3) radii is not (the
// sphere is then more than R = its radius away), nor is the sphere's top.
TEST(PostFXReferenceAO, SphereOnFloorInPerspective)
{
  vtkNew<vtkRenderer> renderer;
  AddActor(renderer, Quad({ -5, -5, 0 }, { 10, 0, 0 }, { 0, 10, 0 }, 10));
  AddActor(renderer, Sphere({ 0, 0, 1 }, 1.0, 32, 64));
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 6);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(40);
  camera->SetClippingRange(0.5, 20);
  vtkNew<vtkPostFXReferenceAO> ao;
  ao->SetRenderer(renderer);
  const int size = 96;
  ao->SetImageSize(size, size);
  ao->SetRadius(1.0);
  ao->SetRaysPerPixel(256);
  const AOImage image = Trace(ao);
  ASSERT_EQ(image.Width, size);

  // A pixel's ray leaves the eye at tan(angle) = ndcRadius * tan(20 degrees).
  // The sphere's equator is seen at tan = 1/5, i.e. ndcRadius 0.55.
  double nearSum = 0.0;
  int nearCount = 0, top = 0, far = 0;
  for (int j = 0; j < size; ++j)
  {
    for (int i = 0; i < size; ++i)
    {
      ASSERT_TRUE(image.IsCovered(i, j));
      const double x = 2.0 * (i + 0.5) / size - 1.0, y = 2.0 * (j + 0.5) / size - 1.0;
      const double ndcRadius = std::sqrt(x * x + y * y);
      const double floorDistance = 6.0 * ndcRadius * std::tan(vtkMath::RadiansFromDegrees(20.0));
      if (ndcRadius < 0.5) // the sphere above its equator: nothing within R above it
      {
        EXPECT_EQ(image.AO(i, j), 0.0f) << i << ", " << j;
        ++top;
      }
      else if (floorDistance > 1.3 && floorDistance < 1.5) // floor 0.64-0.8 from the sphere
      {
        nearSum += image.AO(i, j);
        ++nearCount;
      }
      else if (floorDistance > 1.8)
      {
        EXPECT_EQ(image.AO(i, j), 0.0f) << i << ", " << j;
        ++far;
      }
    }
  }
  EXPECT_GT(top, 100);
  EXPECT_GT(far, 1000);
  ASSERT_GT(nearCount, 100);
  EXPECT_GT(nearSum / nearCount, 0.05);
}

// Translucent actors neither occlude nor are hit: a translucent shelf over
// half of the floor changes nothing; made opaque, it occludes the floor beside it.
TEST(PostFXReferenceAO, TranslucentActorsAreLeftOut)
{
  vtkNew<vtkRenderer> renderer;
  AddActor(renderer, Quad({ -4, -4, 0 }, { 8, 0, 0 }, { 0, 8, 0 }));
  vtkActor* shelf = AddActor(renderer, Quad({ -4, -4, 0.3 }, { 4, 0, 0 }, { 0, 8, 0 })); // x < 0
  shelf->GetProperty()->SetOpacity(0.5);
  LookDown(renderer->GetActiveCamera(), 0.0, 0.0, 1.0); // x in [-1, 1]
  vtkNew<vtkPostFXReferenceAO> ao;
  ao->SetRenderer(renderer);
  ao->SetImageSize(16, 16);
  ao->SetRaysPerPixel(64);
  ao->SetRadius(1.0);
  const AOImage seeThrough = Trace(ao);
  EXPECT_EQ(std::count(seeThrough.Covered.begin(), seeThrough.Covered.end(), 1), 256);
  EXPECT_EQ(*std::max_element(seeThrough.Occlusion.begin(), seeThrough.Occlusion.end()), 0.0f);
  shelf->GetProperty()->SetOpacity(1.0);
  const AOImage opaque = Trace(ao);
  EXPECT_GT(opaque.AO(8, 8), 0.1f); // the floor at x = 1/16, beside the shelf's edge
}

// The output follows changes to the actors, the camera and the mesh without
// a Modified() on the filter.
TEST(PostFXReferenceAO, ReexecutesWhenTheSceneChanges)
{
  vtkNew<vtkRenderer> renderer;
  auto mesh = Quad({ -4, -4, 0 }, { 4, 0, 0 }, { 0, 8, 0 }); // x in [-4, 0]
  vtkActor* actor = AddActor(renderer, mesh);
  LookDown(renderer->GetActiveCamera(), 0.0, 0.0, 1.0); // x in [-1, 1]
  vtkNew<vtkPostFXReferenceAO> ao;
  ao->SetRenderer(renderer);
  ao->SetImageSize(16, 16);
  ao->SetRaysPerPixel(1);
  // Whether columns 4 and 12 (a quarter and three quarters across) see the quad.
  auto seen = [&ao]() {
    const AOImage image = Trace(ao);
    return std::array<bool, 2>{ image.IsCovered(4, 8), image.IsCovered(12, 8) };
  };
  EXPECT_EQ(seen(), (std::array<bool, 2>{ true, false }));
  actor->SetPosition(4, 0, 0); // x in [0, 4]
  EXPECT_EQ(seen(), (std::array<bool, 2>{ false, true }));
  LookDown(renderer->GetActiveCamera(), 2.0, 0.0, 1.0); // x in [1, 3]
  EXPECT_EQ(seen(), (std::array<bool, 2>{ true, true }));
  for (vtkIdType k = 0; k < mesh->GetNumberOfPoints(); ++k) // x in [2, 6]
  {
    double point[3];
    mesh->GetPoint(k, point);
    point[0] += 2.0;
    mesh->GetPoints()->SetPoint(k, point);
  }
  mesh->GetPoints()->Modified();
  EXPECT_EQ(seen(), (std::array<bool, 2>{ false, true }));
}

// Parts of an assembly are placed by the assembly's matrix times their own.
TEST(PostFXReferenceAO, AssemblyPartsUseTheirComposedMatrix)
{
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(Quad({ -4, -4, 0 }, { 4, 0, 0 }, { 0, 8, 0 })); // x in [-4, 0]
  vtkNew<vtkActor> part;
  part->SetMapper(mapper);
  part->SetPosition(1, 0, 0); // x in [-3, 1]
  vtkNew<vtkAssembly> assembly;
  assembly->AddPart(part);
  assembly->SetPosition(2, 0, 0); // x in [-1, 3]
  renderer->AddViewProp(assembly);
  LookDown(renderer->GetActiveCamera(), 0.0, 0.0, 2.0); // x in [-2, 2]
  vtkNew<vtkPostFXReferenceAO> ao;
  ao->SetRenderer(renderer);
  ao->SetImageSize(16, 16);
  ao->SetRaysPerPixel(1);
  const AOImage image = Trace(ao);
  for (int i = 0; i < 16; ++i)
  {
    const double x = -2.0 + (i + 0.5) / 4.0;
    EXPECT_EQ(image.IsCovered(i, 8), x > -1.0) << "column " << i;
  }
}

TEST(PostFXReferenceAO, ImageSizeFromTheViewport)
{
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  window->SetSize(80, 30);
  vtkNew<vtkRenderer> renderer;
  renderer->SetViewport(0.0, 0.0, 0.5, 1.0);
  window->AddRenderer(renderer);
  AddActor(renderer, Quad({ -4, -4, 0 }, { 8, 0, 0 }, { 0, 8, 0 }));
  LookDown(renderer->GetActiveCamera(), 0.0, 0.0, 1.0);
  vtkNew<vtkPostFXReferenceAO> ao;
  ao->SetRenderer(renderer);
  ao->SetRaysPerPixel(1);
  const AOImage image = Trace(ao);
  EXPECT_EQ(image.Width, 40);
  EXPECT_EQ(image.Height, 30);
}

TEST(PostFXReferenceAO, BadInputGivesClearErrors)
{
  {
    vtkNew<vtkPostFXReferenceAO> ao;
    Messages messages(ao);
    EXPECT_EQ(ao->GetExecutive()->Update(), 0);
    EXPECT_NE(messages.Errors.find("No renderer"), std::string::npos) << messages.Errors;
  }
  {
    vtkNew<vtkRenderer> renderer; // no camera yet
    vtkNew<vtkPostFXReferenceAO> ao;
    ao->SetRenderer(renderer);
    ao->SetImageSize(8, 8);
    Messages messages(ao);
    EXPECT_EQ(ao->GetExecutive()->Update(), 0);
    EXPECT_NE(messages.Errors.find("no active camera"), std::string::npos) << messages.Errors;
    EXPECT_FALSE(renderer->IsActiveCameraCreated()); // the filter did not make one
  }
  {
    vtkNew<vtkRenderer> renderer;
    renderer->GetActiveCamera();
    vtkNew<vtkPostFXReferenceAO> ao;
    ao->SetRenderer(renderer);
    Messages messages(ao);
    EXPECT_EQ(ao->GetExecutive()->Update(), 0); // 0x0 and no window
    EXPECT_NE(messages.Errors.find("no render window"), std::string::npos) << messages.Errors;
    ao->SetImageSize(0, 8);
    messages.Errors.clear();
    EXPECT_EQ(ao->GetExecutive()->Update(), 0);
    EXPECT_NE(messages.Errors.find("Image size 0x8 has no pixels"), std::string::npos)
      << messages.Errors;
  }
  {
    // Empty scene: a warning, and an all-zero image.
    vtkNew<vtkRenderer> renderer;
    renderer->GetActiveCamera();
    vtkNew<vtkPostFXReferenceAO> ao;
    ao->SetRenderer(renderer);
    ao->SetImageSize(8, 4);
    Messages messages(ao);
    const AOImage image = Trace(ao);
    EXPECT_TRUE(messages.Errors.empty()) << messages.Errors;
    EXPECT_NE(messages.Warnings.find("no opaque polygonal geometry"), std::string::npos);
    ASSERT_EQ(image.Occlusion.size(), 32u);
    EXPECT_EQ(std::count(image.Occlusion.begin(), image.Occlusion.end(), 0.0f), 32);
    EXPECT_EQ(std::count(image.Covered.begin(), image.Covered.end(), 0), 32);
  }
}

// Speed on this machine, for docs/algorithms.md: run with
//   PostFXUnitTests --gtest_also_run_disabled_tests --gtest_filter='*Speed*'
TEST(PostFXReferenceAO, DISABLED_SpeedWall256)
{
  WallScene scene(256);
  scene.AO->SetRaysPerPixel(256);
  const auto start = std::chrono::steady_clock::now();
  const AOImage image = Trace(scene.AO);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto covered = std::count(image.Covered.begin(), image.Covered.end(), 1);
  const double rays = static_cast<double>(covered) * 256 + 256.0 * 256; // occlusion + primary
  std::cout << "256x256, 256 rays per pixel, " << vtkSMPTools::GetEstimatedNumberOfThreads()
            << " threads: " << seconds << " s, " << rays / seconds / 1e6 << " Mrays/s\n";
}
