    // PostFX G-buffer: remember the sample at which the accumulated opacity
    // first reaches the threshold, and the opacity just before it.
    if (!postfxVolumeHit && g_fragColor.a >= postfxOpacityThreshold)
    {
      postfxCrossingSample = g_dataPos;
      postfxVolumeHit = true;
    }
    else if (!postfxVolumeHit)
    {
      postfxAlphaBefore = g_fragColor.a;
    }
