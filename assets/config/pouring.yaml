# Overlay for pouring with the built-in LK tracker (the stand-in for CoTracker):
#   genvid2robot run --task pouring --config assets/config/pouring.yaml
# The cup's look changes as it is lifted (its silhouette's background and its shading) and as
# it turns past 90 degrees; with the I0 templates alone every anchor is lost within ~10 frames
# (seeds 1-3 at 480x360: keypoint_loss; with this overlay 6 of seeds 1-8 succeed at 640x480,
# 4 of 8 at 480x360, see README).
# The three options are off in default.yaml so that the other tasks' results stay as measured.
tracking:
  predict_turn: true          # start each alignment with the anchor's last rate of turn (the tilt)
  template_update: true       # match an anchor's look in the last frame it was tracked into
  trust_full_matches: true    # a full template match is not vetoed by the translation-only FB check
