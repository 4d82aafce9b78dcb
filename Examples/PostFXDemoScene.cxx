#include "PostFXDemoScene.h"

#include "PostFXBounds.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkContourFilter.h"
#include "vtkCubeSource.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"

#include <algorithm>
#include <cmath>

namespace
{
vtkActor* AddActor(
  vtkRenderer* renderer, vtkAlgorithmOutput* geometry, double r, double g, double b)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(geometry);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->SetDiffuse(0.8);
  actor->GetProperty()->SetAmbient(0.15);
  renderer->AddActor(actor);
  return actor;
}

// A square floor of half-size `halfSize` centred under `center`, perpendicular
// to axis `up` at coordinate `height`.
void AddFloor(
  vtkRenderer* renderer, const double center[3], double halfSize, double height, int up = 1)
{
  const int side = (up + 2) % 3, depth = (up + 1) % 3;
  double origin[3], point1[3], point2[3];
  for (int i = 0; i < 3; ++i)
  {
    origin[i] = center[i];
  }
  origin[up] = height;
  origin[side] -= halfSize;
  origin[depth] -= halfSize;
  std::copy(origin, origin + 3, point1);
  std::copy(origin, origin + 3, point2);
  point1[side] += 2 * halfSize;
  point2[depth] += 2 * halfSize;
  vtkNew<vtkPlaneSource> floor;
  floor->SetOrigin(origin);
  floor->SetPoint1(point1);
  floor->SetPoint2(point2);
  floor->SetResolution(8, 8);
  AddActor(renderer, floor->GetOutputPort(), 0.82, 0.80, 0.76);
}

void AddDefaultLights(vtkRenderer* renderer)
{
  const double key[3] = { 6, 12, 8 }, focus[3] = { 0, 0, 0 };
  PostFXDemo::AddLights(renderer, key, focus);
}
}

//------------------------------------------------------------------------------
void PostFXDemo::AddLights(
  vtkRenderer* renderer, const double keyPosition[3], const double focalPoint[3])
{
  vtkNew<vtkLight> key;
  key->SetLightTypeToSceneLight();
  key->SetPosition(keyPosition[0], keyPosition[1], keyPosition[2]);
  key->SetFocalPoint(focalPoint[0], focalPoint[1], focalPoint[2]);
  key->SetIntensity(0.9);
  renderer->AddLight(key);
  vtkNew<vtkLight> fill;
  fill->SetLightTypeToHeadlight();
  fill->SetIntensity(0.35);
  renderer->AddLight(fill);
}

