// The CPU twins of the G-buffer reading functions and the random-vector map.
#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPostFXMath.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
vtkPostFXMath::Projection CameraProjection(bool parallel, double nearPlane, double farPlane)
{
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0, 0, 10);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetClippingRange(nearPlane, farPlane);
  camera->SetParallelProjection(parallel);
  camera->SetParallelScale(2.0);
  return vtkPostFXMath::ProjectionFromMatrix(camera->GetProjectionTransformMatrix(1.5, -1, 1));
}

// Window depth of a view-space point, as OpenGL computes it.
double WindowDepth(bool parallel, double nearPlane, double farPlane, double distance)
{
  vtkNew<vtkCamera> camera;
  camera->SetPosition(0, 0, 10);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetClippingRange(nearPlane, farPlane);
  camera->SetParallelProjection(parallel);
  camera->SetParallelScale(2.0);
  double view[4] = { 0.3, -0.2, -distance, 1.0 }, clip[4];
  camera->GetProjectionTransformMatrix(1.5, -1, 1)->MultiplyPoint(view, clip);
  return 0.5 * clip[2] / clip[3] + 0.5;
}
}

TEST(PostFXMath, PerspectiveDepthLinearizationInvertsTheProjection)
{
  const vtkPostFXMath::Projection p = CameraProjection(false, 0.5, 200.0);
  EXPECT_FALSE(p.Parallel);
  EXPECT_NEAR(vtkPostFXMath::LinearDepth(p, 0.0), 0.5, 1e-12);   // near plane
  EXPECT_NEAR(vtkPostFXMath::LinearDepth(p, 1.0), 200.0, 1e-9);  // far plane
  for (double distance : { 0.5, 1.0, 7.25, 50.0, 199.0 })
  {
    EXPECT_NEAR(vtkPostFXMath::LinearDepth(p, WindowDepth(false, 0.5, 200.0, distance)), distance,
      1e-9 * distance);
  }
}

TEST(PostFXMath, ParallelDepthLinearizationInvertsTheProjection)
{
  const vtkPostFXMath::Projection p = CameraProjection(true, 2.0, 30.0);
  EXPECT_TRUE(p.Parallel);
  EXPECT_NEAR(vtkPostFXMath::LinearDepth(p, 0.0), 2.0, 1e-12);
  EXPECT_NEAR(vtkPostFXMath::LinearDepth(p, 1.0), 30.0, 1e-12);
  // Affine in window depth for a parallel camera.
  EXPECT_NEAR(vtkPostFXMath::LinearDepth(p, 0.5), 16.0, 1e-12);
  for (double distance : { 2.0, 3.3, 17.0, 29.5 })
  {
    EXPECT_NEAR(
      vtkPostFXMath::LinearDepth(p, WindowDepth(true, 2.0, 30.0, distance)), distance, 1e-12);
  }
}

TEST(PostFXMath, ViewPositionRoundTripsBothProjections)
{
  for (bool parallel : { false, true })
  {
    vtkNew<vtkCamera> camera;
    camera->SetPosition(0, 0, 10);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetClippingRange(1.0, 40.0);
    camera->SetParallelProjection(parallel);
    camera->SetWindowCenter(0.2, -0.1); // off-axis terms must be handled too
    vtkMatrix4x4* m = camera->GetProjectionTransformMatrix(1.5, -1, 1);
    const vtkPostFXMath::Projection p = vtkPostFXMath::ProjectionFromMatrix(m);
    const double view[4] = { 0.7, -0.4, -12.0, 1.0 };
    double clip[4];
    m->MultiplyPoint(view, clip);
    const double u = 0.5 * clip[0] / clip[3] + 0.5, v = 0.5 * clip[1] / clip[3] + 0.5;
    const double depth = 0.5 * clip[2] / clip[3] + 0.5;
    double position[3];
    vtkPostFXMath::ViewPosition(p, u, v, depth, position);
    for (int i = 0; i < 3; ++i)
    {
      EXPECT_NEAR(position[i], view[i], 1e-9) << (parallel ? "parallel" : "perspective") << " axis " << i;
    }
  }
}

TEST(PostFXMath, RandomMapHoldsUnitVectors)
{
  const std::vector<float> map = vtkPostFXMath::RandomUnitVectors(4, 7u);
  ASSERT_EQ(map.size(), 4u * 4u * 2u);
  for (size_t i = 0; i < map.size(); i += 2)
  {
    EXPECT_NEAR(std::hypot(map[i], map[i + 1]), 1.0, 1e-6);
  }
}

TEST(PostFXMath, RandomMapIsDeterministicPerSeed)
{
  EXPECT_EQ(vtkPostFXMath::RandomUnitVectors(4, 42u), vtkPostFXMath::RandomUnitVectors(4, 42u));
  EXPECT_NE(vtkPostFXMath::RandomUnitVectors(4, 42u), vtkPostFXMath::RandomUnitVectors(4, 43u));
}

TEST(PostFXMath, RandomMapDirectionsAreSpread)
{
  // 16 directions should not all sit in one half-plane: their mean is short.
  const std::vector<float> map = vtkPostFXMath::RandomUnitVectors(4, 20170120u);
  double mx = 0, my = 0;
  for (size_t i = 0; i < map.size(); i += 2)
  {
    mx += map[i];
    my += map[i + 1];
  }
  EXPECT_LT(std::hypot(mx, my) / 16.0, 0.5);
}
