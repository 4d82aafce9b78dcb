//VTK::System::Dec
// Progressive AO: folds this frame's occlusion into the running average of the
// frames since the last change, average = mix(previous, new, 1 / (n + 1)). The
// depth code beside it (occlusionOutput) is passed on for the upsample.
in vec2 texCoord;
//VTK::Output::Dec
uniform sampler2D previousAverage;
uniform sampler2D frameOcclusion;
uniform float frameWeight; // 1 / (n + 1); 1 starts a new average

void main()
{
  ivec2 texel = ivec2(texCoord * vec2(textureSize(frameOcclusion, 0)));
  vec2 current = texelFetch(frameOcclusion, texel, 0).rg;
  // The first frame replaces whatever the target held (mix would keep a NaN).
  float average = frameWeight >= 1.0
    ? current.x
    : mix(texelFetch(previousAverage, texel, 0).r, current.x, frameWeight);
  gl_FragData[0] = vec4(average, current.y, 0.0, 0.0);
}
