#include "apps/genvid2robot/run_report.hpp"

#include <cstdio>
#include <system_error>

#include "core/common/error.hpp"
#include "experiments/report/trial_report.hpp"

namespace gv2r::app {
namespace fs = std::filesystem;

int run_with_trial_report(const fs::path& out_dir, const std::string& urdf,
                          const std::function<int()>& run) {
  const fs::path trial = out_dir / "trial.json";
  std::error_code ec;
  const auto before = fs::last_write_time(trial, ec);
  const bool existed = !ec;
  auto report = [&] {
    const auto written = fs::last_write_time(trial, ec);
    if (ec || (existed && written == before)) return;  // this run recorded no trial
    try {
      const fs::path path = exp::write_trial_report(out_dir, {}, urdf);
      std::printf("report: %s\n", path.string().c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "report: not written: %s\n", e.what());
    }
    std::fflush(stdout);
  };
  int code = 0;
  try {
    code = run();
  } catch (const core::HardwareFault&) {
    report();
    throw;
  }
  report();
  return code;
}

}  // namespace gv2r::app
