// vtkPostFXScreenSpaceReferenceAO, the screen-space limit (docs/algorithms.md):
// - on a scene with no hidden geometry (a wall and a floor seen obliquely, so
//   both are in the G-buffer) it matches the closed form and the ray-traced
//   reference (vtkPostFXReferenceAO) to Monte Carlo noise;
// - with the occluders hidden (a box floating above the floor seen from
//   straight above: its sides are edge-on and its bottom is behind its top;
//   and the edge-on wall of the reference's own test) it is lower than the
//   reference, by what the hidden faces occlude;
// - a flat floor is exactly unoccluded; bad input gives errors, not crashes.
// The G-buffers are synthesized on the CPU: each pixel's ray is cast against
// the scene's rectangles (no OpenGL), giving the view depth and normal a
// G-buffer holds.
#include "PostFXAOImage.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPostFXReferenceAO.h"
#include "vtkPostFXScreenSpaceReferenceAO.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <sstream>
#include <vector>

namespace
{
using Vec = glm::dvec3;

// A rectangle origin + s u + t v, s, t in [0, 1].
struct Rectangle
{
  Vec Origin, U, V;
};

// The scene twice: as actors for the ray-traced reference, as rectangles for
// the synthesized G-buffer.
struct Scene
{
  vtkNew<vtkRenderer> Renderer;
  std::vector<Rectangle> Rectangles;

  void Add(const Vec& origin, const Vec& u, const Vec& v)
  {
    this->Rectangles.push_back({ origin, u, v });
    vtkNew<vtkPoints> points;
    for (const Vec& p : { origin, origin + u, origin + u + v, origin + v })
    {
      points->InsertNextPoint(glm::value_ptr(p));
    }
    vtkNew<vtkCellArray> polys;
    const vtkIdType quad[4] = { 0, 1, 2, 3 };
    polys->InsertNextCell(4, quad);
    vtkNew<vtkPolyData> mesh;
    mesh->SetPoints(points);
    mesh->SetPolys(polys);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(mesh);
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    this->Renderer->AddActor(actor);
  }

  vtkCamera* Camera() { return this->Renderer->GetActiveCamera(); }

  // What the G-buffer would hold: the view depth and view-space normal of the
  // nearest rectangle along each pixel's ray (through the pixel centre).
  vtkSmartPointer<vtkImageData> GBuffer(int w, int h)
  {
    vtkMatrix4x4* worldToNDC =
      this->Camera()->GetCompositeProjectionTransformMatrix(static_cast<double>(w) / h, -1.0, 1.0);
    double ndcToWorld[16];
    vtkMatrix4x4::Invert(worldToNDC->GetData(), ndcToWorld);
    vtkMatrix4x4* view = this->Camera()->GetViewTransformMatrix();
    auto unproject = [&ndcToWorld](double x, double y, double z) {
      const double ndc[4] = { x, y, z, 1.0 };
      glm::dvec4 world;
      vtkMatrix4x4::MultiplyPoint(ndcToWorld, ndc, glm::value_ptr(world));
      return Vec(world) / world.w;
    };
    vtkNew<vtkFloatArray> depth, normals;
    depth->SetName("ViewDepth");
    depth->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    normals->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        const double x = 2.0 * (i + 0.5) / w - 1.0, y = 2.0 * (j + 0.5) / h - 1.0;
        const Vec origin = unproject(x, y, -1.0);
        const Vec direction = unproject(x, y, 1.0) - origin;
        double best = 1.0; // along the near-to-far segment
        Vec normal(0.0);
        for (const Rectangle& r : this->Rectangles)
        {
          const Vec n = glm::cross(r.U, r.V);
          const double facing = glm::dot(n, direction);
          if (std::abs(facing) < 1e-15)
          {
            continue;
          }
          const double t = glm::dot(n, r.Origin - origin) / facing;
          const Vec q = origin + t * direction - r.Origin;
          const double s = glm::dot(q, r.U) / glm::dot(r.U, r.U);
          const double u = glm::dot(q, r.V) / glm::dot(r.V, r.V);
          if (t > 0.0 && t < best && s >= 0.0 && s <= 1.0 && u >= 0.0 && u <= 1.0)
          {
            best = t;
            normal = glm::normalize(facing > 0.0 ? -n : n);
          }
        }
        const vtkIdType pixel = static_cast<vtkIdType>(j) * w + i;
        float n3[3] = { 0.f, 0.f, 0.f };
        double d = 0.0;
        if (best < 1.0)
        {
          const Vec p = origin + best * direction;
          double world[4] = { p.x, p.y, p.z, 1.0 }, eye[4];
          view->MultiplyPoint(world, eye);
          d = -eye[2];
          for (int c = 0; c < 3; ++c)
          {
            n3[c] = static_cast<float>(view->GetElement(c, 0) * normal.x +
              view->GetElement(c, 1) * normal.y + view->GetElement(c, 2) * normal.z);
          }
        }
        depth->SetValue(pixel, static_cast<float>(d));
        normals->SetTypedTuple(pixel, n3);
      }
    }
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(w, h, 1);
    image->GetPointData()->AddArray(depth);
    image->GetPointData()->AddArray(normals);
    return image;
  }
};

