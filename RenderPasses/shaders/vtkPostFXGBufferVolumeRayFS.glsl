    // PostFX G-buffer: remember where the accumulated opacity first reaches
    // the threshold, interpolated between the two samples that straddle it.
    if (!postfxVolumeHit && g_fragColor.a >= postfxOpacityThreshold)
    {
      float postfxAlphaStep = max(g_fragColor.a - postfxPreviousAlpha, 1e-6);
      float postfxFraction = clamp((postfxOpacityThreshold - postfxPreviousAlpha) / postfxAlphaStep, 0.0, 1.0);
      postfxHitPosition = g_dataPos - (1.0 - postfxFraction) * g_dirStep;
      postfxVolumeHit = true;
    }
    postfxPreviousAlpha = g_fragColor.a;
