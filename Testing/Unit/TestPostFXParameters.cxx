// Setters clamp to their documented ranges (negative, zero, huge and infinite
// arguments included), ignore NaN with one warning per pass, and PrintSelf
// lists every setting. The AO method table's names round-trip.
#include "PostFXWarningCounter.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXGBufferPass.h"
#include "vtkPostFXPass.h"
#include "vtkPostFXSSAOPass.h"
#include "vtkRenderStepsPass.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

TEST(PostFXParameters, SSAODefaultsAreTheDocumentedOnes)
{
  vtkNew<vtkPostFXSSAOPass> ao;
  EXPECT_EQ(ao->GetMethod(), vtkPostFXSSAOPass::Crytek);
  EXPECT_DOUBLE_EQ(ao->GetRadius(), 0.5);
  EXPECT_DOUBLE_EQ(ao->GetBias(), 0.05);
  EXPECT_DOUBLE_EQ(ao->GetScale(), 1.0);
  EXPECT_DOUBLE_EQ(ao->GetIntensity(), 1.0);
  EXPECT_TRUE(ao->GetBlur());
  EXPECT_EQ(ao->GetOutputMode(), vtkPostFXSSAOPass::Composite);
  EXPECT_EQ(ao->GetQuality(), vtkPostFXSSAOPass::High);
  EXPECT_TRUE(ao->GetReuseUnchangedOcclusion());
  EXPECT_FALSE(ao->GetProgressive());
  EXPECT_FALSE(ao->GetHalfResolution());
  EXPECT_EQ(ao->GetMaximumAccumulatedFrames(), 64);
  EXPECT_EQ(ao->GetVolumeOcclusionRays(), 0);
  EXPECT_EQ(ao->GetVolumeOcclusionSteps(), 8);
  EXPECT_EQ(ao->GetStatistics().AccumulatedFrames, 0);
}

TEST(PostFXParameters, QualityPresetsGrowWithQuality)
{
  vtkNew<vtkPostFXSSAOPass> ao;
  for (int method = 0; method < vtkPostFXSSAOPass::GetNumberOfMethods(); ++method)
  {
    ao->SetMethod(method);
    const bool presets = vtkPostFXSSAOPass::GetMethodUsesQuality(method);
    int previous = 0;
    for (int quality = vtkPostFXSSAOPass::Low; quality <= vtkPostFXSSAOPass::Ultra; ++quality)
    {
      ao->SetQuality(quality);
      int directions = 0, steps = 0;
      ao->GetSampleCounts(directions, steps);
      const char* name = vtkPostFXSSAOPass::GetMethodName(method);
      if (presets)
      {
        EXPECT_GT(directions * steps, previous) << name << " quality " << quality;
      }
      else
      {
        EXPECT_EQ(directions * steps, 16) << name; // the seed's 16 samples whatever the quality
      }
      previous = directions * steps;
    }
  }
}

namespace
{
std::string ChangeCase(std::string text, int (*change)(int))
{
  for (char& c : text)
  {
    c = static_cast<char>(change(static_cast<unsigned char>(c)));
  }
  return text;
}
}

TEST(PostFXParameters, MethodTableNamesRoundTrip)
{
  const int count = vtkPostFXSSAOPass::GetNumberOfMethods();
  vtkNew<vtkPostFXSSAOPass> ao;
  EXPECT_EQ(ao->GetMethodMinValue(), 0); // the clamp covers the table
  EXPECT_EQ(ao->GetMethodMaxValue(), count - 1);
  for (int method = 0; method < count; ++method)
  {
    const char* name = vtkPostFXSSAOPass::GetMethodName(method);
    const char* cli = vtkPostFXSSAOPass::GetMethodCommandLineName(method);
    ASSERT_NE(name, nullptr) << method;
    ASSERT_NE(cli, nullptr) << method;
    for (const std::string& text : { std::string(name), std::string(cli),
           ChangeCase(name, ::toupper), ChangeCase(name, ::tolower), ChangeCase(cli, ::toupper) })
    {
      EXPECT_EQ(vtkPostFXSSAOPass::GetMethodFromName(text.c_str()), method) << text;
    }
    ao->SetMethod(method);
    std::ostringstream text;
    ao->Print(text);
    EXPECT_NE(text.str().find(std::string("Method: ") + name + "\n"), std::string::npos) << name;
  }
}

