// Reading the PostFX G-buffer. Positions are rebuilt from the stored view depth
// and the projection terms (vtkPostFXMath::Projection mirrors these functions),
// so nothing far from the origin is ever stored in 16 bits.
//
// gbufferDepth is the G-buffer's view-depth target. Its texels hold a "depth
// code": 1/d for perspective cameras, d for parallel ones (d = distance in
// front of the camera), float32 with its full relative precision at any
// near/far ratio; the background is 0 (perspective) or 1e30 (parallel).
uniform sampler2D gbufferDepth;
uniform vec4 projectionScaleDepth; // P00, P11, P22, P23
uniform vec2 projectionCenter;     // P02, P12 (perspective) or -P03, -P13 (parallel)
uniform int projectionParallel;    // 1 for a parallel camera
uniform vec2 gbufferTexelSize;     // 1 / G-buffer size in pixels
uniform int occlusionStride;       // AO steps: 1 at every G-buffer pixel, 2 at half resolution

// Distance in front of the camera, in view (= world) units.
float linearDepth(float depthCode)
{
  return projectionParallel == 1 ? depthCode : 1.0 / depthCode;
}

vec3 viewPosition(vec2 uv, float depthCode)
{
  float depth = linearDepth(depthCode);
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

// The G-buffer texel that holds uv.
ivec2 gbufferTexel(vec2 uv)
{
  return ivec2(uv * vec2(textureSize(gbufferDepth, 0)));
}

// The cleared value: no surface was drawn there (NaN counts as background).
bool isBackground(float depthCode)
{
  return projectionParallel == 1 ? !(depthCode < 1e29) : !(depthCode > 0.0);
}

// The visible surface at uv, in view space: false for the background and where
// no normal is known (normals: the G-buffer's normal target).
bool surfaceAt(vec2 uv, sampler2D normals, out vec3 position, out vec3 normal)
{
  // The texel at uv, unfiltered: uv is a texel centre (occlusionCenterUV), where
  // a filtered lookup would return the same value at a higher price.
  ivec2 texel = gbufferTexel(uv);
  float depthCode = texelFetch(gbufferDepth, texel, 0).r;
  vec3 storedNormal = texelFetch(normals, texel, 0).xyz;
  if (isBackground(depthCode) || dot(storedNormal, storedNormal) < 0.25)
  {
    return false;
  }
  position = viewPosition(uv, depthCode);
  normal = normalize(storedNormal);
  return true;
}

// Interleaved gradient noise (Jimenez 2014): a per-pixel value in [0, 1) that
// does not tile visibly once blurred.
float gradientNoise(vec2 pixel)
{
  return fract(52.9829189 * fract(dot(pixel, vec2(0.06711056, 0.00583715))));
}

// The G-buffer texel centre whose AO the fragment at outputUV computes: its own
// pixel, or at half resolution the lower left of the 2x2 pixels it covers, read
// from the full-resolution G-buffer (no downsampled copy to make). The same
// texel of every 2x2 keeps depth affine on planes, which the methods rely on.
vec2 occlusionCenterUV(vec2 outputUV)
{
  ivec2 size = textureSize(gbufferDepth, 0);
  ivec2 outputSize = (size + occlusionStride - 1) / occlusionStride;
  ivec2 texel = min(ivec2(outputUV * vec2(outputSize)) * occlusionStride, size - 1);
  return (vec2(texel) + 0.5) / vec2(size);
}

// What an AO step writes: the occlusion (clamped, NaN as 0) and the depth code
// of the pixel it belongs to, so the denoise, average and upsample steps after
// it weigh neighbours by depth with the one fetch that gives their occlusion.
vec4 occlusionOutput(float occlusion, vec2 uv)
{
  float depthCode = texelFetch(gbufferDepth, gbufferTexel(uv), 0).r;
  return vec4(isnan(occlusion) ? 0.0 : clamp(occlusion, 0.0, 1.0), depthCode, 0.0, 0.0);
}
