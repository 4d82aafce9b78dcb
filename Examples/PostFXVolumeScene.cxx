#include "PostFXVolumeScene.h"

#include "PostFXBounds.h"
#include "PostFXDemoScene.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSmartVolumeMapper.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <sstream>
#include <vector>

namespace
{
std::string Lower(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

// A named preset's points, at fractions of the scalar range: (fraction, opacity), (fraction, RGB).
struct TransferFunctionPreset
{
  const char* Name;
  const char* Base; // a preset whose points come first, or nullptr
  std::vector<std::array<double, 2>> Opacity;
  std::vector<std::array<double, 4>> Color;
};

const TransferFunctionPreset* FindPreset(const std::string& name)
{
  static const TransferFunctionPreset presets[] = {
    { "ramp", nullptr, { { 0.1, 0.0 }, { 1.0, 0.8 } },
      { { 0.1, 0.55, 0.45, 0.40 }, { 0.5, 0.85, 0.75, 0.65 }, { 1.0, 1.00, 0.98, 0.94 } } },
    { "skin", nullptr, { { 0.08, 0.0 }, { 0.14, 0.6 }, { 1.0, 0.8 } },
      { { 0.08, 0.80, 0.55, 0.45 }, { 0.3, 0.95, 0.78, 0.66 }, { 1.0, 1.00, 0.95, 0.90 } } },
    // Dense material is left transparent, for a mesh inside it.
    { "soft", nullptr, { { 0.08, 0.0 }, { 0.14, 0.08 }, { 0.28, 0.08 }, { 0.30, 0.0 } },
      { { 0.08, 0.80, 0.55, 0.45 }, { 0.3, 0.95, 0.78, 0.66 } } },
    { "bone", nullptr, { { 0.28, 0.0 }, { 0.34, 0.9 }, { 1.0, 1.0 } },
      { { 0.28, 0.75, 0.62, 0.48 }, { 0.40, 0.95, 0.90, 0.80 }, { 1.0, 1.0, 1.0, 1.0 } } },
    // Bone's surface dimmed, for a bright dense band that blooms.
    { "glow", "bone", {},
      { { 0.34, 0.45, 0.25, 0.12 }, { 0.45, 1.0, 0.55, 0.20 }, { 0.60, 1.0, 1.0, 1.0 } } },
  };
  for (const TransferFunctionPreset& preset : presets)
  {
    if (name == preset.Name)
    {
      return &preset;
    }
  }
  return nullptr;
}

void AddPresetPoints(const TransferFunctionPreset& preset, const double range[2],
  vtkPiecewiseFunction* opacity, vtkColorTransferFunction* color)
{
  if (preset.Base)
  {
    AddPresetPoints(*FindPreset(preset.Base), range, opacity, color);
  }
  const double low = range[0], span = std::max(range[1] - range[0], 1e-30);
  for (const auto& point : preset.Opacity)
  {
    opacity->AddPoint(low + point[0] * span, point[1]);
  }
  for (const auto& point : preset.Color)
  {
    color->AddRGBPoint(low + point[0] * span, point[1], point[2], point[3]);
  }
}
}

//------------------------------------------------------------------------------
const char* PostFXDemo::TransferFunctionPresets()
{
  return "ramp, skin, soft, bone, glow or points:V:O,V:O,...";
}

//------------------------------------------------------------------------------
bool PostFXDemo::ApplyTransferFunction(vtkVolumeProperty* property, const std::string& preset,
  const double range[2], std::string& problem)
{
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkNew<vtkColorTransferFunction> color;
  const std::string name = Lower(preset);
  if (const TransferFunctionPreset* named = FindPreset(name.empty() ? "ramp" : name))
  {
    AddPresetPoints(*named, range, opacity, color);
  }
  else if (name.rfind("points:", 0) == 0)
  {
    std::stringstream list(preset.substr(7));
    std::string item;
    int points = 0;
    while (std::getline(list, item, ','))
    {
      double value = 0.0, alpha = 0.0;
      char colon = 0;
      std::stringstream pair(item);
      if (!(pair >> value >> colon >> alpha) || colon != ':' || !std::isfinite(value) ||
        !(alpha >= 0.0 && alpha <= 1.0))
      {
        problem = "bad transfer-function point '" + item + "' (VALUE:OPACITY, opacity in [0, 1])";
        return false;
      }
      opacity->AddPoint(value, alpha);
      ++points;
    }
    if (points < 2)
    {
      problem = "points: needs at least two VALUE:OPACITY pairs";
      return false;
    }
    color->AddRGBPoint(range[0], 0.8, 0.8, 0.8);
    color->AddRGBPoint(range[1], 1.0, 1.0, 1.0);
  }
  else
  {
    problem = "unknown transfer function '" + preset + "' (" + TransferFunctionPresets() + ")";
    return false;
  }
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  return true;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkVolume> PostFXDemo::MakeVolume(
  vtkImageData* image, const std::string& preset, int blendMode, std::string& problem)
{
  vtkNew<vtkVolume> volume;
  double range[2];
  image->GetScalarRange(range);
  if (!ApplyTransferFunction(volume->GetProperty(), preset, range, problem))
  {
    return nullptr;
  }
  vtkNew<vtkSmartVolumeMapper> mapper;
  mapper->SetInputData(image);
  mapper->SetBlendMode(blendMode);
  mapper->SetRequestedRenderModeToGPU();
  if (Lower(preset) == "glow")
  {
    // Scale the composited color by 1 / window: the brightest band leaves the
    // [0, 1] range in PostFX's float targets, so the bloom picks it up.
    mapper->SetFinalColorWindow(0.35);
    mapper->SetFinalColorLevel(0.175);
  }
  volume->SetMapper(mapper);
  vtkVolumeProperty* property = volume->GetProperty();
  property->SetInterpolationTypeToLinear();
  property->ShadeOn();
  property->SetAmbient(0.25);
  property->SetDiffuse(0.75);
  property->SetSpecular(0.15);
  // Opacity per unit length of the smallest voxel side: the same look at any
  // sample distance and any data unit.
  double spacing[3];
  image->GetSpacing(spacing);
  property->SetScalarOpacityUnitDistance(
    std::min({ std::fabs(spacing[0]), std::fabs(spacing[1]), std::fabs(spacing[2]) }));
  return volume.Get();
}

//------------------------------------------------------------------------------
double PostFXDemo::BuildVolumeScene(
  vtkRenderer* renderer, vtkVolume* volume, vtkPolyData* mesh, int up, int upSign)
{
  up = std::min(std::max(up, 0), 2);
  upSign = upSign < 0 ? -1 : 1;
  renderer->SetBackground(0.10, 0.11, 0.14);
  renderer->AddVolume(volume);
  if (mesh)
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(mesh);
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.95, 0.88, 0.70);
    renderer->AddActor(actor);
  }
  double bounds[6];
  volume->GetBounds(bounds);
  const double size = PostFXDemo::BoundsSize(bounds);
  double center[3];
  PostFXDemo::BoundsCenter(bounds, center);

  // From the front (-y, or -x when y is up), a little to the side and above.
  const int depth = up == 1 ? 0 : 1;
  const int side = 3 - up - depth;
  double toCamera[3] = { 0, 0, 0 };
  toCamera[depth] = -1.9;
  toCamera[side] = 0.7;
  toCamera[up] = 0.6 * upSign;
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(center);
  camera->SetPosition(
    center[0] + size * toCamera[0], center[1] + size * toCamera[1], center[2] + size * toCamera[2]);
  double viewUp[3] = { 0, 0, 0 };
  viewUp[up] = upSign;
  camera->SetViewUp(viewUp);
  camera->SetViewAngle(35);
  const double key[3] = { center[0] + size * (toCamera[0] + 0.6), center[1] + size * toCamera[1],
    center[2] + size * (toCamera[2] + 1.2) };
  PostFXDemo::AddLights(renderer, key, center);
  renderer->ResetCameraClippingRange();
  return 0.08 * size;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> PostFXDemo::Isosurface(vtkImageData* image, double value)
{
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->SetValue(0, value);
  contour->ComputeNormalsOn();
  contour->Update();
  return contour->GetOutput();
}
