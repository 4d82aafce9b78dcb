// AO method Horizon (vtkPostFXAOFS.glsl calls occlusionAt): horizon-based
// ambient occlusion, GTAO-style (Jimenez et al. 2016, "Practical
// Real-Time Strategies for Accurate Indirect Occlusion"). For each screen-space
// slice through the pixel, the highest horizon on either side is found by
// marching the depth buffer; the cosine-weighted visibility of the slice is
// then integrated in closed form (their eq. 10) about the normal projected
// into the slice. The mean over slices estimates the same quantity as the
// ray-traced reference (vtkPostFXReferenceAO): the cosine-weighted fraction of
// the hemisphere seen within the radius. Samples beyond the reach fade toward
// the tangent plane instead of occluding, so distant geometry leaves no halo.
uniform float falloff;       // fraction of the radius over which samples fade out
// Two model terms tuned against the ray-traced reference on the training scenes
// (default, bunny) and checked on held-out ones (horse, human, boxes):
// docs/algorithms.md, "Horizon's tuned terms". The screen sees no hidden
// geometry (a sphere's underside near its contact with the floor), so the
// horizon is searched out to 1.3 R with the fade centred there; the steps are
// spaced as t^1.5 (between the even and the quadratic spacing).
const float stepExponent = 1.5;
#if POSTFX_SECOND_LAYER
// With a second depth layer (vtkPostFXSSAOPass::SecondDepthLayer, an
// experiment: docs/algorithms.md, "A second depth layer") what lies behind a
// sample is known: each sample is the solid segment of its pixel's ray from
// the first layer back to the second, and a slice keeps a visibility bitmask
// (Therrien et al. 2023, "Screen Space Indirect Lighting with Visibility
// Bitmask") of the sectors those segments cover, instead of one horizon per
// side. Where nothing lies behind (open surfaces, volumes) the segment is
// fallbackThickness radii long. The reach, 1.15 R, is the training optimum
// (default and bunny scenes; 1.0 R and 1.3 R: 15-16% more error), tuned
// after the segment model as the single layer's was (docs/algorithms.md).
uniform sampler2D gbufferSecondDepth;
const float reach = 1.15;
const float fallbackThickness = 1.0;
const int sectorCount = 32;
#else
const float reach = 1.3;
#endif
// Sample counts are compile-time (vtkPostFXSSAOPass::ComputeOcclusion): fixed
// trip counts let the compiler unroll the loops.
const int sliceCount = POSTFX_DIRECTION_COUNT;
const int stepCount = POSTFX_STEP_COUNT;
uniform vec2 viewportPixels; // the AO target size (noise per target pixel)

// Offset from the centre `position` of the point at view depth `distance` on
// the ray of the texel whose viewPosition() terms (see occlusionAt) are `xy`.
vec3 offsetOnRay(vec2 xy, float distance, vec3 position)
{
  return vec3(projectionParallel == 1 ? xy : xy * distance, -distance) - position;
}

// True for a texel of the G-buffer (the march stops at the image's edge).
bool insideImage(vec2 texel, vec2 gbufferPixels)
{
  return all(greaterThanEqual(texel, vec2(0.0))) && all(lessThan(texel, gbufferPixels));
}

#if POSTFX_SECOND_LAYER
// Where across the slice's hemisphere a point at offset v from the centre
// lies, `up` its height over the tangent plane (>= 0): x = (1 - cos(phi)) / 2
// for phi its angle from the tangent on the + side, so 0 along that tangent,
// 1/2 along the (projected) normal, 1 along the tangent on the - side. The
// sectors are even in x (no arc tangent per sample); their weights follow.
float hemisphereX(vec3 v, float up, vec3 tangentPlus)
{
  float along = dot(v, tangentPlus);
  float cosPhi = up > 0.0 ? along * inversesqrt(along * along + up * up) : sign(along);
  return 0.5 - 0.5 * cosPhi;
}

// Sectors whose centres lie in [a, b] (x in [0, 1]) as bits.
uint sectorBits(float a, float b)
{
  int first = int(ceil(a * float(sectorCount) - 0.5));
  int last = int(floor(b * float(sectorCount) - 0.5));
  if (last < first)
  {
    return 0u;
  }
  uint upToLast = last >= sectorCount - 1 ? 0xFFFFFFFFu : (1u << uint(last + 1)) - 1u;
  uint belowFirst = first <= 0 ? 0u : (1u << uint(first)) - 1u;
  return upToLast & ~belowFirst;
}
#endif

