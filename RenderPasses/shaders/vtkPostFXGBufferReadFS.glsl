// Reading the PostFX G-buffer. Positions are rebuilt from the 32-bit depth and
// four projection terms (vtkPostFXMath::Projection mirrors these functions), so
// nothing far from the origin is ever stored in 16 bits.
uniform sampler2D gbufferDepth;
uniform vec4 projectionScaleDepth; // P00, P11, P22, P23
uniform vec2 projectionCenter;     // P02, P12 (perspective) or -P03, -P13 (parallel)
uniform int projectionParallel;    // 1 for a parallel camera
uniform vec2 gbufferTexelSize;     // 1 / G-buffer size in pixels

// Distance in front of the camera, in view (= world) units.
float linearDepth(float windowDepth)
{
  float ndcZ = 2.0 * windowDepth - 1.0;
  if (projectionParallel == 1)
  {
    return (projectionScaleDepth.w - ndcZ) / projectionScaleDepth.z;
  }
  return projectionScaleDepth.w / (projectionScaleDepth.z + ndcZ);
}

vec3 viewPosition(vec2 uv, float windowDepth)
{
  float depth = linearDepth(windowDepth);
  vec2 xy = (2.0 * uv - 1.0 + projectionCenter) / projectionScaleDepth.xy;
  return vec3(projectionParallel == 1 ? xy : xy * depth, -depth);
}

// Texture coordinate at which a view-space point is seen (inverse of viewPosition).
vec2 projectToUV(vec3 position)
{
  vec2 ndc = position.xy * projectionScaleDepth.xy;
  ndc = projectionParallel == 1 ? ndc : ndc / max(-position.z, 1e-30);
  return 0.5 * (ndc - projectionCenter) + 0.5;
}

// Half-extent in texture units of a view-space length seen at a given depth.
vec2 projectedLengthUV(float viewLength, float depth)
{
  vec2 halfExtent = 0.5 * viewLength * projectionScaleDepth.xy;
  return projectionParallel == 1 ? halfExtent : halfExtent / depth;
}

// Centre of the texel that a (nearest-filtered) lookup at uv reads: positions
// rebuilt at the snapped coordinate match the depth actually fetched.
vec2 snapToTexel(vec2 uv)
{
  return (floor(uv / gbufferTexelSize) + 0.5) * gbufferTexelSize;
}

// Window depth 1 is the cleared far plane: no surface was drawn there.
bool isBackground(float windowDepth)
{
  return !(windowDepth < 1.0);
}

// The visible surface at uv, in view space: false for the background and where
// no normal is known (normals: the G-buffer's normal target).
bool surfaceAt(vec2 uv, sampler2D normals, out vec3 position, out vec3 normal)
{
  float windowDepth = texture(gbufferDepth, uv).r;
  vec3 storedNormal = texture(normals, uv).xyz;
  if (isBackground(windowDepth) || dot(storedNormal, storedNormal) < 0.25)
  {
    return false;
  }
  position = viewPosition(uv, windowDepth);
  normal = normalize(storedNormal);
  return true;
}

// Interleaved gradient noise (Jimenez 2014): a per-pixel value in [0, 1) that
// does not tile visibly once blurred.
float gradientNoise(vec2 pixel)
{
  return fract(52.9829189 * fract(dot(pixel, vec2(0.06711056, 0.00583715))));
}
