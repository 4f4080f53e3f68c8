#pragma once
// Combining trial records of several runs (shards, resumed runs) into one set, and the
// `genvid2robot merge DIR... --out DIR` command's work.

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "experiments/definition.hpp"
#include "experiments/success_chart.hpp"
#include "experiments/trial.hpp"

namespace gv2r::exp {

struct RecordSource {
  std::string name;  // for messages, e.g. "shard-0/trials.csv"
  std::vector<TrialRecord> records;
};

/// All records, each trial identity once. Duplicates whose deterministic fields (everything
/// but the timings, see trials_csv.hpp) agree collapse to the first seen; duplicates that
/// disagree are an error: core::InputError "trial <id> differs between <a> and <b> (column
/// '<c>': '<x>' vs '<y>')" ("appears twice in <a> with different results" when both come from
/// the same source). Order: first appearance.
std::vector<TrialRecord> combine_trial_records(const std::vector<RecordSource>& sources);

struct MergeSummary {
  int inputs = 0;
  int rows_read = 0;
  int rows_written = 0;
  int planned = 0;  // trials the definition plans
};

/// Merges finished (or partial) runs of one definition: every input folder must hold
/// trials.csv and definition.yaml, the definitions must be identical and so must the resolved
/// variant configs (config/<variant>.yaml, apart from the `experiments` section). Writes
/// `out`/trials.csv (sorted in definition order), definition.yaml, config/ and the tables.
/// `out` may be one of the inputs. Throws core::InputError naming the folder or trial on any
/// mismatch.
MergeSummary merge_runs(const std::vector<std::filesystem::path>& inputs,
                        const std::filesystem::path& out, const ChartOptions& chart,
                        std::ostream& log);

}  // namespace gv2r::exp
