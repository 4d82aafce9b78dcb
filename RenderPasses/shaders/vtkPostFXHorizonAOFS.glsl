//VTK::System::Dec
// Horizon-based ambient occlusion, GTAO-style (Jimenez et al. 2016, "Practical
// Real-Time Strategies for Accurate Indirect Occlusion"). For each screen-space
// slice through the pixel, the highest horizon on either side is found by
// marching the depth buffer; the cosine-weighted visibility of the slice is
// then integrated in closed form (their eq. 10) about the normal projected
// into the slice. The mean over slices estimates the same quantity as the
// ray-traced reference (vtkPostFXReferenceAO): the cosine-weighted fraction of
// the hemisphere seen within the radius. Samples beyond the radius fade toward
// the lowest horizon instead of occluding, so distant geometry leaves no halo.
in vec2 texCoord;
//VTK::Output::Dec
//PostFX::GBufferRead::Dec
uniform sampler2D gbufferNormal;
uniform float radius;        // world units
uniform float falloff;       // fraction of the radius over which samples fade out
uniform float intensity;
uniform int sliceCount;
uniform int stepCount;
uniform vec2 viewportPixels; // G-buffer size
uniform int frameIndex;      // progressive mode: frames averaged so far (0 otherwise)

const float PI = 3.14159265;

void main()
{
  vec3 position, normal;
  if (!surfaceAt(texCoord, gbufferNormal, position, normal) || !(radius > 0.0))
  {
    gl_FragData[0] = vec4(0.0);
    return;
  }
  vec3 toEye = projectionParallel == 1 ? vec3(0.0, 0.0, 1.0) : normalize(-position);

  // The radius in pixels at this depth (both axes: the projection is not square).
  vec2 radiusUV = projectedLengthUV(radius, -position.z);
  float radiusPixels = max(radiusUV.x * viewportPixels.x, radiusUV.y * viewportPixels.y);
  if (radiusPixels < 1.0)
  {
    gl_FragData[0] = vec4(0.0); // the radius is under a pixel: nothing to resolve
    return;
  }

  // Per-pixel slice rotation and step offset, moved along the R2 sequence
  // (Roberts 2018) from frame to frame: frame 0 is the plain per-pixel noise,
  // and the first frames of a progressive average cover (rotation, offset)
  // evenly instead of at random.
  vec2 pixel = texCoord * viewportPixels;
  vec2 noise = fract(vec2(gradientNoise(pixel), gradientNoise(pixel.yx + vec2(11.0, 5.0))) +
    float(frameIndex) * vec2(0.7548776662, 0.5698402910));
  float sliceNoise = noise.x;
  float stepNoise = noise.y;
  float falloffRange = max(falloff * radius, 1e-30);

  // Ratio of sums: each slice's visibility over its unoccluded value. The
  // paper's plain mean of slices is unbiased only over all slice angles; with
  // a few slices a tilted surface would read as partly occluded (a slice's
  // open value ranges from cos(a) to about 1.4 for a normal tilted by a), so
  // an open plane would show AO. Normalizing makes open surfaces exactly 0.
  float visibility = 0.0;
  float openVisibility = 0.0;
  for (int slice = 0; slice < sliceCount; ++slice)
  {
    float phi = (float(slice) + sliceNoise) * PI / float(sliceCount);
    vec2 direction = vec2(cos(phi), sin(phi));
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
    float n = sign(dot(projectedNormal, ortho)) * acos(cosN);

    // Highest horizon on each side (as a cosine to the view vector).
    float horizonCos[2];
    for (int side = 0; side < 2; ++side)
    {
      float sideSign = side == 0 ? 1.0 : -1.0;
      float lowest = cos(n + sideSign * 0.5 * PI); // the tangent plane's own horizon
      float best = lowest;
      for (int i = 0; i < stepCount; ++i)
      {
        // Quadratic spacing: denser near the centre where occluders matter most.
        float t = (float(i) + stepNoise) / float(stepCount);
        t = t * t;
        vec2 offset = sideSign * direction * max(t * radiusPixels, 1.0) / viewportPixels;
        // Not snapped: the depth is filtered (exact on planes), so the sample
        // stays on the slice. Snapping would move it sideways by up to half a
        // texel, which on a grazing plane reads as a raised horizon.
        vec2 uv = texCoord + offset;
        if (uv.x < 0.0 || uv.y < 0.0 || uv.x > 1.0 || uv.y > 1.0)
        {
          break;
        }
        float sampleDepth = texture(gbufferDepth, uv).r;
        if (isBackground(sampleDepth))
        {
          continue;
        }
        vec3 toSample = viewPosition(uv, sampleDepth) - position;
        float distance = length(toSample);
        if (!(distance > 0.0))
        {
          continue;
        }
        float sampleCos = dot(toSample / distance, toEye);
        // Fade samples around the radius toward the lowest horizon.
        float weight = clamp((radius - distance) / falloffRange + 0.5, 0.0, 1.0);
        best = max(best, mix(lowest, sampleCos, weight));
      }
      horizonCos[side] = best;
    }
    // Horizon angles measured from the view vector, clamped to the hemisphere.
    float h0 = n + clamp(-acos(horizonCos[1]) - n, -0.5 * PI, 0.5 * PI);
    float h1 = n + clamp(acos(horizonCos[0]) - n, -0.5 * PI, 0.5 * PI);
    float sinN = sin(n);
    float arc0 = -cos(2.0 * h0 - n) + cosN + 2.0 * h0 * sinN;
    float arc1 = -cos(2.0 * h1 - n) + cosN + 2.0 * h1 * sinN;
    visibility += projectedLength * 0.25 * (arc0 + arc1);
    openVisibility += projectedLength * (cosN + n * sinN); // the same with both horizons open
  }
  visibility = openVisibility > 0.0 ? visibility / openVisibility : 1.0;
  float occlusion = intensity * (1.0 - visibility);
  gl_FragData[0] = vec4(isnan(occlusion) ? 0.0 : clamp(occlusion, 0.0, 1.0));
}