//------------------------------------------------------------------------------
double PostFXDemo::BuildDefaultScene(vtkRenderer* renderer)
{
  renderer->SetBackground(0.10, 0.11, 0.14);
  const double origin[3] = { 0, 0, 0 };
  AddFloor(renderer, origin, 8.0, 0.0);

  struct Ball
  {
    double X, Z, Radius, Color[3];
  };
  const Ball balls[] = {
    { -2.6, 1.2, 1.0, { 0.85, 0.30, 0.25 } },
    { -0.9, 2.4, 0.55, { 0.25, 0.55, 0.85 } },
    { 2.5, 1.6, 0.8, { 0.30, 0.75, 0.40 } },
    { 0.9, 2.9, 0.35, { 0.90, 0.80, 0.30 } },
  };
  for (const Ball& ball : balls)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(ball.X, ball.Radius, ball.Z);
    sphere->SetRadius(ball.Radius);
    sphere->SetThetaResolution(64);
    sphere->SetPhiResolution(48);
    AddActor(renderer, sphere->GetOutputPort(), ball.Color[0], ball.Color[1], ball.Color[2]);
  }

  // A box: its inside corner with the floor is the classic AO crease.
  vtkNew<vtkCubeSource> box;
  box->SetBounds(-4.5, -2.0, 0.0, 1.6, -2.8, -1.2);
  AddActor(renderer, box->GetOutputPort(), 0.75, 0.72, 0.68);

  // Isosurface of an analytic field: three metaballs, f = sum r^2 / |x - c|^2 = 1.
  vtkNew<vtkImageData> field;
  const int n = 56;
  field->SetDimensions(n, n, n);
  field->SetOrigin(-2.2, 0.0, -2.6);
  field->SetSpacing(4.4 / (n - 1), 3.0 / (n - 1), 4.4 / (n - 1));
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfTuples(static_cast<vtkIdType>(n) * n * n);
  const double centers[3][4] = { { -0.6, 0.9, -0.6, 0.75 }, { 0.7, 1.3, -0.2, 0.6 },
    { 0.1, 2.0, -0.9, 0.45 } };
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        double p[3];
        const int ijk[3] = { i, j, k };
        field->GetPoint(field->ComputePointId(const_cast<int*>(ijk)), p);
        double f = 0.0;
        for (const auto& c : centers)
        {
          const double d2 = (p[0] - c[0]) * (p[0] - c[0]) + (p[1] - c[1]) * (p[1] - c[1]) +
            (p[2] - c[2]) * (p[2] - c[2]);
          f += c[3] * c[3] / std::max(d2, 1e-9);
        }
        values->SetValue(field->ComputePointId(const_cast<int*>(ijk)), static_cast<float>(f));
      }
    }
  }
  field->GetPointData()->SetScalars(values);
  vtkNew<vtkContourFilter> iso;
  iso->SetInputData(field);
  iso->SetValue(0, 1.0);
  vtkNew<vtkPolyDataNormals> isoNormals;
  isoNormals->SetInputConnection(iso->GetOutputPort());
  vtkActor* blob = AddActor(renderer, isoNormals->GetOutputPort(), 0.70, 0.55, 0.85);
  blob->GetProperty()->SetSpecular(0.4);
  blob->GetProperty()->SetSpecularPower(30);

  // The emissive "lamp": unlit, color above 1, so it survives in the HDR
  // target and the bloom makes it glow.
  vtkNew<vtkSphereSource> lamp;
  lamp->SetCenter(1.4, 0.5, 0.6);
  lamp->SetRadius(0.5);
  lamp->SetThetaResolution(48);
  lamp->SetPhiResolution(32);
  vtkActor* lampActor = AddActor(renderer, lamp->GetOutputPort(), 4.0, 2.6, 1.0);
  lampActor->GetProperty()->LightingOff();

  AddDefaultLights(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.9, 0.3);
  camera->SetPosition(1.5, 6.0, 10.5);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(35);
  renderer->ResetCameraClippingRange();
  return 0.6;
}

//------------------------------------------------------------------------------
double PostFXDemo::BuildMeshScene(vtkRenderer* renderer, vtkPolyData* mesh, int up)
{
  up = std::min(std::max(up, 0), 2);
  const int side = (up + 2) % 3, depth = (up + 1) % 3;
  renderer->SetBackground(0.10, 0.11, 0.14);
  double bounds[6];
  mesh->GetBounds(bounds);
  const double size = PostFXDemo::BoundsSize(bounds);
  double center[3];
  PostFXDemo::BoundsCenter(bounds, center);

  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(mesh);
  normals->SplittingOff();
  AddActor(renderer, normals->GetOutputPort(), 0.85, 0.82, 0.78);
  AddFloor(renderer, center, 1.5 * size, bounds[2 * up], up);
  AddDefaultLights(renderer);

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(center);
  double position[3] = { center[0], center[1], center[2] };
  position[side] += 0.4 * size;
  position[up] += 0.9 * size;
  position[depth] += 1.9 * size;
  camera->SetPosition(position);
  double viewUp[3] = { 0, 0, 0 };
  viewUp[up] = 1;
  camera->SetViewUp(viewUp);
  camera->SetViewAngle(35);
  renderer->ResetCameraClippingRange();
  return 0.06 * size;
}
