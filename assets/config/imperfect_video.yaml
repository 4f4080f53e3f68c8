# The imperfections of generated video turned on (sim/videogen/imperfections.hpp), for
# measuring what they do to tracking and verification:
#   genvid2robot run --task lifting --config assets/config/imperfect_video.yaml
# Pixel sizes are for a 640 px wide video and scale with the width. Where each number comes
# from is in sim/README.md ("Imperfections of generated video"); none is fitted to a success rate.
videogen:
  imperfections:
    wobble_px: 2.5
    wobble_period_frames: 24.0
    boil_px: 0.8
    flicker: 0.02
    exposure_drift: 0.04
    blur_shutter: 0.5
    native_fps: 30.0
    jitter_px: 0.3
    jpeg_quality: 80
    quality_min: 0.5
    quality_max: 1.5
