//VTK::System::Dec
// Edge-aware blur of the occlusion buffer over the random map's 4x4 tile, run
// as two 4-tap passes (along x, then along y), so the tile's pattern averages
// out exactly at half the fetches of a 4x4 kernel. A neighbour counts only as
// far as its depth is within half a radius of the centre's: occlusion never
// bleeds across silhouettes. The occlusion targets carry each pixel's depth
// code beside its occlusion (occlusionOutput), so a tap is one fetch.
in vec2 texCoord;
//VTK::Output::Dec
//PostFX::GBufferRead::Dec
uniform sampler2D occlusionMap; // (occlusion, depth code)
uniform float radius;
uniform ivec2 blurAxis; // (1, 0) or (0, 1)
#if POSTFX_BLUR_READS_VOLUME_OCCLUSION
// The volumes' traced occlusion (-1 where none), put in place by the last
// pass, unblurred, as the AO step puts it without the blur.
uniform sampler2D gbufferVolumeOcclusion;
uniform int joinVolumeOcclusion; // 1 in the last pass
uniform float intensity;
#endif

void main()
{
  ivec2 size = textureSize(occlusionMap, 0);
  ivec2 center = ivec2(texCoord * vec2(size));
  vec2 centerValue = texelFetch(occlusionMap, center, 0).rg;
  if (isBackground(centerValue.y))
  {
    gl_FragData[0] = vec4(0.0, centerValue.y, 0.0, 0.0);
    return;
  }
  float centerDepth = linearDepth(centerValue.y);
  float inverseTolerance = 2.0 / radius;

  float sum = 0.0;
  float weightSum = 0.0;
  for (int i = -2; i < 2; ++i)
  {
    vec2 tap = texelFetch(occlusionMap, clamp(center + i * blurAxis, ivec2(0), size - 1), 0).rg;
    // A background tap is 0 (perspective) or 1e30 away (parallel): weight 0
    // either way, as its depth difference exceeds the tolerance.
    float weight = isBackground(tap.y)
      ? 0.0
      : clamp(1.0 - abs(linearDepth(tap.y) - centerDepth) * inverseTolerance, 0.0, 1.0);
    sum += weight * tap.x;
    weightSum += weight;
  }
  float occlusion = weightSum > 0.0 ? sum / weightSum : centerValue.x;
#if POSTFX_BLUR_READS_VOLUME_OCCLUSION
  if (joinVolumeOcclusion == 1)
  {
    float traced = texture(gbufferVolumeOcclusion, occlusionCenterUV(texCoord)).r;
    occlusion = traced >= 0.0 ? intensity * traced : occlusion;
  }
#endif
  gl_FragData[0] = vec4(occlusion, centerValue.y, 0.0, 0.0);
}
