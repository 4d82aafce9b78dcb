//VTK::System::Dec
// MipChain bloom, last step: scene color plus Strength times the mean of the
// levels (the accumulated chain divided by their number), with the scene depth.
in vec2 texCoord;
//VTK::Output::Dec
uniform sampler2D sceneColor;
uniform sampler2D sceneDepth;
uniform sampler2D bloom;      // level 0 of the up chain (half resolution)
uniform float strength;       // already divided by the number of levels

void main()
{
  vec4 color = texture(sceneColor, texCoord);
  gl_FragData[0] = vec4(color.rgb + strength * texture(bloom, texCoord).rgb, color.a);
  gl_FragDepth = texture(sceneDepth, texCoord).r;
}
