// vtkPostFXLuminanceBound without a GL context: the Phong bound's arithmetic,
// the cases it must refuse (infinity), and which delegates it trusts.
// (Against the GPU's pixels: Testing/Cxx/TestBloomLuminanceBound.)
#include "vtkPostFXLuminanceBound.h"

#include "vtkActor.h"
#include "vtkActor2D.h"
#include "vtkAssembly.h"
#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkVersionMacros.h"
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
#include "vtkCompositePolyDataMapper.h"
#endif
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkOpenGLShaderProperty.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkProperty.h"
#include "vtkProperty2D.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderer.h"
#include "vtkSequencePass.h"
#include "vtkShader.h"
#include "vtkTexture.h"
#include "vtkVolume.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{
double Bound(vtkRenderer* renderer, const std::vector<vtkProp*>& props)
{
  return vtkPostFXLuminanceBound::Compute(
    renderer, const_cast<vtkProp**>(props.data()), static_cast<int>(props.size()));
}

vtkSmartPointer<vtkActor> MakeActor(double r, double g, double b)
{
  auto actor = vtkSmartPointer<vtkActor>::New();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->ScalarVisibilityOff();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->SetAmbient(0.1);
  actor->GetProperty()->SetDiffuse(0.8);
  actor->GetProperty()->SetSpecular(0.5);
  actor->GetProperty()->SetSpecularColor(1.0, 1.0, 1.0);
  return actor;
}
}

TEST(PostFXLuminanceBound, PhongTermsTimesTheLights)
{
  vtkNew<vtkRenderer> renderer; // black background
  vtkNew<vtkLight> key;
  key->SetIntensity(2.0);
  key->SetColor(1.0, 0.5, 0.5); // its largest component counts: 1
  renderer->AddLight(key);
  vtkNew<vtkLight> off;
  off->SetIntensity(100.0);
  off->SwitchOff();
  renderer->AddLight(off);
  vtkSmartPointer<vtkActor> actor = MakeActor(0.5, 0.5, 0.5);
  // ambient 0.1 * 0.5 + (diffuse 0.8 * 0.5 + specular 0.5 * 1) * 2
  EXPECT_NEAR(Bound(renderer, { actor }), 0.05 + (0.4 + 0.5) * 2.0, 1e-12);

  actor->GetProperty()->LightingOff(); // VTK's unlit color: ambient + diffuse
  EXPECT_NEAR(Bound(renderer, { actor }), 0.05 + 0.4, 1e-12);

  actor->GetProperty()->LightingOn();
  actor->GetMapper()->ScalarVisibilityOn(); // mapped colors reach 1
  EXPECT_NEAR(Bound(renderer, { actor }), 0.1 + (0.8 + 0.5) * 2.0, 1e-12);

  // A negative component does not lower the bound of the others (the shaders
  // clamp it): unlit (2, -1, 0) is red light of luminance 0.2126 x 2.
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetColor(2.0, -1.0, 0.0);
  actor->GetMapper()->ScalarVisibilityOff();
  EXPECT_NEAR(Bound(renderer, { actor }), (0.1 + 0.8) * 0.2126 * 2.0, 1e-12);

  actor->SetVisibility(false);
  EXPECT_DOUBLE_EQ(Bound(renderer, { actor }), 0.0);
}

TEST(PostFXLuminanceBound, BackgroundAndTwoDimensionalActors)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(2.0, 2.0, 2.0);
  EXPECT_NEAR(Bound(renderer, {}), 2.0, 1e-12);
  renderer->SetBackground(0.1, 0.1, 0.1);
  renderer->GradientBackgroundOn();
  renderer->SetBackground2(3.0, 3.0, 3.0);
  EXPECT_NEAR(Bound(renderer, {}), 3.0, 1e-12);
  renderer->GradientBackgroundOff();
  vtkNew<vtkActor2D> overlay; // 8-bit content: at most 1
  EXPECT_NEAR(Bound(renderer, { overlay }), 1.0, 1e-12);
  overlay->GetProperty()->SetColor(4.0, 4.0, 4.0);
  EXPECT_NEAR(Bound(renderer, { overlay }), 4.0, 1e-12);
}