using PostFXUnit::AOImage;
using PostFXUnit::ReadAOImage;

AOImage ScreenSpace(
  Scene& scene, int w, int h, double radius, int rays, double thickness = VTK_DOUBLE_MAX)
{
  vtkNew<vtkPostFXScreenSpaceReferenceAO> oracle;
  oracle->SetThickness(thickness);
  oracle->SetInputData(scene.GBuffer(w, h));
  oracle->SetCamera(scene.Camera());
  oracle->SetRadius(radius);
  oracle->SetRaysPerPixel(rays);
  EXPECT_TRUE(oracle->GetExecutive()->Update());
  return ReadAOImage(oracle->GetOutput());
}

AOImage RayTraced(Scene& scene, int w, int h, double radius, int rays)
{
  vtkNew<vtkPostFXReferenceAO> reference;
  reference->SetRenderer(scene.Renderer);
  reference->SetImageSize(w, h);
  reference->SetRadius(radius);
  reference->SetRaysPerPixel(rays);
  EXPECT_TRUE(reference->GetExecutive()->Update());
  return ReadAOImage(reference->GetOutput());
}

// AO on a floor at distance d from an infinite wall, radius r (docs/algorithms.md).
double WallAO(double d, double r)
{
  const double a = d / r;
  return a >= 1.0 ? 0.0 : (std::acos(a) - a * std::sqrt(1.0 - a * a)) / vtkMath::Pi();
}

// RMS of a - b over the pixels `select` takes, and their number.
double RMS(const std::function<double(int, int)>& difference,
  const std::function<bool(int, int)>& select, int w, int h, int& count)
{
  double sum = 0.0;
  count = 0;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      if (select(i, j))
      {
        const double e = difference(i, j);
        sum += e * e;
        ++count;
      }
    }
  }
  return count ? std::sqrt(sum / count) : NAN;
}

// Floor z = 0 for x >= 0 and a wall x = 0 (both 8 wide along y, 4 deep and
// high), seen from +x +z at 45 degrees with a parallel camera: both faces are
// in the image. Image x runs along world -y... whichever way: the tests use
// the world position of each pixel, recovered from the camera.
struct ObliqueWall
{
  static constexpr double Radius = 0.5;
  Scene S;
  ObliqueWall()
  {
    S.Add({ 0, -4, 0 }, { 0, 8, 0 }, { 4, 0, 0 });
    S.Add({ 0, -4, 0 }, { 0, 8, 0 }, { 0, 0, 4 });
    vtkCamera* camera = S.Camera();
    camera->SetPosition(10, 0, 10);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(-1, 0, 1);
    camera->ParallelProjectionOn();
    camera->SetParallelScale(1.5);
    camera->SetClippingRange(1.0, 30.0);
  }
};
}

// No hidden geometry: the screen-space limit is the ray-traced AO, whatever
// is assumed behind the surfaces (nothing reaches behind them here).
class VisibleWall : public testing::TestWithParam<double>
{};

