//VTK::System::Dec
// MipChain bloom, up the chain: this level's downsampled light plus the level
// below it, enlarged with a 3x3 tent (weights 1 2 1 / 2 4 2 / 1 2 1, over 16).
// Both filters have unit weight, so each level carries the same total light
// and the composite divides by the number of levels: energy is conserved.
in vec2 texCoord;
//VTK::Output::Dec
uniform sampler2D currentLevel; // this level, downsampled
uniform sampler2D lowerLevel;   // half this resolution, already accumulated
uniform vec2 lowerTexel;        // 1 / lower level size

void main()
{
  vec2 t = lowerTexel;
  vec3 tent = 4.0 * texture(lowerLevel, texCoord).rgb;
  tent += 2.0 * (texture(lowerLevel, texCoord + vec2(t.x, 0.0)).rgb +
                 texture(lowerLevel, texCoord - vec2(t.x, 0.0)).rgb +
                 texture(lowerLevel, texCoord + vec2(0.0, t.y)).rgb +
                 texture(lowerLevel, texCoord - vec2(0.0, t.y)).rgb);
  tent += texture(lowerLevel, texCoord + t).rgb + texture(lowerLevel, texCoord - t).rgb +
    texture(lowerLevel, texCoord + vec2(t.x, -t.y)).rgb +
    texture(lowerLevel, texCoord + vec2(-t.x, t.y)).rgb;
  gl_FragData[0] = vec4(texture(currentLevel, texCoord).rgb + tent / 16.0, 1.0);
}
