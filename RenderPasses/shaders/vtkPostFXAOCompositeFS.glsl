//VTK::System::Dec
// Final SSAO output: the scene color darkened by the occlusion (or the
// occlusion alone as gray, white = unoccluded), with the G-buffer depth written
// so later passes (translucency, overlays) depth-test against the scene.
in vec2 texCoord;
//VTK::Output::Dec
uniform sampler2D sceneColor;
uniform sampler2D occlusionMap;
uniform sampler2D sceneDepth; // window depth
uniform int occlusionOnly;

void main()
{
  vec4 color = texture(sceneColor, texCoord);
  float accessibility = 1.0 - texture(occlusionMap, texCoord).r;
  gl_FragData[0] = occlusionOnly == 1 ? vec4(vec3(accessibility), 1.0)
                                      : vec4(color.rgb * accessibility, color.a);
  gl_FragDepth = texture(sceneDepth, texCoord).r;
}
