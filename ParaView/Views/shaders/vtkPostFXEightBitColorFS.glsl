//VTK::System::Dec
// vtkPostFXEightBitColorPass: the delegate's image, as captured (8-bit color,
// float depth), drawn into the caller's framebuffer with its depth.
in vec2 texCoord;
uniform sampler2D sceneColor;
uniform sampler2D sceneDepth;
// How to make the image opaque (vtkPostFXEightBitColorPass::BackgroundMode):
// 0 leave it, 1 it is already over the background (one rank: the renderer
// cleared to it), 2 it is over black (IceT's composite): put it over
// `background`.
uniform int backgroundMode;
uniform vec3 background;

//VTK::Output::Dec

void main()
{
  ivec2 texel = ivec2(texCoord * vec2(textureSize(sceneColor, 0)));
  vec4 color = texelFetch(sceneColor, texel, 0);
  if (backgroundMode == 1)
  {
    color = vec4(color.rgb, 1.0);
  }
  else if (backgroundMode == 2)
  {
    color = vec4(color.rgb + (1.0 - color.a) * background, 1.0);
  }
  gl_FragData[0] = color;
  gl_FragDepth = texelFetch(sceneDepth, texel, 0).r;
}