TEST_P(VisibleWall, MatchesClosedFormAndReference)
{
  ObliqueWall scene;
  const int w = 72, h = 72, rays = 1024;
  const AOImage oracle = ScreenSpace(scene.S, w, h, ObliqueWall::Radius, rays, GetParam());
  const AOImage reference = RayTraced(scene.S, w, h, ObliqueWall::Radius, rays);
  ASSERT_EQ(oracle.Width, w);
  ASSERT_EQ(reference.Width, w);
  // Image x along world y (2 * 1.5 wide); image y along the 45-degree diagonal:
  // row j's centre is s = (j + 0.5) / h * 3 - 1.5 units from the crease along
  // the image's up, i.e. a floor point at x = -s sqrt(2) (s < 0) or a wall
  // point at z = s sqrt(2) (s > 0). Compared: at least a radius inside the
  // image's sides (the walls and floor beyond are outside the image: the
  // screen-space limit does not know them).
  auto distance = [&](int j) { return std::abs(((j + 0.5) / h * 3.0 - 1.5) * std::sqrt(2.0)); };
  const double pixelWidth = 3.0 / w;
  auto compared = [&](int i, int j) {
    const double y = (i + 0.5) * pixelWidth - 1.5;
    return std::abs(y) < 1.5 - ObliqueWall::Radius && oracle.IsCovered(i, j) &&
      distance(j) > pixelWidth; // not the crease's own row
  };
  int count = 0;
  const double rmsClosedForm =
    RMS([&](int i, int j) { return oracle.AO(i, j) - WallAO(distance(j), ObliqueWall::Radius); },
      compared, w, h, count);
  const double rmsReference =
    RMS([&](int i, int j) { return oracle.AO(i, j) - reference.AO(i, j); }, compared, w, h, count);
  double bias = 0.0;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      if (compared(i, j))
      {
        bias += (oracle.AO(i, j) - WallAO(distance(j), ObliqueWall::Radius)) / count;
      }
    }
  }
  std::cout << count << " pixels: RMS against the closed form " << rmsClosedForm
            << ", against the reference " << rmsReference << ", mean difference " << bias << "\n";
  ASSERT_GT(count, 1500);
  // Monte Carlo alone: sigma <= 1 / (2 sqrt(1024)) = 0.0156 per pixel, about
  // 0.011 RMS over these pixels; twice that for two independent estimates.
  EXPECT_LT(rmsClosedForm, 0.02);
  EXPECT_LT(rmsReference, 0.025);
  EXPECT_LT(std::abs(bias), 0.004);
}
INSTANTIATE_TEST_SUITE_P(PostFXScreenSpaceReferenceAO, VisibleWall,
  testing::Values(0.0, 0.25, VTK_DOUBLE_MAX), [](const testing::TestParamInfo<double>& info) {
    return info.param == 0.0 ? std::string("ZeroThickness")
      : info.param < 1.0     ? std::string("QuarterRadius")
                             : std::string("HeightField");
  });

// The floating box of the two tests below: a unit box 0.05 radii above a
// floor, seen from straight above by a parallel camera (4 x 4 world units).
struct FloatingBox
{
  static constexpr double Radius = 1.0, Gap = 0.05, Height = 1.0;
  static constexpr int Size = 64, Rays = 256;
  Scene S;
  FloatingBox()
  {
    this->S.Add({ -4, -4, 0 }, { 8, 0, 0 }, { 0, 8, 0 }); // floor
    const Vec lo(-0.5, -0.5, Gap), hi(0.5, 0.5, Gap + Height);
    this->S.Add({ lo.x, lo.y, hi.z }, { 1, 0, 0 }, { 0, 1, 0 }); // top
    this->S.Add({ lo.x, lo.y, lo.z }, { 1, 0, 0 }, { 0, 1, 0 }); // bottom
    this->S.Add({ lo.x, lo.y, lo.z }, { 1, 0, 0 }, { 0, 0, Height });
    this->S.Add({ lo.x, hi.y, lo.z }, { 1, 0, 0 }, { 0, 0, Height });
    this->S.Add({ lo.x, lo.y, lo.z }, { 0, 1, 0 }, { 0, 0, Height });
    this->S.Add({ hi.x, lo.y, lo.z }, { 0, 1, 0 }, { 0, 0, Height });
    vtkCamera* camera = this->S.Camera();
    camera->SetPosition(0, 0, 10);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
    camera->ParallelProjectionOn();
    camera->SetParallelScale(2.0);
    camera->SetClippingRange(1.0, 20.0);
  }
  // View depths of the box's top and bottom (the camera is 10 above the floor).
  static double TopDepth() { return 10.0 - (Gap + Height); }
  static double BottomDepth() { return 10.0 - Gap; }
  // Floor pixel (i, j) within half a radius of the box's footprint.
  static bool Beside(int i, int j)
  {
    const double x = (i + 0.5) / Size * 4.0 - 2.0, y = (j + 0.5) / Size * 4.0 - 2.0;
    const double dx = std::max(std::abs(x) - 0.5, 0.0), dy = std::max(std::abs(y) - 0.5, 0.0);
    const double d = std::hypot(dx, dy);
    return d > 0.03 && d < 0.5;
  }
  // The sum and the largest of an image's AO over the pixels Beside() the box.
  struct Floor
  {
    double Sum = 0.0, Max = 0.0;
    int Count = 0;
  };
  static Floor FloorBeside(const AOImage& image)
  {
    Floor floor;
    for (int j = 0; j < Size; ++j)
    {
      for (int i = 0; i < Size; ++i)
      {
        if (Beside(i, j))
        {
          floor.Sum += image.AO(i, j);
          floor.Max = std::max(floor.Max, static_cast<double>(image.AO(i, j)));
          ++floor.Count;
        }
      }
    }
    return floor;
  }
};

