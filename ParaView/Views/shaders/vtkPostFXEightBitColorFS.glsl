//VTK::System::Dec
// vtkPostFXEightBitColorPass: the delegate's image, as captured (8-bit color,
// float depth), drawn into the caller's framebuffer with its depth.
in vec2 texCoord;
uniform sampler2D sceneColor;
uniform sampler2D sceneDepth;

//VTK::Output::Dec

void main()
{
  ivec2 texel = ivec2(texCoord * vec2(textureSize(sceneColor, 0)));
  gl_FragData[0] = texelFetch(sceneColor, texel, 0);
  gl_FragDepth = texelFetch(sceneDepth, texel, 0).r;
}
