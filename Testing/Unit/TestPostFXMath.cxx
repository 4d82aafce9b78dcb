// The CPU twins of the G-buffer reading functions and the random-vector map.
// Expected values come from GLM's OpenGL projection (glm::frustum, glm::ortho,
// glm::project) of the camera's settings, independent of VTK's matrices.
#include "vtkCamera.h"
#include "vtkMatrix4x4.h"
#include "vtkPostFXMath.h"
#include "vtkSmartPointer.h"

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
// A camera on +z looking at the origin, its aspect 1.5 and view angle 30
// degrees (VTK's default).
struct TestCamera
{
  bool Parallel;
  double Near, Far;
  double ParallelScale = 2.0;
  double CenterX = 0.0, CenterY = 0.0; // vtkCamera::SetWindowCenter: off-axis terms

  static constexpr double Aspect = 1.5;
  static constexpr double ViewAngle = 30.0;

  vtkSmartPointer<vtkCamera> Camera() const
  {
    auto camera = vtkSmartPointer<vtkCamera>::New();
    camera->SetPosition(0, 0, 10);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetClippingRange(this->Near, this->Far);
    camera->SetParallelProjection(this->Parallel);
    camera->SetParallelScale(this->ParallelScale);
    camera->SetViewAngle(ViewAngle);
    camera->SetWindowCenter(this->CenterX, this->CenterY);
    return camera;
  }

  /** The terms read from the camera's view-to-clip matrix: what is tested. */
  vtkPostFXMath::Projection Terms() const
  {
    return vtkPostFXMath::ProjectionFromMatrix(
      this->Camera()->GetProjectionTransformMatrix(Aspect, -1, 1));
  }

  /**
   * The same projection built by GLM from the settings: the view volume's
   * half height is the parallel scale, or the near distance times
   * tan(angle / 2); the window centre shifts it by that much per unit.
   */
  glm::dmat4 GLMProjection() const
  {
    const double halfHeight =
      this->Parallel ? this->ParallelScale : this->Near * std::tan(glm::radians(ViewAngle) / 2.0);
    const double halfWidth = Aspect * halfHeight;
    const double left = (this->CenterX - 1.0) * halfWidth;
    const double right = (this->CenterX + 1.0) * halfWidth;
    const double bottom = (this->CenterY - 1.0) * halfHeight;
    const double top = (this->CenterY + 1.0) * halfHeight;
    return this->Parallel ? glm::ortho(left, right, bottom, top, this->Near, this->Far)
                          : glm::frustum(left, right, bottom, top, this->Near, this->Far);
  }

  /** Window coordinates (u, v, depth) in [0, 1]^3 of a view point, as OpenGL computes them. */
  glm::dvec3 Window(const glm::dvec3& view) const
  {
    return glm::project(view, glm::dmat4(1.0), this->GLMProjection(), glm::dvec4(0, 0, 1, 1));
  }

  double WindowDepth(double distance) const { return this->Window({ 0.3, -0.2, -distance }).z; }
};
}

// VTK's matrices are row-major, GLM's column-major: VTK's Element[row][column]
// is GLM's m[column][row]. ProjectionFromMatrix must read the entries the
// shaders need from VTK's layout.
TEST(PostFXMath, ProjectionTermsAreThoseOfGLMsFrustumAndOrtho)
{
  for (bool parallel : { false, true })
  {
    const char* name = parallel ? "parallel" : "perspective";
    const TestCamera camera{ parallel, 1.0, 40.0, 1.0, 0.2, -0.1 };
    const glm::dmat4 m = camera.GLMProjection();
    const vtkSmartPointer<vtkCamera> vtk = camera.Camera();
    vtkMatrix4x4* matrix = vtk->GetProjectionTransformMatrix(TestCamera::Aspect, -1, 1);
    for (int row = 0; row < 4; ++row)
    {
      for (int column = 0; column < 4; ++column)
      {
        EXPECT_NEAR(matrix->GetElement(row, column), m[column][row], 1e-12)
          << name << " (" << row << ", " << column << ")";
      }
    }
    const vtkPostFXMath::Projection p = camera.Terms();
    EXPECT_EQ(p.Parallel, parallel) << name;
    EXPECT_NEAR(p.XScale, m[0][0], 1e-12) << name;
    EXPECT_NEAR(p.YScale, m[1][1], 1e-12) << name;
    EXPECT_NEAR(p.DepthA, m[2][2], 1e-12) << name;
    EXPECT_NEAR(p.DepthB, m[3][2], 1e-12) << name;
    EXPECT_NEAR(p.XCenter, parallel ? -m[3][0] : m[2][0], 1e-12) << name;
    EXPECT_NEAR(p.YCenter, parallel ? -m[3][1] : m[2][1], 1e-12) << name;
  }
}

TEST(PostFXMath, PerspectiveDepthLinearizationInvertsTheProjection)
{
  const TestCamera camera{ false, 0.5, 200.0 };
  const vtkPostFXMath::Projection p = camera.Terms();
  EXPECT_FALSE(p.Parallel);
  EXPECT_NEAR(vtkPostFXMath::LinearDepth(p, 0.0), 0.5, 1e-12);  // near plane
  EXPECT_NEAR(vtkPostFXMath::LinearDepth(p, 1.0), 200.0, 1e-9); // far plane
  for (double distance : { 0.5, 1.0, 7.25, 50.0, 199.0 })
  {
    EXPECT_NEAR(
      vtkPostFXMath::LinearDepth(p, camera.WindowDepth(distance)), distance, 1e-9 * distance);
  }
}

TEST(PostFXMath, ParallelDepthLinearizationInvertsTheProjection)
{
  const TestCamera camera{ true, 2.0, 30.0 };
  const vtkPostFXMath::Projection p = camera.Terms();
  EXPECT_TRUE(p.Parallel);
  EXPECT_NEAR(vtkPostFXMath::LinearDepth(p, 0.0), 2.0, 1e-12);
  EXPECT_NEAR(vtkPostFXMath::LinearDepth(p, 1.0), 30.0, 1e-12);
  // Affine in window depth for a parallel camera.
  EXPECT_NEAR(vtkPostFXMath::LinearDepth(p, 0.5), 16.0, 1e-12);
  for (double distance : { 2.0, 3.3, 17.0, 29.5 })
  {
    EXPECT_NEAR(vtkPostFXMath::LinearDepth(p, camera.WindowDepth(distance)), distance, 1e-12);
  }
}

TEST(PostFXMath, ViewPositionRoundTripsBothProjections)
{
  for (bool parallel : { false, true })
  {
    // Off-axis: the window centre's terms must be handled too.
    const TestCamera camera{ parallel, 1.0, 40.0, 1.0, 0.2, -0.1 };
    const glm::dvec3 view(0.7, -0.4, -12.0);
    const glm::dvec3 window = camera.Window(view);
    double position[3];
    vtkPostFXMath::ViewPosition(camera.Terms(), window.x, window.y, window.z, position);
    for (int i = 0; i < 3; ++i)
    {
      EXPECT_NEAR(position[i], view[i], 1e-9)
        << (parallel ? "parallel" : "perspective") << " axis " << i;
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
