//VTK::System::Dec
// Temporal AO: this frame's occlusion blended with the last result, reprojected
// into this frame with the two cameras. The history is rejected where the depth
// it was computed at disagrees with this frame's (a disocclusion), and clamped
// to the range of this frame's neighbourhood (a shadow that moved). Both inputs
// carry each pixel's depth code beside its occlusion (occlusionOutput).
in vec2 texCoord;
//VTK::Output::Dec
//PostFX::GBufferRead::Dec
uniform sampler2D currentOcclusion;  // this frame's, denoised
uniform sampler2D neighbourhood;     // this frame's before the denoise: the clamp's range
uniform sampler2D historyOcclusion;  // the last result
uniform vec4 currentToPreviousView[3]; // rows x, y, z: this frame's view space to the last one's
uniform vec4 previousScaleDepth;     // the last projection's terms (projectionScaleDepth)
uniform vec2 previousCenter;
uniform int previousParallel;
uniform float historyWeight;  // the feedback; 0 drops the history
uniform int clampHistory;     // 0 while the view is still (a running average)
// Farther than absolute + relative x depth from the expected depth is another surface.
uniform vec2 depthTolerance;

float previousDepth(float depthCode)
{
  return previousParallel == 1 ? depthCode : 1.0 / depthCode;
}

bool previousIsBackground(float depthCode)
{
  return previousParallel == 1 ? !(depthCode < 1e29) : !(depthCode > 0.0);
}

void main()
{
  ivec2 size = textureSize(currentOcclusion, 0);
  ivec2 texel = ivec2(texCoord * vec2(size));
  vec2 current = texelFetch(currentOcclusion, texel, 0).rg;
  if (isBackground(current.y) || historyWeight <= 0.0)
  {
    gl_FragData[0] = vec4(current, 0.0, 0.0);
    return;
  }

  // The point this texel's occlusion belongs to, seen by the last camera.
  vec3 position = viewPosition(occlusionCenterUV(texCoord), current.y);
  vec4 p = vec4(position, 1.0);
  vec3 previous = vec3(dot(currentToPreviousView[0], p), dot(currentToPreviousView[1], p),
    dot(currentToPreviousView[2], p));
  vec2 ndc = previous.xy * previousScaleDepth.xy;
  ndc = previousParallel == 1 ? ndc : ndc / max(-previous.z, 1e-30);
  vec2 previousUV = 0.5 * (ndc - previousCenter) + 0.5;
  float expected = -previous.z;
  float tolerance = depthTolerance.x + depthTolerance.y * expected;

  // Bilinear over the four history texels around it, each only where its
  // depth is the expected one: no blend across a silhouette.
  vec2 gbufferSize = vec2(textureSize(gbufferDepth, 0));
  vec2 at = (previousUV * gbufferSize - 0.5) / float(occlusionStride);
  ivec2 base = ivec2(floor(at));
  vec2 f = at - vec2(base);
  float sum = 0.0;
  float weightSum = 0.0;
  for (int j = 0; j < 2; ++j)
  {
    for (int i = 0; i < 2; ++i)
    {
      ivec2 tap = base + ivec2(i, j);
      if (any(lessThan(tap, ivec2(0))) || any(greaterThanEqual(tap, size)))
      {
        continue;
      }
      vec2 history = texelFetch(historyOcclusion, tap, 0).rg;
      if (previousIsBackground(history.y) ||
        !(abs(previousDepth(history.y) - expected) <= tolerance))
      {
        continue;
      }
      float weight = (i == 0 ? 1.0 - f.x : f.x) * (j == 0 ? 1.0 - f.y : f.y);
      sum += weight * history.x;
      weightSum += weight;
    }
  }
  if (weightSum < 1e-3)
  {
    gl_FragData[0] = vec4(current, 0.0, 0.0);
    return;
  }
  float history = sum / weightSum;
  if (clampHistory == 1)
  {
    float low = current.x;
    float high = current.x;
    for (int j = -1; j <= 1; ++j)
    {
      for (int i = -1; i <= 1; ++i)
      {
        vec2 tap = texelFetch(neighbourhood, clamp(texel + ivec2(i, j), ivec2(0), size - 1), 0).rg;
        if (!isBackground(tap.y))
        {
          low = min(low, tap.x);
          high = max(high, tap.x);
        }
      }
    }
    history = clamp(history, low, high);
  }
  // A history found only in part (an edge of a disocclusion) counts in part.
  float weight = historyWeight * clamp(weightSum, 0.0, 1.0);
  gl_FragData[0] = vec4(mix(current.x, history, weight), current.y, 0.0, 0.0);
}
