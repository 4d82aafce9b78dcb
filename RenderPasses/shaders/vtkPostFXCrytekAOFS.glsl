// AO method Crytek (vtkPostFXAOFS.glsl calls occlusionAt): the seed as restated
// in docs/algorithms.md and the "simple and practical approach to SSAO"
// article: 4 base offsets reflected by a tiled random vector, at 4 rings (two
// of them rotated 45 degrees), each sample occluding by
// max(0, N.V - bias) / (1 + scale d), averaged.
//PostFX::AORandomMap::Dec
uniform float bias;  // subtracted from N.V (self-occlusion guard)
uniform float scale; // distance falloff per radius

float occlusionBy(vec2 uv, vec3 position, vec3 normal)
{
  uv = snapToTexel(uv);
  float depthCode = texture(gbufferDepth, uv).r;
  if (isBackground(depthCode))
  {
    return 0.0;
  }
  vec3 toSample = viewPosition(uv, depthCode) - position;
  float distance = length(toSample);
  if (!(distance > 0.0))
  {
    return 0.0;
  }
  // d in units of the radius keeps the falloff independent of scene units.
  float d = distance / radius;
  return max(0.0, dot(normal, toSample / distance) - bias) / (1.0 + scale * d);
}

float occlusionAt(vec2 outputUV, vec2 centerUV, vec3 position, vec3 normal)
{
  vec2 randomVector = randomVectorAt(outputUV);
  vec2 sampleRadius = projectedLengthUV(radius, -position.z);

  const vec2 baseOffsets[4] = vec2[4](vec2(1.0, 0.0), vec2(-1.0, 0.0), vec2(0.0, 1.0), vec2(0.0, -1.0));
  const float c45 = 0.70710678;
  float occlusion = 0.0;
  for (int i = 0; i < 4; ++i)
  {
    vec2 ring = reflect(baseOffsets[i], randomVector);
    vec2 rotated = vec2(ring.x * c45 - ring.y * c45, ring.x * c45 + ring.y * c45);
    occlusion += occlusionBy(centerUV + ring * sampleRadius * 0.25, position, normal);
    occlusion += occlusionBy(centerUV + rotated * sampleRadius * 0.5, position, normal);
    occlusion += occlusionBy(centerUV + ring * sampleRadius * 0.75, position, normal);
    occlusion += occlusionBy(centerUV + rotated * sampleRadius, position, normal);
  }
  return occlusion / 16.0;
}
