//VTK::System::Dec
// MipChain bloom, step 1 (half resolution): keep the light above the threshold
// (soft knee), and average each 2x2 block with Karis' 1/(1 + luma) weights so
// that one hot pixel cannot flash through the whole chain (anti-firefly).
// Blocks with nothing above the threshold are discarded: the occlusion query
// around this pass tells whether the blur chain has any work.
in vec2 texCoord;
//VTK::Output::Dec
uniform sampler2D sceneColor;
#if POSTFX_DARKEN_BY_OCCLUSION
// Fused into the AO pass: its occlusion (same size) darkens the color, as the
// AO composite does. Compile-time (vtkPostFXBloomPass::Extract), as llvmpipe
// would fetch it in an untaken branch too.
uniform sampler2D occlusionMap;
#endif
uniform float threshold; // luminance
uniform float knee;      // width of the soft knee, luminance units

float luminance(vec3 c)
{
  return dot(c, vec3(0.2126, 0.7152, 0.0722));
}

// Light kept from a color: 0 below threshold - knee, all above threshold + knee,
// a quadratic in between (continuous value and slope).
vec3 aboveThreshold(vec3 color)
{
  float l = luminance(color);
  float soft = clamp(l - threshold + knee, 0.0, 2.0 * knee);
  soft = soft * soft / (4.0 * knee + 1e-5);
  float kept = max(soft, l - threshold);
  return l > 0.0 ? color * (max(kept, 0.0) / l) : vec3(0.0);
}

void main()
{
  // The 2x2 block of full-resolution texels under this half-resolution texel.
  ivec2 last = textureSize(sceneColor, 0) - 1;
  ivec2 source = ivec2(floor(texCoord * vec2(last + 1) - 0.5));
  vec3 sum = vec3(0.0);
  float weightSum = 0.0;
  bool anyLight = false;
  for (int i = 0; i < 4; ++i)
  {
    ivec2 texel = min(source + ivec2(i & 1, i >> 1), last);
    vec3 color = max(texelFetch(sceneColor, texel, 0).rgb, vec3(0.0));
#if POSTFX_DARKEN_BY_OCCLUSION
    color *= 1.0 - texelFetch(occlusionMap, texel, 0).r; // as the AO composite writes it
#endif
    vec3 bright = aboveThreshold(color);
    anyLight = anyLight || luminance(bright) > 0.0;
    float weight = 1.0 / (1.0 + luminance(bright));
    sum += weight * bright;
    weightSum += weight;
  }
  if (!anyLight)
  {
    discard; // the target was cleared to black
  }
  gl_FragData[0] = vec4(sum / weightSum, 1.0);
}