TEST(PostFXLuminanceBound, NoClaimWhereTheModelDoesNotApply)
{
  vtkNew<vtkRenderer> renderer;
  auto unbounded = [&renderer](vtkProp* prop) { return std::isinf(Bound(renderer, { prop })); };
  EXPECT_FALSE(unbounded(MakeActor(0.5, 0.5, 0.5)));

  vtkSmartPointer<vtkActor> pbr = MakeActor(0.5, 0.5, 0.5);
  pbr->GetProperty()->SetInterpolationToPBR();
  EXPECT_TRUE(unbounded(pbr));

  vtkSmartPointer<vtkActor> custom = MakeActor(0.5, 0.5, 0.5);
  vtkOpenGLShaderProperty::SafeDownCast(custom->GetShaderProperty())
    ->AddFragmentShaderReplacement("//VTK::Light::Impl", false, "gl_FragData[0] *= 10.0;", false);
  EXPECT_TRUE(unbounded(custom));

  vtkSmartPointer<vtkActor> floatTexture = MakeActor(0.5, 0.5, 0.5);
  vtkNew<vtkImageData> image;
  image->SetDimensions(2, 2, 1);
  vtkNew<vtkFloatArray> texels;
  texels->SetNumberOfComponents(3);
  texels->SetNumberOfTuples(4);
  texels->Fill(5.0);
  image->GetPointData()->SetScalars(texels);
  vtkNew<vtkTexture> texture;
  texture->SetInputData(image);
  floatTexture->SetTexture(texture);
  EXPECT_TRUE(unbounded(floatTexture));

  vtkSmartPointer<vtkActor> blocks = MakeActor(0.5, 0.5, 0.5);
  vtkNew<vtkCompositePolyDataMapper2> composite;
  vtkNew<vtkCompositeDataDisplayAttributes> attributes;
  composite->SetCompositeDataDisplayAttributes(attributes);
  blocks->SetMapper(composite);
  EXPECT_TRUE(unbounded(blocks));
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
  // From 9.3 on the per-block attributes can sit on vtkCompositePolyDataMapper too.
  vtkSmartPointer<vtkActor> coreBlocks = MakeActor(0.5, 0.5, 0.5);
  vtkNew<vtkCompositePolyDataMapper> coreComposite;
  coreComposite->SetCompositeDataDisplayAttributes(attributes);
  coreBlocks->SetMapper(coreComposite);
  EXPECT_TRUE(unbounded(coreBlocks));
#endif

  vtkNew<vtkVolume> volume;
  EXPECT_TRUE(unbounded(volume));
  vtkNew<vtkAssembly> assembly;
  EXPECT_TRUE(unbounded(assembly));

  // A positional light whose attenuation can exceed 1 near it.
  vtkNew<vtkLight> lamp;
  lamp->PositionalOn();
  lamp->SetAttenuationValues(0.0, 1.0, 0.0);
  renderer->AddLight(lamp);
  EXPECT_TRUE(unbounded(MakeActor(0.5, 0.5, 0.5)));
  lamp->SetAttenuationValues(0.5, 1.0, 0.0); // at most 1 / 0.5
  EXPECT_FALSE(unbounded(MakeActor(0.5, 0.5, 0.5)));

  renderer->TexturedBackgroundOn();
  EXPECT_TRUE(std::isinf(Bound(renderer, {})));
}

TEST(PostFXLuminanceBound, TrustsOnlyDelegatesThatDrawTheProps)
{
  vtkNew<vtkRenderStepsPass> steps;
  EXPECT_TRUE(vtkPostFXLuminanceBound::DrawsOnlyProps(steps));
  vtkNew<vtkPostFXSSAOPass> ao; // an image pass: vtkPostFXPass knows its AO only darkens
  ao->SetDelegatePass(steps);
  EXPECT_FALSE(vtkPostFXLuminanceBound::DrawsOnlyProps(ao));
  vtkNew<vtkSequencePass> sequence; // could draw anything
  EXPECT_FALSE(vtkPostFXLuminanceBound::DrawsOnlyProps(sequence));
  steps->SetOverlayPass(sequence); // a step of its own
  EXPECT_FALSE(vtkPostFXLuminanceBound::DrawsOnlyProps(steps));
  EXPECT_FALSE(vtkPostFXLuminanceBound::DrawsOnlyProps(nullptr));
}