// The occluders hidden: a box floating above the floor, seen from straight
// above. Its sides are edge-on and its bottom lies behind its top, so only the
// top (1.05 radii above the floor, beyond the radius) is in the G-buffer. With
// nothing assumed behind it (thickness 0) the screen-space limit finds no
// occlusion on the floor around the box, while the ray-traced reference finds
// the box's sides and bottom; as a height field (the default) the box is solid
// down to the floor, a little more than the real box with its gap below.
TEST(PostFXScreenSpaceReferenceAO, HiddenOccluderMakesItLighter)
{
  FloatingBox box;
  Scene& s = box.S;
  const int size = FloatingBox::Size, rays = FloatingBox::Rays;
  const double radius = FloatingBox::Radius;
  const AOImage oracle = ScreenSpace(s, size, size, radius, rays, 0.0);
  const AOImage heightField = ScreenSpace(s, size, size, radius, rays);
  const AOImage reference = RayTraced(s, size, size, radius, rays);
  // Floor pixels within half a radius of the box's footprint.
  const FloatingBox::Floor floor = FloatingBox::FloorBeside(oracle);
  const double oracleSum = floor.Sum, oracleMax = floor.Max;
  const double referenceSum = FloatingBox::FloorBeside(reference).Sum;
  const double heightFieldSum = FloatingBox::FloorBeside(heightField).Sum;
  const int count = floor.Count;
  std::cout << count << " floor pixels beside the box: mean AO screen-space limit "
            << oracleSum / count << " (max " << oracleMax << "), ray-traced "
            << referenceSum / count << ", as a height field " << heightFieldSum / count << "\n";
  ASSERT_GT(count, 500);
  EXPECT_EQ(oracleMax, 0.0) << "only the box's top is known, beyond the radius";
  EXPECT_GT(referenceSum / count, 0.1) << "the hidden sides and bottom occlude";
  EXPECT_NEAR(heightFieldSum / count, referenceSum / count, 0.02)
    << "solid down to the floor, as the box nearly is (its gap is 0.05 radii)";
  // Where both see the same thing (the box's top) they agree.
  double topDifference = 0.0;
  int top = 0;
  for (int j = 0; j < size; ++j)
  {
    for (int i = 0; i < size; ++i)
    {
      const double x = (i + 0.5) / size * 4.0 - 2.0, y = (j + 0.5) / size * 4.0 - 2.0;
      if (std::abs(x) < 0.45 && std::abs(y) < 0.45)
      {
        topDifference = std::max(
          topDifference, static_cast<double>(std::abs(oracle.AO(i, j) - reference.AO(i, j))));
        ++top;
      }
    }
  }
  EXPECT_GT(top, 100);
  EXPECT_EQ(topDifference, 0.0) << "an open plane is unoccluded in both";
}

// A plane seen in perspective at an angle: exactly unoccluded (no self-hits
// between the pixel patches), covered where the plane is.
TEST(PostFXScreenSpaceReferenceAO, PlaneIsUnoccluded)
{
  Scene s;
  s.Add({ -50, -50, 0 }, { 100, 0, 0 }, { 0, 100, 0 });
  vtkCamera* camera = s.Camera();
  camera->SetPosition(0, -6, 2);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(40);
  camera->SetClippingRange(0.5, 200.0);
  const AOImage oracle = ScreenSpace(s, 48, 36, 1.0, 128);
  int covered = 0;
  float most = 0.f;
  for (int j = 0; j < 36; ++j)
  {
    for (int i = 0; i < 48; ++i)
    {
      covered += oracle.IsCovered(i, j);
      most = std::max(most, oracle.AO(i, j));
    }
  }
  EXPECT_GT(covered, 48 * 10);
  EXPECT_LT(covered, 48 * 36); // the horizon: sky at the top
  EXPECT_EQ(most, 0.f);
}

