// Reading half-resolution AO at full resolution (needs //PostFX::GBufferRead::Dec
// before it): the four nearest half-resolution texels, bilinearly weighted, each
// also by how close its depth is to this pixel's (within half a radius, as the
// blur), so occlusion never crosses a silhouette; one filtered fetch where the
// four lie on this pixel's plane. Where no neighbour matches (a
// thin feature lost at half resolution), the one of nearest depth is taken.
// Half-resolution texel i holds full-resolution texel 2i (occlusionCenterUV)
// and its depth code beside the occlusion (occlusionOutput).
uniform sampler2D lowOcclusion; // (occlusion, depth code) at half resolution
uniform float upsampleRadius;   // the AO radius: half of it is the depth tolerance

float upsampledOcclusion(vec2 uv)
{
  ivec2 fullSize = textureSize(gbufferDepth, 0);
  vec2 pixel = uv * vec2(fullSize);
  float depthCode = texelFetch(gbufferDepth, ivec2(pixel), 0).r;
  if (isBackground(depthCode))
  {
    return 0.0;
  }
  float depth = linearDepth(depthCode);
  float inverseTolerance = 2.0 / upsampleRadius;

  // Position among the half-resolution texels, whose centres sit at
  // full-resolution pixel centres 2i + 0.5.
  ivec2 lowSize = textureSize(lowOcclusion, 0);
  vec2 q = (pixel - 0.5) / float(occlusionStride);

  // Fast path, most pixels: one filtered fetch at the same bilinear weights
  // averages the depth codes too. On a plane the codes are affine, so the
  // average equals this pixel's code; where it does (to 1e-4), no neighbour
  // lies across a silhouette and the filtered occlusion is the answer.
  vec2 filtered = texture(lowOcclusion, (q + 0.5) / vec2(lowSize)).rg;
  if (abs(filtered.y - depthCode) <= 1e-4 * abs(depthCode))
  {
    return filtered.x;
  }
  ivec2 base = ivec2(floor(q));
  vec2 f = q - vec2(base);
  float sum = 0.0;
  float weightSum = 0.0;
  float closest = 1e30;
  float closestOcclusion = 0.0;
  for (int i = 0; i < 4; ++i)
  {
    ivec2 corner = ivec2(i % 2, i / 2);
    vec2 low = texelFetch(lowOcclusion, clamp(base + corner, ivec2(0), lowSize - 1), 0).rg;
    if (isBackground(low.y))
    {
      continue;
    }
    float difference = abs(linearDepth(low.y) - depth);
    if (difference < closest)
    {
      closest = difference;
      closestOcclusion = low.x;
    }
    vec2 bilinear = mix(vec2(1.0) - f, f, vec2(corner));
    float weight = bilinear.x * bilinear.y * clamp(1.0 - difference * inverseTolerance, 0.0, 1.0);
    sum += weight * low.x;
    weightSum += weight;
  }
  return weightSum > 1e-3 ? sum / weightSum : closestOcclusion;
}
