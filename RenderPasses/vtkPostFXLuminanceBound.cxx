#include "vtkPostFXLuminanceBound.h"

#include "vtkActor.h"
#include "vtkActor2D.h"
#include "vtkCameraPass.h"
#include "vtkCollectionIterator.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMapper.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkProperty2D.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderer.h"
#include "vtkShaderProperty.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkTexture.h"
#include "vtkVersionMacros.h"

// Per-block attributes live in vtkCompositePolyDataMapper2 up to VTK 9.4 (removed
// in 9.5) and in vtkCompositePolyDataMapper from 9.3 on: 9.3 and 9.4 have both.
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
#include "vtkCompositePolyDataMapper.h"
#define POSTFX_HAS_COMPOSITE_MAPPER 1
#endif
#if VTK_VERSION_NUMBER < VTK_VERSION_CHECK(9, 5, 0)
#include "vtkCompositePolyDataMapper2.h"
#define POSTFX_HAS_COMPOSITE_MAPPER2 1
#endif

#include <algorithm>
#include <cstring>
#include <limits>

namespace
{
const double Unbounded = std::numeric_limits<double>::infinity();

double MaxComponent(const double rgb[3])
{
  return std::max({ rgb[0], rgb[1], rgb[2] });
}

// L of the class comment: what the lights can multiply a diffuse or specular
// color by, or Unbounded.
double LightFactor(vtkRenderer* renderer)
{
  vtkLightCollection* lights = renderer->GetLights();
  if (!lights || lights->GetNumberOfItems() == 0)
  {
    return 1.0; // VTK creates a headlight of intensity 1 at render time
  }
  double sum = 0.0;
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (!light->GetSwitch())
    {
      continue;
    }
    double attenuation = 1.0;
    if (light->GetPositional())
    {
      // VTK divides by a0 + a1 d + a2 d^2: at most 1 / a0 when none is negative.
      const double* a = light->GetAttenuationValues();
      if (a[0] <= 0.0 || a[1] < 0.0 || a[2] < 0.0)
      {
        return Unbounded;
      }
      attenuation = 1.0 / a[0];
    }
    const double color = std::max({ MaxComponent(light->GetDiffuseColor()),
      MaxComponent(light->GetSpecularColor()), MaxComponent(light->GetAmbientColor()) });
    sum += std::max(light->GetIntensity(), 0.0) * std::max(color, 0.0) * attenuation;
  }
  return sum;
}

// Whether every texture that colors the actor holds 8-bit values (at most 1).
bool TexturesAtMostOne(vtkActor* actor)
{
  auto eightBit = [](vtkTexture* texture) {
    vtkImageData* image = texture->GetInput();
    vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
    return scalars && scalars->GetDataType() == VTK_UNSIGNED_CHAR;
  };
  if (actor->GetTexture() && !eightBit(actor->GetTexture()))
  {
    return false;
  }
  for (const auto& named : actor->GetProperty()->GetAllTextures())
  {
    if (named.second && !eightBit(named.second))
    {
      return false;
    }
  }
  return true;
}

// The Phong bound of one property (the class comment's formula).
double PropertyBound(vtkProperty* p, bool colorMayBeOne, double lights)
{
  if (p->GetInterpolation() == VTK_PBR)
  {
    return Unbounded;
  }
  double color = vtkPostFXLuminanceBound::Luminance(p->GetDiffuseColor());
  if (p->GetEdgeVisibility())
  {
    color = std::max(color, vtkPostFXLuminanceBound::Luminance(p->GetEdgeColor()));
  }
  if (p->GetVertexVisibility())
  {
    color = std::max(color, vtkPostFXLuminanceBound::Luminance(p->GetVertexColor()));
  }
  color = std::max(color, vtkPostFXLuminanceBound::Luminance(p->GetSelectionColor()));
  if (colorMayBeOne)
  {
    color = std::max(color, 1.0);
  }
  // Scalar and texture colors replace the ambient color as well as the diffuse one.
  const double ambientColor = std::max(vtkPostFXLuminanceBound::Luminance(p->GetAmbientColor()),
    colorMayBeOne ? color : 0.0);
  const double ambient = std::max(p->GetAmbient(), 0.0) * std::max(ambientColor, 0.0);
  const double diffuse = std::max(p->GetDiffuse(), 0.0) * std::max(color, 0.0);
  if (!p->GetLighting())
  {
    return ambient + diffuse; // VTK's unlit color
  }
  const double specular = std::max(p->GetSpecular(), 0.0) *
    std::max(vtkPostFXLuminanceBound::Luminance(p->GetSpecularColor()), 0.0);
  return ambient + (diffuse + specular) * lights;
}

bool IsOneOf(vtkObject* object, std::initializer_list<const char*> classNames)
{
  for (const char* name : classNames)
  {
    if (std::strcmp(object->GetClassName(), name) == 0)
    {
      return true;
    }
  }
  return false;
}

// A composite mapper with per-block attributes (colors, opacities) the bound cannot see.
bool HasBlockAttributes(vtkMapper* mapper)
{
#ifdef POSTFX_HAS_COMPOSITE_MAPPER
  if (auto* composite = vtkCompositePolyDataMapper::SafeDownCast(mapper))
  {
    return composite->GetCompositeDataDisplayAttributes() != nullptr;
  }
#endif
#ifdef POSTFX_HAS_COMPOSITE_MAPPER2
  if (auto* composite = vtkCompositePolyDataMapper2::SafeDownCast(mapper))
  {
    return composite->GetCompositeDataDisplayAttributes() != nullptr;
  }
#endif
  return false;
}