float occlusionAt(vec2 outputUV, vec2 centerUV, vec3 position, vec3 normal)
{
  vec3 toEye = projectionParallel == 1 ? vec3(0.0, 0.0, 1.0) : normalize(-position);

  // The radius in pixels at this depth (both axes: the projection is not square).
  // Samples are marched on the G-buffer's own pixels (also at half resolution).
  vec2 gbufferPixels = vec2(textureSize(gbufferDepth, 0));
  vec2 radiusUV = projectedLengthUV(radius, -position.z);
  float radiusPixels = max(radiusUV.x * gbufferPixels.x, radiusUV.y * gbufferPixels.y);
  if (radiusPixels < 1.0)
  {
    return 0.0; // the radius is under a pixel: nothing to resolve
  }

  // Per-pixel slice rotation and step offset, moved along the R2 sequence
  // (Roberts 2018) from frame to frame: frame 0 is the plain per-pixel noise,
  // and the first frames of a progressive average cover (rotation, offset)
  // evenly instead of at random.
  vec2 pixel = outputUV * viewportPixels;
  vec2 centerPixel = centerUV * gbufferPixels;
  vec2 noise = fract(vec2(gradientNoise(pixel), gradientNoise(pixel.yx + vec2(11.0, 5.0))) +
    float(frameIndex) * R2);
  float sliceNoise = noise.x;
  float stepNoise = noise.y;
  float radius2 = radius * radius * reach * reach;
  float inverseFalloff2 = 1.0 / max(2.0 * falloff * radius2, 1e-30);
  float inverseStepCount = 1.0 / float(stepCount);
  // Denser near the centre, where occluders matter most: the same distances
  // on every slice and side.
  float stepPixels[stepCount];
  for (int i = 0; i < stepCount; ++i)
  {
    float t = (float(i) + stepNoise) * inverseStepCount;
    stepPixels[i] = max(pow(t, stepExponent) * reach * radiusPixels, 1.0);
  }
  // viewPosition() at texel p is (p * pixelToXY + xyOrigin) scaled by the
  // depth (perspective): its per-pixel terms, out of the march.
  vec2 pixelToXY = 2.0 / (gbufferPixels * projectionScaleDepth.xy);
  vec2 xyOrigin = (1.0 / gbufferPixels - 1.0 + projectionCenter) / projectionScaleDepth.xy;

  // Ratio of sums: each slice's visibility over its unoccluded value. The
  // paper's plain mean of slices is unbiased only over all slice angles; with
  // a few slices a tilted surface would read as partly occluded (a slice's
  // open value ranges from cos(a) to about 1.4 for a normal tilted by a), so
  // an open plane would show AO. Normalizing makes open surfaces exactly 0.
  float visibility = 0.0;
  float openVisibility = 0.0;
  // Slice k's screen direction is at angle (k + sliceNoise) pi / sliceCount:
  // the first one turned by pi / sliceCount per slice (no trigonometry per slice).
  float sliceAngle = PI / float(sliceCount);
  vec2 direction = vec2(cos(sliceNoise * sliceAngle), sin(sliceNoise * sliceAngle));
  mat2 nextSlice = mat2(cos(sliceAngle), sin(sliceAngle), -sin(sliceAngle), cos(sliceAngle));
  for (int slice = 0; slice < sliceCount; ++slice, direction = nextSlice * direction)
  {
    // The slice plane holds the view vector and the screen direction.
    vec3 direction3 = vec3(direction, 0.0);
    vec3 ortho = normalize(direction3 - dot(direction3, toEye) * toEye);
    vec3 axis = cross(ortho, toEye);
    vec3 projectedNormal = normal - axis * dot(normal, axis);
    float projectedLength = length(projectedNormal);
    if (projectedLength < 1e-6)
    {
      continue;
    }
    float cosN = clamp(dot(projectedNormal, toEye) / projectedLength, -1.0, 1.0);
    float normalSide = dot(projectedNormal, ortho) < 0.0 ? -1.0 : 1.0;
    float n = normalSide * acos(cosN);
    float sinN = normalSide * sqrt(max(1.0 - cosN * cosN, 0.0));

    // Highest horizon on each side, as the angle e from the tangent plane
    // toward the normal, read in the slice's frame: "along" the tangent on
    // that side, "up" the normal (over the slice's share of it). For samples
    // in the slice this is exactly GTAO's horizon (e in [0, pi], so it may
    // pass the normal); measuring "up" against the surface plane instead of
    // the view vector lets the samples sit on texel centres: a snapped sample
    // is off the slice by up to half a texel, and on an open plane it still
    // has e = 0 (against the view vector it would read as a raised horizon).
    // Texel centres hold real depths, where filtered lookups blend foreground
    // and background into phantom surfaces just outside silhouettes (a ring of
    // false occlusion). cos(e) is tracked: it falls as the horizon rises.
    vec3 tangentPlus = cosN * ortho - sinN * toEye;
    float inverseProjectedLength = 1.0 / projectedLength;
#if POSTFX_SECOND_LAYER
    uint occupied = 0u;
    for (int side = 0; side < 2; ++side)
    {
      float sideSign = side == 0 ? 1.0 : -1.0;
      // The previous sample's segment: where consecutive segments overlap in
      // depth they are taken as one solid, and the sectors between them fill
      // (sparse steps would leave gaps between the chords of one object).
      bool previous = false;
      vec2 previousX = vec2(0.0);
      vec2 previousDepth = vec2(0.0);
      for (int i = 0; i < stepCount; ++i)
      {
        vec2 samplePixel = floor(centerPixel + sideSign * direction * stepPixels[i]);
        if (!insideImage(samplePixel, gbufferPixels))
        {
          break;
        }
        float sampleDepth = texelFetch(gbufferDepth, ivec2(samplePixel), 0).r;
        bool wasPrevious = previous;
        previous = false;
        if (isBackground(sampleDepth))
        {
          continue;
        }
        float frontDistance = linearDepth(sampleDepth);
        float backCode = texelFetch(gbufferSecondDepth, ivec2(samplePixel), 0).r;
        // No back face behind the front one (open surfaces, volumes): unknown.
        float backDistance = isBackground(backCode) ? 0.0 : linearDepth(backCode);
        backDistance = backDistance > frontDistance * (1.0 + 1e-5)
          ? backDistance
          : frontDistance + fallbackThickness * radius;
        vec2 sampleXY = samplePixel * pixelToXY + xyOrigin;
        vec3 front = offsetOnRay(sampleXY, frontDistance, position);
        vec3 back = offsetOnRay(sampleXY, backDistance, position);
        // The occluding part of the segment front + t (back - front), t in
        // [0, 1]: within the reach (|.| <= reach R; a chord whose front is
        // beyond the reach may still pass through it: a floor point beside a
        // sphere sees the sphere's flank, not its camera-facing side) and above
        // the tangent plane. Intervals of t, intersected without branches.
        vec3 span = back - front;
        float a = max(dot(span, span), 1e-30);
        float b = dot(front, span);
        float discriminant = b * b - a * (dot(front, front) - radius2);
        float root = sqrt(max(discriminant, 0.0));
        vec2 t = vec2(max((-b - root) / a, 0.0), min((-b + root) / a, 1.0));
        float upFront = dot(front, normal) * inverseProjectedLength;
        float upBack = dot(back, normal) * inverseProjectedLength;
        float upSpan = upBack - upFront;
        float tPlane = -upFront / (abs(upSpan) > 1e-30 ? upSpan : 1e-30);
        t.x = upFront < 0.0 ? max(t.x, tPlane) : t.x;
        t.y = upBack < 0.0 ? min(t.y, tPlane) : t.y;
        if (!(discriminant > 0.0 && t.y > t.x && (upFront > 0.0 || upBack > 0.0)))
        {
          continue;
        }
        back = front + t.y * span;
        front = front + t.x * span;
        vec2 up = max(vec2(upFront) + t * upSpan, 0.0); // at the cut ends
        float xFront = hemisphereX(front, up.x, tangentPlus);
        float xBack = hemisphereX(back, up.y, tangentPlus);
        vec2 x = vec2(min(xFront, xBack), max(xFront, xBack));
        vec2 depthRange = vec2(frontDistance, backDistance);
        vec2 filled = x;
        if (wasPrevious && depthRange.x <= previousDepth.y && previousDepth.x <= depthRange.y)
        {
          filled = vec2(min(x.x, previousX.x), max(x.y, previousX.y));
        }
        occupied |= sectorBits(filled.x, filled.y);
        previous = true;
        previousX = x;
        previousDepth = depthRange;
      }
    }
    // Cosine-weighted visibility of the open sectors, in the same measure as
    // the whole hemisphere: GTAO's slice integrand sin(phi) |cos(phi - n)| dphi
    // is |cos(phi - n)| d(cos phi), evenly spaced in x, at each sector's centre.
    float sliceOpen = 0.0;
    float sliceVisible = 0.0;
    for (int k = 0; k < sectorCount; ++k)
    {
      float cosPhi = 1.0 - 2.0 * (float(k) + 0.5) / float(sectorCount);
      float weight = abs(cosPhi * cosN + sqrt(1.0 - cosPhi * cosPhi) * sinN);
      sliceOpen += weight;
      sliceVisible += (occupied & (1u << uint(k))) == 0u ? weight : 0.0;
    }
    visibility += projectedLength * sliceVisible;
    openVisibility += projectedLength * sliceOpen;
  }
#else
    float horizonCos[2];
    for (int side = 0; side < 2; ++side)
    {
      float sideSign = side == 0 ? 1.0 : -1.0;
      float best = 1.0; // the tangent plane's own horizon
      for (int i = 0; i < stepCount; ++i)
      {
        vec2 samplePixel = floor(centerPixel + sideSign * direction * stepPixels[i]);
        if (!insideImage(samplePixel, gbufferPixels))
        {
          break;
        }
        float sampleDepth = texelFetch(gbufferDepth, ivec2(samplePixel), 0).r;
        if (isBackground(sampleDepth))
        {
          continue;
        }
        float sampleDistance = linearDepth(sampleDepth);
        vec2 sampleXY = samplePixel * pixelToXY + xyOrigin;
        vec3 toSample = offsetOnRay(sampleXY, sampleDistance, position);
        float distance2 = dot(toSample, toSample);
        float up = dot(toSample, normal) * inverseProjectedLength;
        // Below, on, or (by rounding) just above the tangent plane: no horizon.
        // The margin, an elevation of 1e-3, is far above the rounding of
        // positions rebuilt on a plane and far below a visible occlusion.
        if (!(up > 0.0 && up * up > 1e-6 * distance2))
        {
          continue;
        }
        float along = sideSign * dot(toSample, tangentPlus);
        float sampleCos = along * inversesqrt(along * along + up * up);
        // Fade samples around the reach toward the tangent plane, linear in the
        // squared distance (no square root): from 1 at 0.89 to 0 at 1.1 of it.
        float weight = clamp((radius2 - distance2) * inverseFalloff2 + 0.5, 0.0, 1.0);
        best = min(best, mix(1.0, sampleCos, weight));
      }
      horizonCos[side] = best;
    }
    // Horizon angles measured from the view vector, within the hemisphere:
    // h1 = n + pi/2 - e0, h0 = n - pi/2 + e1. The paper's -cos(2h - n) terms
    // follow from cos(e) and sin(e) >= 0 without more trigonometry:
    // -cos(2 h1 - n) = cos(n - 2 e0), -cos(2 h0 - n) = cos(n + 2 e1).
    vec2 c = vec2(horizonCos[0], horizonCos[1]);
    vec2 cos2e = 2.0 * c * c - 1.0;
    vec2 sin2e = 2.0 * c * sqrt(max(1.0 - c * c, 0.0));
    float h0 = n - 0.5 * PI + acos(c.y);
    float h1 = n + 0.5 * PI - acos(c.x);
    float arc0 = cosN * cos2e.y - sinN * sin2e.y + cosN + 2.0 * h0 * sinN;
    float arc1 = cosN * cos2e.x + sinN * sin2e.x + cosN + 2.0 * h1 * sinN;
    visibility += projectedLength * 0.25 * (arc0 + arc1);
    openVisibility += projectedLength * (cosN + n * sinN); // the same with both horizons open
  }
#endif
  visibility = openVisibility > 0.0 ? visibility / openVisibility : 1.0;
  return 1.0 - visibility;
}
