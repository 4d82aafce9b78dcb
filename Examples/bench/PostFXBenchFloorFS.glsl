//VTK::System::Dec
// The floor any AO pass can reach: read the G-buffer (color, depth, normal)
// once per pixel and write the color with depth, doing no AO work at all.
in vec2 texCoord;
//VTK::Output::Dec
uniform sampler2D sceneColor;
uniform sampler2D gbufferDepth;
uniform sampler2D gbufferNormal;

void main()
{
  vec4 color = texture(sceneColor, texCoord);
  float depth = texture(gbufferDepth, texCoord).r;
  vec3 normal = texture(gbufferNormal, texCoord).xyz;
  // Use every value so that no fetch is optimised away.
  gl_FragData[0] = vec4(color.rgb * (0.999 + 0.001 * normal.z), color.a);
  gl_FragDepth = depth;
}
