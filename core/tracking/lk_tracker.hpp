#pragma once
// The built-in tracker (`tracking.tracker: lk`): Lucas-Kanade from the real first frame I0
// into the video's frame 0 and on through the video, without accumulated drift.
//
// Every anchor k keeps a template: its window in I0. Per frame t (frame -1 is I0 itself):
//  1. start: the anchor's own constant-velocity prediction (position at t-1 plus its last
//     step) when the template matches fully there after step 2; otherwise, and at frame 0,
//     the chained pyramidal LK step of its window out of frame t-1 (pyramid_lk.hpp);
//  2. refinement: inverse-compositional affine LK of the I0 template into frame t from that
//     start (anchor_template.hpp). The result is the optimum of a match against I0 itself,
//     so frame-to-frame errors never add up: chained LK alone drifts coherently when an
//     object turns, and drifted tracks can still fit one rigid motion;
//  3. confidence: pyramidal LK of the refined position back into frame t-1, from zero motion,
//     gives the forward-backward error e_fb. That window only translates, so a patch that turns
//     between the frames lands off (1-5 px at 10 degrees per frame); where it lands more than
//     half a pixel off, the patch's own look in frame t is aligned affinely back into frame t-1
//     from there, and that alignment's end gives e_fb. A false forward match stays far off: its
//     look belongs to another place of frame t-1. With the template correlation ncc,
//       alpha = min(clamp(1 - e_fb / fb_max_error_px, 0, 1),
//                   clamp((ncc - min_template_ncc) / (full_template_ncc - min_template_ncc), 0,
//                   1));
//     alpha < min_confidence, a failed alignment or a position outside the image make the
//     anchor lost in that frame (alpha = 0);
//  4. re-acquisition: an anchor lost in an earlier frame is searched again, coarse to fine,
//     against its I0 template, started where the similarity motion (I0 -> t) of its nearest
//     tracked neighbours puts it; it is accepted only when the template correlation reaches
//     full_template_ncc (alpha 1). Attempts back off during a long loss (every frame, then
//     every 2nd, then every 4th frame). Neighbours give only the starting point: every position is
//     the optimum of the anchor's own template match, and no model couples anchors, so the
//     verifier still sees non-rigid candidates.
// Two options (config `tracking.*`, both off by default) are for objects that turn fast or
// change their look, such as a cup tilted past 90 degrees while it pours:
//  - predict_turn: both starts of step 1 carry the affine part extrapolated at
//    the anchor's last rate of change (A_{t-1} A_{t-2}^-1 A_{t-1}), so that the alignment starts
//    where a steadily turning patch will be;
//  - template_update: when both I0 alignments fail, the same two starts are
//    tried against the anchor's look in the last frame it was tracked into
//    (AnchorTemplate::resampled), full matches only. This follows a look that drifts away from
//    I0 and gives up the no-drift property above: errors can add up over the frames matched
//    this way.
// With tracking.mask_templates (on by default), each template holds only the object's pixels of its
// window (the union of the part masks): a window across the object's outline would otherwise match
// the background too, which stays put while the object moves.
// Anchors whose I0 patch is too flat to localise (tracking.min_texture), keeps too little of the
// mask, or is closer to the border than half a window, are invisible (alpha 0) in every frame
// (lk_anchor_usability.hpp, whose rule the anchor sampler applies too). Brightness differences
// between I0 and the video (gain and offset) are compensated.
// Cost: one gray image per frame (coarse levels only when a step needs them) and a few
// window-sized LK problems per anchor; nothing per pixel of the frame beyond that.

#include <opencv2/core.hpp>
#include <vector>

#include "core/anchors/anchor_set.hpp"
#include "core/io/video_source.hpp"
#include "core/tracking/frame_callback.hpp"
#include "core/tracking/tracking_params.hpp"
#include "core/tracking/tracks.hpp"

namespace gv2r::core {

/// Per frame and anchor diagnostics ([t * anchors + k], the layout of Tracks), of the last
/// attempt made for the anchor in that frame.
struct LkDiagnostics {
  std::vector<float> fb_error_px;         ///< forward-backward error (inf when not measured)
  std::vector<float> template_ncc;        ///< correlation with the I0 template (-1 if none)
  std::vector<unsigned char> reacquired;  ///< 1 where the anchor was found by re-acquisition
};

/// Tracks `anchors` (uv in pixels of I0 = `first_frame_bgr`, CV_8UC3 of the camera size)
/// through every remaining frame of `video` (which must yield frames of that size). Returns
/// one track per anchor, in anchors order, frame t = video frame t, uv in camera pixels.
/// With `object_mask` (CV_8U of I0's size, nonzero = the object), the I0 templates hold only
/// the object's pixels (AnchorTemplate's support). Consumes the video; calls `on_frame` for
/// every frame. Throws InputError from the video, std::invalid_argument when `first_frame_bgr`
/// is not of the video's camera size or the mask not of its size.
Tracks track_lk(const cv::Mat& first_frame_bgr, const AnchorSet& anchors, VideoSource& video,
                const TrackingParams& params, const FrameCallback& on_frame = {},
                LkDiagnostics* diagnostics = nullptr, const cv::Mat& object_mask = cv::Mat());

}  // namespace gv2r::core
