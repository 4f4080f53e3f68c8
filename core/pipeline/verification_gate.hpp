#pragma once
// The acceptance gate, checked again where verified motion becomes robot motion. A
// verification result read from a file (result.json, possibly edited or stale) is planned
// only when it is what the gate of Phase 3 accepts under the resolved `verify` parameters.

#include <filesystem>
#include <string>

#include "core/verify/verification_result.hpp"
#include "core/verify/verify_params.hpp"

namespace gv2r::core {

/// Throws InputError "<what>: ..." (one line) unless a result that selects a candidate is one
/// the gate accepts:
///   - "selected" names a candidate of the result, marked accepted, whose frames pass the
///     acceptance rule (acceptance_failure; with verify.filter off: at least 2 valid frames)
///     and, with the filter on, whose recovered motion does not jump (motion_jump_failure);
///   - the candidate's frames and the motion have t >= 0, strictly increasing, every motion t
///     is one of the candidate's frames, and no motion frame marked verified is an invalid
///     frame of the candidate;
///   - the motion's verified frames meet the rule on their own: more than eta_valid of the
///     frames verified and fewer than max_invalid_run unverified in a row (verify.filter off:
///     at least 2 verified).
/// A result without a selection passes (planning then reports no_accepted_candidate).
void check_plannable_verification(const VerificationResult& result, const VerifyParams& params,
                                  const std::string& what);

/// Reads result.json for planning: every "t" of the candidates' frames and of the motion must
/// be an integer in 0..2^31-1 (checked before it is narrowed to int), then the document is
/// parsed (verification_result_from_json) and checked (check_plannable_verification).
/// Throws InputError naming `path`.
VerificationResult read_verification_for_planning(const std::filesystem::path& path,
                                                  const VerifyParams& params);

}  // namespace gv2r::core
