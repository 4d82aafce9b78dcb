//VTK::System::Dec
// Crytek-style SSAO as restated in docs/algorithms.md (the seed algorithms) and the
// "simple and practical approach to SSAO" article: 4 base offsets reflected by
// a tiled random vector, at 4 rings (two of them rotated 45 degrees), each
// sample occluding by max(0, N.V - bias) / (1 + scale d), averaged.
in vec2 texCoord;
//VTK::Output::Dec
//PostFX::GBufferRead::Dec
uniform sampler2D gbufferNormal;
uniform sampler2D randomMap;  // 4x4 random unit vectors, repeated over the screen
uniform vec2 randomTiling;    // G-buffer size / random map size
uniform float radius;         // world units
uniform float bias;           // subtracted from N.V (self-occlusion guard)
uniform float scale;          // distance falloff per radius
uniform float intensity;
uniform int frameIndex;       // progressive mode: frames averaged so far (0 otherwise)

const float PI = 3.14159265;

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

void main()
{
  vec2 centerUV = occlusionCenterUV(texCoord);
  vec3 position, normal;
  if (!surfaceAt(centerUV, gbufferNormal, position, normal) || !(radius > 0.0))
  {
    gl_FragData[0] = occlusionOutput(0.0, centerUV);
    return;
  }
  // From frame to frame (progressive mode) the random vector turns by the
  // golden angle sequence (R1), so an average of frames is the seed estimator
  // averaged over rotations, its own randomisation; frame 0 is the seed's.
  float turn = 2.0 * PI * fract(float(frameIndex) * 0.6180339887);
  vec2 randomVector = mat2(cos(turn), sin(turn), -sin(turn), cos(turn)) *
    texture(randomMap, texCoord * randomTiling).xy;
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
  occlusion = intensity * occlusion / 16.0;
  gl_FragData[0] = occlusionOutput(occlusion, centerUV);
}
