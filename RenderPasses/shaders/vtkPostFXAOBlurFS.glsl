//VTK::System::Dec
// Edge-aware blur of the occlusion buffer over the random map's 4x4 tile, run
// as two 4-tap passes (along x, then along y), so the tile's pattern averages
// out exactly at half the fetches of a 4x4 kernel. A neighbour counts only if
// its depth is within half a radius of the centre's (and, when normals exist,
// faces the same way): occlusion never bleeds across silhouettes.
in vec2 texCoord;
//VTK::Output::Dec
//PostFX::GBufferRead::Dec
uniform sampler2D occlusionMap;
uniform sampler2D gbufferNormal;
uniform int useNormals;
uniform float radius;
uniform ivec2 blurAxis; // (1, 0) or (0, 1)

void main()
{
  ivec2 size = textureSize(occlusionMap, 0);
  ivec2 center = ivec2(texCoord * vec2(size));
  float centerDepthCode = texelFetch(gbufferDepth, center, 0).r;
  if (isBackground(centerDepthCode))
  {
    gl_FragData[0] = vec4(0.0);
    return;
  }
  float centerDepth = linearDepth(centerDepthCode);
  vec3 centerNormal = texelFetch(gbufferNormal, center, 0).xyz;
  float tolerance = 0.5 * radius;

  float sum = 0.0;
  float weightSum = 0.0;
  for (int i = -2; i < 2; ++i)
  {
    ivec2 texel = clamp(center + i * blurAxis, ivec2(0), size - 1);
    float depthCode = texelFetch(gbufferDepth, texel, 0).r;
    if (isBackground(depthCode))
    {
      continue;
    }
    float weight = clamp(1.0 - abs(linearDepth(depthCode) - centerDepth) / tolerance, 0.0, 1.0);
    if (useNormals == 1)
    {
      // max(0, n.nc)^8 by squaring: surfaces turned away stop contributing.
      float facing = max(dot(centerNormal, texelFetch(gbufferNormal, texel, 0).xyz), 0.0);
      facing *= facing;
      facing *= facing;
      weight *= facing * facing;
    }
    sum += weight * texelFetch(occlusionMap, texel, 0).r;
    weightSum += weight;
  }
  gl_FragData[0] = vec4(weightSum > 0.0 ? sum / weightSum : texelFetch(occlusionMap, center, 0).r);
}
