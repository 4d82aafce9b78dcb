//VTK::System::Dec
// vtkPostFXEightBitColorPass: the delegate's image, as captured (8-bit color,
// float depth), drawn into the caller's framebuffer with its depth.
in vec2 texCoord;
uniform sampler2D sceneColor;
uniform sampler2D sceneDepth;
// How to make the image opaque (vtkPostFXEightBitColorPass::BackgroundMode):
// 0 leave it, 1 it is already over the background (one rank: the renderer
// cleared to it), 2 it is over black (IceT's composite): put it over
// `background`. In modes 1 and 2 a pixel nothing was drawn at (depth at the
// far plane) is `background` itself, on any number of ranks.
uniform int backgroundMode;
// The background color as 8 bits hold it (rounded on the CPU, what the
// renderer's clear writes), so that the caller's float target and its final
// 8-bit output give back exactly those levels.
uniform vec3 background;

//VTK::Output::Dec

void main()
{
  ivec2 texel = ivec2(texCoord * vec2(textureSize(sceneColor, 0)));
  vec4 color = texelFetch(sceneColor, texel, 0);
  float depth = texelFetch(sceneDepth, texel, 0).r;
  if (backgroundMode != 0 && depth == 1.0)
  {
    color = vec4(background, 1.0);
  }
  else if (backgroundMode == 1)
  {
    color = vec4(color.rgb, 1.0);
  }
  else if (backgroundMode == 2)
  {
    color = vec4(color.rgb + (1.0 - color.a) * background, 1.0);
  }
  gl_FragData[0] = color;
  gl_FragDepth = depth;
}
