// Setters clamp to their documented ranges; PrintSelf lists every setting.
#include "vtkNew.h"
#include "vtkPostFXBloomPass.h"
#include "vtkPostFXSSAOPass.h"

#include <gtest/gtest.h>

#include <sstream>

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
  EXPECT_EQ(ao->GetNumberOfAccumulatedFrames(), 0);
}

TEST(PostFXParameters, QualityPresetsGrowWithQuality)
{
  vtkNew<vtkPostFXSSAOPass> ao;
  for (int method : { vtkPostFXSSAOPass::Hemisphere, vtkPostFXSSAOPass::Horizon })
  {
    ao->SetMethod(method);
    int previous = 0;
    for (int quality = vtkPostFXSSAOPass::Low; quality <= vtkPostFXSSAOPass::Ultra; ++quality)
    {
      ao->SetQuality(quality);
      int directions = 0, steps = 0;
      ao->GetSampleCounts(directions, steps);
      EXPECT_GT(directions * steps, previous) << "method " << method << " quality " << quality;
      previous = directions * steps;
    }
  }
  ao->SetMethodToCrytek();
  int directions = 0, steps = 0;
  ao->GetSampleCounts(directions, steps);
  EXPECT_EQ(directions * steps, 16); // the seed's 16 samples whatever the quality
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
  EXPECT_EQ(ao->GetMethod(), vtkPostFXSSAOPass::Horizon);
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
  bloom->SetThreshold(-1.0);
  EXPECT_DOUBLE_EQ(bloom->GetThreshold(), 0.0);
  bloom->SetKnee(2.0);
  EXPECT_DOUBLE_EQ(bloom->GetKnee(), 1.0);
  bloom->SetRadius(0.0);
  EXPECT_DOUBLE_EQ(bloom->GetRadius(), 0.001);
  bloom->SetRadius(5.0);
  EXPECT_DOUBLE_EQ(bloom->GetRadius(), 1.0);
  bloom->SetStrength(-1.0);
  EXPECT_DOUBLE_EQ(bloom->GetStrength(), 0.0);
  bloom->SetStrength(1e6);
  EXPECT_DOUBLE_EQ(bloom->GetStrength(), 100.0);
  bloom->SetSeedTapSpacing(1.0);
  EXPECT_DOUBLE_EQ(bloom->GetSeedTapSpacing(), 0.05);
  bloom->SetSeedTapSpacing(-1.0);
  EXPECT_DOUBLE_EQ(bloom->GetSeedTapSpacing(), 0.0);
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
      "NumberOfAccumulatedFrames", "GBuffer", "CaptureNormals" })
  {
    EXPECT_NE(aoText.str().find(name), std::string::npos) << name;
  }
  vtkNew<vtkPostFXBloomPass> bloom;
  std::ostringstream bloomText;
  bloom->Print(bloomText);
  for (const char* name :
    { "Method", "Strength", "Threshold", "Knee", "Radius", "SeedTapSpacing", "GBuffer" })
  {
    EXPECT_NE(bloomText.str().find(name), std::string::npos) << name;
  }
}
