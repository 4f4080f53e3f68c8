#pragma once
// The commit the binary was built from, for the records it writes (trial.json, experiment
// manifests, reports, --version): `git describe --always --dirty --abbrev=12` of the source
// tree at build time ("<hash>-dirty" with uncommitted changes), "unknown" when it was not built
// from a git checkout. Generated at every build by cmake/write_build_commit.cmake.

#include <string_view>

namespace gv2r::core {

std::string_view build_commit();

}  // namespace gv2r::core
