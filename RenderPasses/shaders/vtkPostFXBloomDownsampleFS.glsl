//VTK::System::Dec
// MipChain bloom, down the chain: the 13-tap filter of Jimenez (Next Generation
// Post Processing in Call of Duty: Advanced Warfare, SIGGRAPH 2014): five
// overlapping 2x2 boxes, the centre one weighted 1/2 and the four corner ones
// 1/8, read with bilinear taps. It halves the resolution without the aliasing
// (shimmer) of a single 2x2 box.
in vec2 texCoord;
//VTK::Output::Dec
uniform sampler2D sourceLevel;
uniform vec2 sourceTexel; // 1 / source size

void main()
{
  vec2 t = sourceTexel;
  vec3 a = texture(sourceLevel, texCoord + t * vec2(-2.0, 2.0)).rgb;
  vec3 b = texture(sourceLevel, texCoord + t * vec2(0.0, 2.0)).rgb;
  vec3 c = texture(sourceLevel, texCoord + t * vec2(2.0, 2.0)).rgb;
  vec3 d = texture(sourceLevel, texCoord + t * vec2(-1.0, 1.0)).rgb;
  vec3 e = texture(sourceLevel, texCoord + t * vec2(1.0, 1.0)).rgb;
  vec3 f = texture(sourceLevel, texCoord + t * vec2(-2.0, 0.0)).rgb;
  vec3 g = texture(sourceLevel, texCoord).rgb;
  vec3 h = texture(sourceLevel, texCoord + t * vec2(2.0, 0.0)).rgb;
  vec3 i = texture(sourceLevel, texCoord + t * vec2(-1.0, -1.0)).rgb;
  vec3 j = texture(sourceLevel, texCoord + t * vec2(1.0, -1.0)).rgb;
  vec3 k = texture(sourceLevel, texCoord + t * vec2(-2.0, -2.0)).rgb;
  vec3 l = texture(sourceLevel, texCoord + t * vec2(0.0, -2.0)).rgb;
  vec3 m = texture(sourceLevel, texCoord + t * vec2(2.0, -2.0)).rgb;
  vec3 result = 0.5 * 0.25 * (d + e + i + j) +
    0.125 * 0.25 * ((a + b + f + g) + (b + c + g + h) + (f + g + k + l) + (g + h + l + m));
  gl_FragData[0] = vec4(result, 1.0);
}
