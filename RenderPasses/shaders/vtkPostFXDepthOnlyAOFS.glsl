// AO method DepthOnly (vtkPostFXAOFS.glsl calls occlusionAt): the seed's
// "other track", occlusion from depth differences alone, sampled on a square
// of neighbours (randomised by the same tiled random map). A neighbour
// occludes when it lies in front of the fragment's tangent plane, which is
// estimated from the depth buffer itself, so no normal is read. Measuring
// against the tangent plane (rather than the fragment's own depth) keeps
// slanted planes free of self-occlusion and lets creases seen face-on darken.
//PostFX::AORandomMap::Dec
uniform float bias;  // minimum height above the tangent plane, per radius
uniform float scale; // distance falloff per radius

// A depth that is affine in screen space on any plane: 1/z in perspective, z in parallel.
float planeDepth(float depth)
{
  return projectionParallel == 1 ? depth : 1.0 / depth;
}

float depthAt(vec2 uv, out bool background)
{
  float depthCode = texture(gbufferDepth, uv).r;
  background = isBackground(depthCode);
  return linearDepth(depthCode);
}

// Screen-space gradient of planeDepth, from the smaller one-sided difference
// per axis so that the estimate does not straddle a silhouette.
vec2 planeDepthGradient(vec2 centerUV, float center)
{
  bool bg;
  vec2 dx = vec2(gbufferTexelSize.x, 0.0);
  vec2 dy = vec2(0.0, gbufferTexelSize.y);
  float right = planeDepth(depthAt(centerUV + dx, bg)) - center;
  if (bg) right = 1e30;
  float left = center - planeDepth(depthAt(centerUV - dx, bg));
  if (bg) left = 1e30;
  float up = planeDepth(depthAt(centerUV + dy, bg)) - center;
  if (bg) up = 1e30;
  float down = center - planeDepth(depthAt(centerUV - dy, bg));
  if (bg) down = 1e30;
  vec2 gradient = vec2(abs(right) < abs(left) ? right : left, abs(up) < abs(down) ? up : down);
  // Both neighbours missing: treat as facing the camera.
  return vec2(abs(gradient.x) < 1e29 ? gradient.x : 0.0, abs(gradient.y) < 1e29 ? gradient.y : 0.0)
    / gbufferTexelSize;
}

float occlusionAt(vec2 outputUV, vec2 centerUV, vec3 position, vec3 normal)
{
  float depth = -position.z;
  float center = planeDepth(depth);
  vec2 gradient = planeDepthGradient(centerUV, center);
  vec2 randomVector = randomVectorAt(outputUV);
  vec2 sampleRadius = projectedLengthUV(radius, depth);

  const vec2 square[8] = vec2[8](vec2(1.0, 0.0), vec2(1.0, 1.0), vec2(0.0, 1.0), vec2(-1.0, 1.0),
    vec2(-1.0, 0.0), vec2(-1.0, -1.0), vec2(0.0, -1.0), vec2(1.0, -1.0));
  float occlusion = 0.0;
  for (int ring = 1; ring <= 2; ++ring)
  {
    for (int i = 0; i < 8; ++i)
    {
      vec2 offset = snapToTexel(centerUV + reflect(square[i], randomVector) * sampleRadius *
                      (0.5 * float(ring))) - centerUV;
      bool sampleBackground;
      float sampleDepth = depthAt(centerUV + offset, sampleBackground);
      if (sampleBackground)
      {
        continue;
      }
      float expected = center + dot(gradient, offset);
      // Depth of the tangent plane at the sample, back in view units.
      float planeAtSample = projectionParallel == 1 ? expected : 1.0 / max(expected, 1e-30);
      float height = (planeAtSample - sampleDepth) / radius; // > 0: in front of the plane
      // Occluders beyond two radii are unrelated geometry (range check).
      float inRange = clamp(3.0 - height, 0.0, 1.0);
      occlusion += height > bias ? inRange / (1.0 + scale * height) : 0.0;
    }
  }
  return occlusion / 16.0;
}
