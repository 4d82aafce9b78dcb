//VTK::System::Dec
// MipChain bloom's brightness test alone, for frames that follow one with
// nothing bright (vtkPostFXBloomPass::Extract): does any pixel hold light the
// extraction would keep? Each fragment covers a POSTFX_BLOCK x POSTFX_BLOCK
// block of the color and survives (for the occlusion query) only if its
// brightest pixel's luminance exceeds threshold - knee, where the prefilter's
// soft knee starts (vtkPostFXBloomPrefilterFS: its test passes only there).
// Nothing is written: the color mask is off, the query counts fragments.
in vec2 texCoord; // over the ceil(size / POSTFX_BLOCK) fragments of the draw
//VTK::Output::Dec
uniform sampler2D sceneColor;
#if POSTFX_DARKEN_BY_OCCLUSION
uniform sampler2D occlusionMap; // fused into the AO pass: as the prefilter
#endif
uniform float kneeStart; // threshold - knee, in luminance

void main()
{
  ivec2 last = textureSize(sceneColor, 0) - 1;
  ivec2 blocks = (last + POSTFX_BLOCK) / POSTFX_BLOCK;
  ivec2 origin = ivec2(texCoord * vec2(blocks)) * POSTFX_BLOCK;
  float brightest = 0.0;
  for (int y = 0; y < POSTFX_BLOCK; ++y)
  {
    for (int x = 0; x < POSTFX_BLOCK; ++x)
    {
      ivec2 texel = min(origin + ivec2(x, y), last);
      vec3 color = max(texelFetch(sceneColor, texel, 0).rgb, vec3(0.0));
#if POSTFX_DARKEN_BY_OCCLUSION
      color *= 1.0 - texelFetch(occlusionMap, texel, 0).r;
#endif
      brightest = max(brightest, dot(color, vec3(0.2126, 0.7152, 0.0722)));
    }
  }
  if (!(brightest > kneeStart))
  {
    discard;
  }
  gl_FragData[0] = vec4(1.0);
}
