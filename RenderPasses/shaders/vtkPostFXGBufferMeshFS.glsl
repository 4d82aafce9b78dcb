  // PostFX G-buffer, after the mapper's lighting: the fragment's view-space
  // unit normal into color attachment 1 (a zero vector means "no normal here")
  // and its view depth code into attachment 2. Alpha is always 1 because VTK
  // keeps blending enabled for opaque geometry. Without the Normals input,
  // attachment 1 is written a constant that goes nowhere (its draw buffer is
  // GL_NONE): VTK declares the outputs gl_FragData[0..n] only up to the first
  // index a shader does not write.
  {
#if POSTFX_CAPTURE_NORMALS
    vec3 postfxNormal = POSTFX_NORMAL_EXPRESSION;
    // Derivative normals have no fixed orientation: make them face the viewer.
    vec3 postfxToEye = postfxParallel == 1 ? vec3(0.0, 0.0, 1.0) : -POSTFX_POSITION_EXPRESSION;
    if (dot(postfxNormal, postfxToEye) < 0.0 && POSTFX_FLIP_TO_VIEWER)
    {
      postfxNormal = -postfxNormal;
    }
    float postfxLength = length(postfxNormal);
    gl_FragData[1] = postfxLength > 1e-20 ? vec4(postfxNormal / postfxLength, 1.0)
                                        : vec4(0.0, 0.0, 0.0, 1.0);
#else
    gl_FragData[1] = vec4(0.0);
#endif
    gl_FragData[2] = vec4(postfxDepthCode(POSTFX_DEPTH_EXPRESSION), 0.0, 0.0, 1.0);
#if POSTFX_VOLUME_OCCLUSION_TARGET
    gl_FragData[3] = vec4(-1.0, 0.0, 0.0, 1.0); // a mesh: no volume occlusion here
#endif
  }