TEST(PostFXParameters, MethodNamesAreTheDocumentedOnes)
{
  // The class names and postfx-view's --ao names (docs/user-guide.md).
  EXPECT_STREQ(vtkPostFXSSAOPass::GetMethodName(vtkPostFXSSAOPass::Horizon), "Horizon");
  EXPECT_STREQ(vtkPostFXSSAOPass::GetMethodName(vtkPostFXSSAOPass::DepthOnly), "DepthOnly");
  EXPECT_STREQ(vtkPostFXSSAOPass::GetMethodCommandLineName(vtkPostFXSSAOPass::DepthOnly), "depth");
  EXPECT_STREQ(vtkPostFXSSAOPass::GetMethodCommandLineName(vtkPostFXSSAOPass::Crytek), "crytek");
  EXPECT_EQ(vtkPostFXSSAOPass::GetMethodFromName("Depth"), vtkPostFXSSAOPass::DepthOnly);
  EXPECT_EQ(vtkPostFXSSAOPass::GetMethodFromName("hemiSPHERE"), vtkPostFXSSAOPass::Hemisphere);
  EXPECT_FALSE(vtkPostFXSSAOPass::GetMethodUsesQuality(vtkPostFXSSAOPass::Crytek));
  EXPECT_TRUE(vtkPostFXSSAOPass::GetMethodUsesQuality(vtkPostFXSSAOPass::Horizon));
}

TEST(PostFXParameters, UnknownMethodsAreRejected)
{
  for (const char* name : { "", "off", "hbao", "horizon ", "horizo", "horizons", "depth-only" })
  {
    EXPECT_EQ(vtkPostFXSSAOPass::GetMethodFromName(name), -1) << "'" << name << "'";
  }
  EXPECT_EQ(vtkPostFXSSAOPass::GetMethodFromName(nullptr), -1);
  const int count = vtkPostFXSSAOPass::GetNumberOfMethods();
  for (int method :
    { -1, count, count + 1, std::numeric_limits<int>::min(), std::numeric_limits<int>::max() })
  {
    EXPECT_EQ(vtkPostFXSSAOPass::GetMethodName(method), nullptr) << method;
    EXPECT_EQ(vtkPostFXSSAOPass::GetMethodCommandLineName(method), nullptr) << method;
    EXPECT_FALSE(vtkPostFXSSAOPass::GetMethodUsesQuality(method)) << method;
  }
}

TEST(PostFXParameters, CustomSampleCountsReplaceThePresetAndClamp)
{
  vtkNew<vtkPostFXSSAOPass> ao;
  ao->SetMethodToHorizon();
  int presetDirections = 0, presetSteps = 0;
  ao->GetSampleCounts(presetDirections, presetSteps);
  ao->SetCustomSampleCounts(5, 7);
  int directions = 0, steps = 0;
  ao->GetSampleCounts(directions, steps);
  EXPECT_EQ(directions, 5);
  EXPECT_EQ(steps, 7);
  ao->SetCustomSampleCounts(-3, 1000); // one side set: both clamped to [1, 64]
  ao->GetSampleCounts(directions, steps);
  EXPECT_EQ(directions, 1);
  EXPECT_EQ(steps, 64);
  ao->SetMethodToCrytek(); // the seed methods ignore them
  ao->GetSampleCounts(directions, steps);
  EXPECT_EQ(directions * steps, 16);
  ao->SetMethodToHorizon();
  ao->SetCustomSampleCounts(0, 0); // back to the preset
  ao->GetSampleCounts(directions, steps);
  EXPECT_EQ(directions, presetDirections);
  EXPECT_EQ(steps, presetSteps);
}

