//VTK::System::Dec
// Half-resolution AO written out at full resolution, for ReadOcclusion: the
// composite step reads it the same way (vtkPostFXAOHalfResolutionReadFS.glsl)
// without this intermediate target.
in vec2 texCoord;
//VTK::Output::Dec
//PostFX::GBufferRead::Dec
//PostFX::AOHalfResolutionRead::Dec

void main()
{
  gl_FragData[0] = vec4(upsampledOcclusion(texCoord));
}