TEST(PostFXScreenSpaceReferenceAO, BadInputGivesErrors)
{
  vtkNew<vtkPostFXScreenSpaceReferenceAO> oracle;
  int errors = 0;
  vtkNew<vtkCallbackCommand> onError; // counted, and kept off the test log
  onError->SetClientData(&errors);
  onError->SetCallback(
    [](vtkObject*, unsigned long, void* count, void*) { ++*static_cast<int*>(count); });
  oracle->AddObserver(vtkCommand::ErrorEvent, onError);
  vtkNew<vtkImageData> empty;
  empty->SetDimensions(4, 4, 1);
  oracle->SetInputData(empty);
  vtkNew<vtkCamera> camera;
  oracle->SetCamera(camera);
  EXPECT_FALSE(oracle->GetExecutive()->Update()) << "no ViewDepth or Normals arrays";
  EXPECT_EQ(errors, 1);
  oracle->SetCamera(nullptr);
  Scene s;
  oracle->SetInputData(s.GBuffer(8, 8));
  EXPECT_FALSE(oracle->GetExecutive()->Update()) << "no camera";
  EXPECT_EQ(errors, 2);
  oracle->SetRadius(-1.0);
  EXPECT_EQ(oracle->GetRadius(), 0.0);
  oracle->SetRaysPerPixel(0);
  EXPECT_EQ(oracle->GetRaysPerPixel(), 1);
  std::ostringstream print;
  oracle->Print(print);
  EXPECT_NE(print.str().find("RaysPerPixel: 1"), std::string::npos);
}

// The same floating box with a second depth layer (docs/algorithms.md):
// behind the box's top the next surface along each ray is its bottom, so the
// pixel's solid is exactly the box (gap included), and the screen-space limit
// over two layers finds the reference's occlusion beside it, closer than the
// height field does; floor pixels have nothing behind them (0: a shell).
TEST(PostFXScreenSpaceReferenceAO, SecondLayerRecoversHiddenBox)
{
  FloatingBox box;
  Scene& s = box.S;
  const int size = FloatingBox::Size, rays = FloatingBox::Rays;
  const double radius = FloatingBox::Radius;
  vtkSmartPointer<vtkImageData> gbuffer = s.GBuffer(size, size);
  vtkDataArray* first = gbuffer->GetPointData()->GetArray("ViewDepth");
  vtkNew<vtkFloatArray> second;
  second->SetName("SecondViewDepth");
  second->SetNumberOfTuples(first->GetNumberOfTuples());
  int topPixels = 0;
  for (vtkIdType i = 0; i < first->GetNumberOfTuples(); ++i)
  {
    const bool top = std::abs(first->GetComponent(i, 0) - FloatingBox::TopDepth()) < 1e-4;
    second->SetValue(i, top ? static_cast<float>(FloatingBox::BottomDepth()) : 0.f);
    topPixels += top ? 1 : 0;
  }
  ASSERT_GT(topPixels, 100);
  gbuffer->GetPointData()->AddArray(second);

  vtkNew<vtkPostFXScreenSpaceReferenceAO> oracle;
  oracle->SetInputData(gbuffer);
  oracle->SetCamera(s.Camera());
  oracle->SetRadius(radius);
  oracle->SetRaysPerPixel(rays);
  ASSERT_TRUE(oracle->GetExecutive()->Update());
  const AOImage twoLayers = ReadAOImage(oracle->GetOutput());
  const AOImage heightField = ScreenSpace(s, size, size, radius, rays);
  const AOImage reference = RayTraced(s, size, size, radius, rays);
  const FloatingBox::Floor floor = FloatingBox::FloorBeside(twoLayers);
  const double twoLayerSum = floor.Sum;
  const double referenceSum = FloatingBox::FloorBeside(reference).Sum;
  const double heightFieldSum = FloatingBox::FloorBeside(heightField).Sum;
  const int count = floor.Count;
  std::cout << count << " floor pixels beside the box: mean AO over two layers "
            << twoLayerSum / count << ", ray-traced " << referenceSum / count
            << ", as a height field " << heightFieldSum / count << "\n";
  ASSERT_GT(count, 500);
  EXPECT_GT(twoLayerSum / count, 0.1) << "the box behind its top occludes";
  EXPECT_NEAR(twoLayerSum / count, referenceSum / count, 0.01)
    << "the two layers bound the box exactly";
  EXPECT_LT(std::abs(twoLayerSum - referenceSum), std::abs(heightFieldSum - referenceSum))
    << "closer than the height field, which fills the gap below the box";
}