double ActorBound(vtkActor* actor, double lights)
{
  // VTK's own actors only: subclasses such as axes actors draw parts of their own.
  if (!IsOneOf(actor,
        { "vtkActor", "vtkOpenGLActor", "vtkFollower", "vtkOpenGLFollower", "vtkLODActor",
          "vtkQuadricLODActor" }))
  {
    return Unbounded;
  }
  vtkShaderProperty* shaders = actor->GetShaderProperty();
  if (shaders->HasVertexShaderCode() || shaders->HasFragmentShaderCode() ||
    shaders->HasGeometryShaderCode() || shaders->GetNumberOfShaderReplacements() > 0)
  {
    return Unbounded;
  }
  vtkMapper* mapper = actor->GetMapper();
  if (!mapper || HasBlockAttributes(mapper))
  {
    return Unbounded;
  }
  const bool textured = actor->GetTexture() || actor->GetProperty()->GetNumberOfTextures() > 0;
  if (textured && !TexturesAtMostOne(actor))
  {
    return Unbounded;
  }
  // Mapped scalars are 8-bit colors (at most 1), as are 8-bit textures.
  const bool colorMayBeOne = mapper->GetScalarVisibility() || textured;
  double bound = PropertyBound(actor->GetProperty(), colorMayBeOne, lights);
  if (vtkProperty* back = actor->GetBackfaceProperty())
  {
    bound = std::max(bound, PropertyBound(back, colorMayBeOne, lights));
  }
  return bound;
}

double Actor2DBound(vtkActor2D* actor)
{
  // Both draw 8-bit content (mapped scalars, rendered text) tinted by their color.
  double bound = std::max(1.0, vtkPostFXLuminanceBound::Luminance(actor->GetProperty()->GetColor()));
  if (auto* text = vtkTextActor::SafeDownCast(actor))
  {
    bound = std::max(bound, vtkPostFXLuminanceBound::Luminance(text->GetTextProperty()->GetColor()));
  }
  return bound;
}
}

//------------------------------------------------------------------------------
double vtkPostFXLuminanceBound::Luminance(const double rgb[3])
{
  // Negative components count as 0, as the bloom shaders clamp them: a color
  // such as (3, -1, 0) must not lower the bound of its red light.
  return 0.2126 * std::max(rgb[0], 0.0) + 0.7152 * std::max(rgb[1], 0.0) +
    0.0722 * std::max(rgb[2], 0.0);
}

//------------------------------------------------------------------------------
double vtkPostFXLuminanceBound::Compute(vtkRenderer* renderer, vtkProp** props, int count)
{
  if (!renderer || renderer->GetTexturedBackground() || renderer->GetUseImageBasedLighting())
  {
    return Unbounded;
  }
  double bound = Luminance(renderer->GetBackground());
  if (renderer->GetGradientBackground())
  {
    bound = std::max(bound, Luminance(renderer->GetBackground2()));
  }
  const double lights = LightFactor(renderer);
  if (!(lights < Unbounded))
  {
    return Unbounded;
  }
  // A scene ambient above 1 could only brighten the ambient terms; scaling the
  // whole actor term by it is looser but still a bound.
  const double sceneAmbient = std::max(1.0, MaxComponent(renderer->GetAmbient()));
  for (int i = 0; i < count && bound < Unbounded; ++i)
  {
    vtkProp* prop = props[i];
    if (!prop || !prop->GetVisibility())
    {
      continue;
    }
    if (auto* actor = vtkActor::SafeDownCast(prop))
    {
      bound = std::max(bound, sceneAmbient * ActorBound(actor, lights));
    }
    else if (IsOneOf(prop, { "vtkActor2D", "vtkOpenGLActor2D", "vtkTextActor", "vtkOpenGLTextActor" }))
    {
      bound = std::max(bound, Actor2DBound(static_cast<vtkActor2D*>(prop)));
    }
    else
    {
      return Unbounded; // volumes, images, assemblies, props of other kinds
    }
  }
  return bound;
}

//------------------------------------------------------------------------------
bool vtkPostFXLuminanceBound::DrawsOnlyProps(vtkRenderPass* pass)
{
  if (auto* camera = vtkCameraPass::SafeDownCast(pass))
  {
    return DrawsOnlyProps(camera->GetDelegatePass());
  }
  auto* steps = vtkRenderStepsPass::SafeDownCast(pass);
  if (!steps || steps->GetPostProcessPass())
  {
    return false;
  }
  // VTK's own steps (each may also be absent).
  auto standard = [](vtkRenderPass* step, std::initializer_list<const char*> classNames) {
    return !step || IsOneOf(step, classNames);
  };
  if (!standard(steps->GetCameraPass(), { "vtkCameraPass" }) ||
    !standard(steps->GetLightsPass(), { "vtkLightsPass" }) ||
    !standard(steps->GetOpaquePass(), { "vtkOpaquePass" }) ||
    !standard(steps->GetTranslucentPass(),
      { "vtkTranslucentPass", "vtkOrderIndependentTranslucentPass", "vtkDualDepthPeelingPass",
        "vtkDepthPeelingPass" }) ||
    !standard(steps->GetVolumetricPass(), { "vtkVolumetricPass" }) ||
    !standard(steps->GetOverlayPass(), { "vtkOverlayPass" }))
  {
    return false;
  }
  return true;
}