TEST(PostFXParameters, SSAOSettersClamp)
{
  vtkNew<vtkPostFXSSAOPass> ao;
  ao->SetRadius(-2.0);
  EXPECT_DOUBLE_EQ(ao->GetRadius(), 0.0);
  ao->SetRadius(1e40);
  EXPECT_DOUBLE_EQ(ao->GetRadius(), 1e30);
  ao->SetBias(-1.0);
  EXPECT_DOUBLE_EQ(ao->GetBias(), 0.0);
  ao->SetBias(3.0);
  EXPECT_DOUBLE_EQ(ao->GetBias(), 1.0);
  ao->SetScale(-5.0);
  EXPECT_DOUBLE_EQ(ao->GetScale(), 0.0);
  ao->SetScale(1e9);
  EXPECT_DOUBLE_EQ(ao->GetScale(), 1000.0);
  ao->SetIntensity(-1.0);
  EXPECT_DOUBLE_EQ(ao->GetIntensity(), 0.0);
  ao->SetIntensity(1e3);
  EXPECT_DOUBLE_EQ(ao->GetIntensity(), 100.0);
  ao->SetMethod(7);
  EXPECT_EQ(ao->GetMethod(), vtkPostFXSSAOPass::GetNumberOfMethods() - 1);
  ao->SetQuality(9);
  EXPECT_EQ(ao->GetQuality(), vtkPostFXSSAOPass::Ultra);
  ao->SetQuality(-2);
  EXPECT_EQ(ao->GetQuality(), vtkPostFXSSAOPass::Low);
  ao->SetMethod(-1);
  EXPECT_EQ(ao->GetMethod(), vtkPostFXSSAOPass::Crytek);
  ao->SetOutputMode(9);
  EXPECT_EQ(ao->GetOutputMode(), vtkPostFXSSAOPass::OcclusionOnly);
  ao->SetMaximumAccumulatedFrames(0);
  EXPECT_EQ(ao->GetMaximumAccumulatedFrames(), 1);
  ao->SetMaximumAccumulatedFrames(1 << 20);
  EXPECT_EQ(ao->GetMaximumAccumulatedFrames(), 65536);
  // The volume occlusion's counts: (value set, value kept) for rays, then steps.
  for (const auto& rays : { std::make_pair(-3, 0), std::make_pair(1000, 64) })
  {
    ao->SetVolumeOcclusionRays(rays.first);
    EXPECT_EQ(ao->GetVolumeOcclusionRays(), rays.second) << rays.first << " rays";
  }
  for (const auto& steps : { std::make_pair(0, 1), std::make_pair(1000, 64) })
  {
    ao->SetVolumeOcclusionSteps(steps.first);
    EXPECT_EQ(ao->GetVolumeOcclusionSteps(), steps.second) << steps.first << " steps";
  }
}

TEST(PostFXParameters, BloomLevelsFollowTheRadiusNotTheResolution)
{
  vtkNew<vtkPostFXBloomPass> bloom; // Radius 0.1 of the smaller side
  // Spread 0.1 x 512 = 51.2 pixels -> 2^6 = 64 (log2 51.2 = 5.7 -> 6).
  EXPECT_EQ(bloom->GetNumberOfLevels(512, 512), 6);
  // Each doubling of the resolution adds one level: same spread in the image.
  EXPECT_EQ(bloom->GetNumberOfLevels(1024, 1024), 7);
  EXPECT_EQ(bloom->GetNumberOfLevels(2048, 1024), 7);
  // Tiny windows keep at least one level and never a level below 2 texels.
  EXPECT_EQ(bloom->GetNumberOfLevels(1, 1), 1);
  EXPECT_LE(bloom->GetNumberOfLevels(8, 8), 2);
}

TEST(PostFXParameters, BloomDefaultsAndClamps)
{
  vtkNew<vtkPostFXBloomPass> bloom;
  EXPECT_EQ(bloom->GetMethod(), vtkPostFXBloomPass::MipChain);
  EXPECT_DOUBLE_EQ(bloom->GetStrength(), 1.0);
  EXPECT_DOUBLE_EQ(bloom->GetSeedTapSpacing(), 0.0004);
  EXPECT_DOUBLE_EQ(bloom->GetThreshold(), 1.0);
  EXPECT_DOUBLE_EQ(bloom->GetKnee(), 0.5);
  EXPECT_DOUBLE_EQ(bloom->GetRadius(), 0.1);
  EXPECT_TRUE(bloom->GetUseLuminanceBound());
  EXPECT_EQ(bloom->GetStatistics().FramesDarkByBound, 0);
  // The numeric clamps: BloomNumericSettersClampNegativeZeroHugeAndInfinite.
  bloom->SetMethod(3);
  EXPECT_EQ(bloom->GetMethod(), vtkPostFXBloomPass::MipChain);
  bloom->SetMethod(-3);
  EXPECT_EQ(bloom->GetMethod(), vtkPostFXBloomPass::Seed);
}

