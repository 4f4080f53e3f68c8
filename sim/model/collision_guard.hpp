#pragma once
// Guard against a MuJoCo 2.2.2 box-box collision defect: for some exactly aligned box
// orientations it returns contacts with absurd penetration (about -1 m; reproduced with a
// 16-sided wall ring at yaw 0 standing on a box), which launches the bodies. The guard wraps
// MuJoCo's box-box function and drops contacts deeper than kMaxBoxPenetrationM; real
// penetrations with the twin's stiff contacts stay below a millimetre. Installed once per
// process (mjCOLLISIONFUNC is MuJoCo's global collision table).

namespace gv2r::sim {

inline constexpr double kMaxBoxPenetrationM = 0.02;

/// Idempotent and thread-safe.
void install_box_box_guard();

}  // namespace gv2r::sim
