// AO method Hemisphere (vtkPostFXAOFS.glsl calls occlusionAt): screen-space
// ray marching of cosine-weighted directions about the normal (Malley's
// method on an R2 low-discrepancy sequence, rotated per pixel), each marched
// to the radius against the depth buffer. A ray is blocked when a step lands
// behind the visible surface by less than the assumed surface thickness (one
// radius); deeper differences are unrelated geometry (the range check). The
// fraction of blocked rays estimates the same quantity as the ray-traced
// reference.
uniform float bias;          // start offset along the normal, in radii
// Sample counts are compile-time (vtkPostFXSSAOPass::ComputeOcclusion): fixed
// trip counts let the compiler unroll the loops.
const int directionCount = POSTFX_DIRECTION_COUNT;
const int stepCount = POSTFX_STEP_COUNT;
uniform vec2 viewportPixels; // the AO target size (noise per target pixel)

float occlusionAt(vec2 outputUV, vec2 centerUV, vec3 position, vec3 normal)
{
  // A tangent frame about the normal.
  vec3 helper = abs(normal.z) < 0.9 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
  vec3 tangent = normalize(cross(helper, normal));
  vec3 bitangent = cross(normal, tangent);

  // Per-pixel rotation of the direction set and step offset, moved along the
  // R3 sequence (Roberts 2018) from frame to frame: frame 0 is the plain
  // per-pixel noise, and a progressive average covers (rotation, offset) evenly.
  vec2 pixel = outputUV * viewportPixels;
  vec3 noise = fract(vec3(gradientNoise(pixel), gradientNoise(pixel.yx + vec2(13.0, 7.0)),
    gradientNoise(pixel + vec2(29.0, 17.0))) +
    float(frameIndex) * R3);
  vec2 rotation = noise.xy;
  float jitter = noise.z;
  vec3 origin = position + normal * (bias * radius);

  float blocked = 0.0;
  for (int k = 0; k < directionCount; ++k)
  {
    // R2 sequence (Roberts 2018), shifted per pixel: even coverage, no tiling.
    vec2 u = fract(R2 * float(k + 1) + rotation);
    float r = sqrt(u.x);
    float phi = 2.0 * PI * u.y;
    vec3 direction = tangent * (r * cos(phi)) + bitangent * (r * sin(phi)) + normal * sqrt(1.0 - u.x);
    for (int i = 0; i < stepCount; ++i)
    {
      float t = radius * (float(i) + jitter) / float(stepCount);
      vec3 point = origin + direction * t;
      vec2 uv = snapToTexel(projectToUV(point));
      if (uv.x < 0.0 || uv.y < 0.0 || uv.x > 1.0 || uv.y > 1.0)
      {
        break;
      }
      float surfaceDepthCode = texture(gbufferDepth, uv).r;
      if (isBackground(surfaceDepthCode))
      {
        continue;
      }
      float behind = -point.z - linearDepth(surfaceDepthCode); // > 0: the point is hidden
      if (behind > 0.0 && behind < radius)
      {
        blocked += 1.0;
        break;
      }
    }
  }
  return blocked / float(directionCount);
}