TEST(PostFXParameters, PrintSelfListsEverySetting)
{
  vtkNew<vtkPostFXSSAOPass> ao;
  std::ostringstream aoText;
  ao->Print(aoText);
  for (const char* name :
    { "Method", "Quality", "Radius", "Bias", "Scale", "Intensity", "Blur", "OutputMode",
      "ReuseUnchangedOcclusion", "Progressive", "HalfResolution", "MaximumAccumulatedFrames",
      "Statistics", "VolumeOpacityThreshold", "VolumeOcclusionRays", "VolumeOcclusionSteps",
      "GBuffer", "Inputs", "VolumeOcclusionSampling" })
  {
    EXPECT_NE(aoText.str().find(name), std::string::npos) << name;
  }
  vtkNew<vtkPostFXBloomPass> bloom;
  std::ostringstream bloomText;
  bloom->Print(bloomText);
  for (const char* name :
    { "Method", "Strength", "Threshold", "Knee", "Radius", "SeedTapSpacing", "UseLuminanceBound",
      "FuseWithAO", "Statistics", "GBuffer" })
  {
    EXPECT_NE(bloomText.str().find(name), std::string::npos) << name;
  }
}

namespace
{
// One numeric setting of an effect pass, with its documented range.
struct Setting
{
  const char* Name;
  double Min;
  double Max;
  std::function<void(double)> Set;
  std::function<double()> Get;
  std::function<double()> GetMin;
  std::function<double()> GetMax;
};

#define POSTFX_SETTING(pass, name, min, max)                                                       \
  Setting                                                                                          \
  {                                                                                                \
#name, min, max, [pass](double v) { pass->Set##name(v); },                                     \
      [pass] { return pass->Get##name(); }, [pass] { return pass->Get##name##MinValue(); },        \
        [pass] { return pass->Get##name##MaxValue(); }                                             \
  }

std::vector<Setting> SSAOSettings(vtkPostFXSSAOPass* ao)
{
  return { POSTFX_SETTING(ao, Radius, 0.0, 1e30), POSTFX_SETTING(ao, Bias, 0.0, 1.0),
    POSTFX_SETTING(ao, Scale, 0.0, 1000.0), POSTFX_SETTING(ao, Intensity, 0.0, 100.0) };
}

std::vector<Setting> BloomSettings(vtkPostFXBloomPass* bloom)
{
  return { POSTFX_SETTING(bloom, Strength, 0.0, 100.0), POSTFX_SETTING(bloom, Threshold, 0.0, 1e6),
    POSTFX_SETTING(bloom, Knee, 0.0, 1.0), POSTFX_SETTING(bloom, Radius, 0.001, 1.0),
    POSTFX_SETTING(bloom, SeedTapSpacing, 0.0, 0.05) };
}

using PostFXTest::WarningCounter;

const double Inf = std::numeric_limits<double>::infinity();
const double NaN = std::numeric_limits<double>::quiet_NaN();

void ExpectClampsAsDocumented(const std::vector<Setting>& settings)
{
  for (const Setting& s : settings)
  {
    SCOPED_TRACE(s.Name);
    EXPECT_EQ(s.GetMin(), s.Min);
    EXPECT_EQ(s.GetMax(), s.Max);
    const std::pair<double, double> cases[] = { { -Inf, s.Min }, { -1e300, s.Min }, { -1.0, s.Min },
      { -0.0, std::max(s.Min, 0.0) }, { 0.0, std::max(s.Min, 0.0) }, { 1e300, s.Max },
      { Inf, s.Max }, { 0.5 * (s.Min + s.Max), 0.5 * (s.Min + s.Max) } };
    for (const auto& c : cases)
    {
      s.Set(c.first);
      EXPECT_EQ(s.Get(), c.second) << "Set" << s.Name << "(" << c.first << ")";
    }
  }
}

// NaN keeps the value and the MTime; the pass warns once whatever the setter.
void ExpectNaNIgnored(vtkObject* pass, const std::vector<Setting>& settings)
{
  WarningCounter warnings(pass);
  for (const Setting& s : settings)
  {
    SCOPED_TRACE(s.Name);
    const double valid = s.Min + 0.25 * (std::min(s.Max, 1e6) - s.Min);
    s.Set(valid);
    const vtkMTimeType before = pass->GetMTime();
    s.Set(NaN);
    EXPECT_EQ(s.Get(), valid) << "Set" << s.Name << "(NaN) keeps the previous value";
    EXPECT_EQ(pass->GetMTime(), before) << "Set" << s.Name << "(NaN) does not modify the pass";
  }
  EXPECT_EQ(warnings.Count, 1) << "one warning per pass, not one per NaN";
}
}

TEST(PostFXParameters, SSAONumericSettersClampNegativeZeroHugeAndInfinite)
{
  vtkNew<vtkPostFXSSAOPass> ao;
  ExpectClampsAsDocumented(SSAOSettings(ao));
}

TEST(PostFXParameters, BloomNumericSettersClampNegativeZeroHugeAndInfinite)
{
  vtkNew<vtkPostFXBloomPass> bloom;
  ExpectClampsAsDocumented(BloomSettings(bloom));
}

TEST(PostFXParameters, SSAOSettersIgnoreNaNWithOneWarning)
{
  vtkNew<vtkPostFXSSAOPass> ao;
  ExpectNaNIgnored(ao, SSAOSettings(ao));
}

TEST(PostFXParameters, BloomSettersIgnoreNaNWithOneWarning)
{
  vtkNew<vtkPostFXBloomPass> bloom;
  ExpectNaNIgnored(bloom, BloomSettings(bloom));
}

TEST(PostFXParameters, NaNFirstKeepsTheDefault)
{
  vtkNew<vtkPostFXSSAOPass> ao;
  WarningCounter warnings(ao);
  ao->SetRadius(NaN);
  EXPECT_DOUBLE_EQ(ao->GetRadius(), 0.5);
  EXPECT_EQ(warnings.Count, 1);
}

TEST(PostFXParameters, EnumSettersClampTheWholeIntRange)
{
  const int low = std::numeric_limits<int>::min(), high = std::numeric_limits<int>::max();
  vtkNew<vtkPostFXSSAOPass> ao;
  ao->SetMethod(low);
  EXPECT_EQ(ao->GetMethod(), vtkPostFXSSAOPass::Crytek);
  ao->SetMethod(high);
  EXPECT_EQ(ao->GetMethod(), vtkPostFXSSAOPass::GetNumberOfMethods() - 1);
  ao->SetQuality(low);
  EXPECT_EQ(ao->GetQuality(), vtkPostFXSSAOPass::Low);
  ao->SetQuality(high);
  EXPECT_EQ(ao->GetQuality(), vtkPostFXSSAOPass::Ultra);
  ao->SetOutputMode(low);
  EXPECT_EQ(ao->GetOutputMode(), vtkPostFXSSAOPass::Composite);
  ao->SetOutputMode(high);
  EXPECT_EQ(ao->GetOutputMode(), vtkPostFXSSAOPass::OcclusionOnly);
  vtkNew<vtkPostFXBloomPass> bloom;
  bloom->SetMethod(low);
  EXPECT_EQ(bloom->GetMethod(), vtkPostFXBloomPass::Seed);
  bloom->SetMethod(high);
  EXPECT_EQ(bloom->GetMethod(), vtkPostFXBloomPass::MipChain);
}

TEST(PostFXParameters, SwitchesAndPassSetters)
{
  vtkNew<vtkPostFXSSAOPass> ao;
  ao->BlurOff();
  EXPECT_FALSE(ao->GetBlur());
  ao->SetBlur(true);
  EXPECT_TRUE(ao->GetBlur());
  ao->ReuseUnchangedOcclusionOff();
  EXPECT_FALSE(ao->GetReuseUnchangedOcclusion());
  ao->SetDelegatePass(nullptr);
  EXPECT_EQ(ao->GetDelegatePass(), nullptr);

  vtkNew<vtkPostFXGBufferPass> gbuffer;
  const int color = vtkPostFXGBufferPass::Color, normals = vtkPostFXGBufferPass::Normals,
            viewDepth = vtkPostFXGBufferPass::ViewDepth;
  EXPECT_EQ(gbuffer->GetInputs(), color | normals | viewDepth);
  gbuffer->SetInputs(0);
  EXPECT_EQ(gbuffer->GetInputs(), color) << "the color is always captured";
  gbuffer->SetInputs(normals);
  EXPECT_EQ(gbuffer->GetInputs(), color | normals | viewDepth)
    << "normals come with the view depth";
  gbuffer->SetInputs(viewDepth);
  EXPECT_EQ(gbuffer->GetInputs(), color | viewDepth);
  EXPECT_STREQ(vtkPostFXGBufferPass::GetInputsAsString(gbuffer->GetInputs()), "Color | ViewDepth");
  gbuffer->SetInputs(vtkPostFXGBufferPass::VolumeOcclusion);
  EXPECT_STREQ(vtkPostFXGBufferPass::GetInputsAsString(gbuffer->GetInputs()),
    "Color | ViewDepth | VolumeOcclusion")
    << "the volume occlusion comes with the view depth";
  EXPECT_EQ(gbuffer->GetVolumeOcclusionTexture(), nullptr);
  gbuffer->SetVolumeOcclusionSampling(0, 1000, std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(gbuffer->GetVolumeOcclusionRays(), 1);
  EXPECT_EQ(gbuffer->GetVolumeOcclusionSteps(), 64);
  EXPECT_EQ(gbuffer->GetVolumeOcclusionRadius(), 0.0) << "NaN: no occlusion";
  gbuffer->SetVolumeOcclusionSampling(100, -1, 1e40);
  EXPECT_EQ(gbuffer->GetVolumeOcclusionRays(), 64);
  EXPECT_EQ(gbuffer->GetVolumeOcclusionSteps(), 1);
  EXPECT_EQ(gbuffer->GetVolumeOcclusionRadius(), 1e30);
  gbuffer->SetInputs(viewDepth);
  EXPECT_EQ(gbuffer->GetNormalTexture(), nullptr);
  EXPECT_EQ(gbuffer->GetViewDepthTexture(), nullptr) << "nothing is allocated before a Render()";
  vtkNew<vtkRenderStepsPass> steps;
  gbuffer->SetDelegatePass(steps);
  EXPECT_EQ(gbuffer->GetDelegatePass(), steps.Get());
  gbuffer->SetDelegatePass(nullptr);
  EXPECT_EQ(gbuffer->GetDelegatePass(), nullptr);
  EXPECT_EQ(steps->GetReferenceCount(), 1) << "the G-buffer let go of its delegate";

  vtkNew<vtkPostFXPass> postfx;
  postfx->AmbientOcclusionOff();
  postfx->BloomOff();
  EXPECT_FALSE(postfx->GetAmbientOcclusion());
  EXPECT_FALSE(postfx->GetBloom());
  vtkRenderPass* defaultScene = postfx->GetScenePass();
  ASSERT_NE(defaultScene, nullptr);
  EXPECT_TRUE(defaultScene->IsA("vtkRenderStepsPass"));
  postfx->SetScenePass(steps);
  EXPECT_EQ(postfx->GetScenePass(), steps.Get());
  EXPECT_EQ(steps->GetReferenceCount(), 2);
  postfx->SetScenePass(steps); // the same again: no change
  EXPECT_EQ(steps->GetReferenceCount(), 2);
  postfx->SetScenePass(nullptr); // restores a default scene pass
  ASSERT_NE(postfx->GetScenePass(), nullptr);
  EXPECT_TRUE(postfx->GetScenePass()->IsA("vtkRenderStepsPass"));
  EXPECT_EQ(steps->GetReferenceCount(), 1);
  EXPECT_NE(postfx->GetSSAOPass(), nullptr);
  EXPECT_NE(postfx->GetBloomPass(), nullptr);
}
