//VTK::System::Dec
// The seed report's bloom: an 8 x 6 neighbour sum (rows -4..3, columns -3..2,
// spacing in texture units, each tap weighted 0.25) added back as sum^2 times a
// coefficient chosen by the pixel's own red channel (0.012 below 0.3, 0.009
// below 0.5, 0.0075 otherwise), scaled by the strength.
in vec2 texCoord;
//VTK::Output::Dec
uniform sampler2D sceneColor;
uniform sampler2D sceneDepth;
uniform float tapSpacing; // texture units, 0.0004 in the report
uniform float strength;

void main()
{
  vec4 sum = vec4(0.0);
  for (int i = -4; i < 4; ++i)
  {
    for (int j = -3; j < 3; ++j)
    {
      sum += texture(sceneColor, texCoord + vec2(float(j), float(i)) * tapSpacing) * 0.25;
    }
  }
  vec4 color = texture(sceneColor, texCoord);
  float k = color.r < 0.3 ? 0.012 : (color.r < 0.5 ? 0.009 : 0.0075);
  vec4 bloomed = color + strength * k * sum * sum;
  gl_FragData[0] = vec4(bloomed.rgb, color.a);
  gl_FragDepth = texture(sceneDepth, texCoord).r;
}
