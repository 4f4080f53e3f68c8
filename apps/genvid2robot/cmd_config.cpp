// `genvid2robot config`: prints the resolved configuration (defaults + --config + --set), one
// resolved value (--get KEY) or the documentation of a key in default.yaml (--doc KEY).

#include <iostream>

#include "apps/genvid2robot/command_registry.hpp"
#include "core/common/error.hpp"
#include "core/config/config_schema.hpp"

namespace gv2r::app {
namespace {

struct ConfigArguments {
  ConfigOptions config;
  std::string get_key;
  std::string doc_key;
};

void require_known_key(const core::Config& defaults, const std::string& key) {
  core::require_input(defaults.has(key), "config: unknown key '" + key + "' (did you mean " +
                                             core::closest_key(key) + "?)");
}

// "verify.eps_mean_px (a number, default 5.0): epsilon_mean" and, on the next line, where the
// value comes from ("  source: the paper's value: Eq. candidate_acceptance_set ...").
void print_doc(const std::string& key) {
  const core::Config defaults;
  require_known_key(defaults, key);
  const YAML::Node value = defaults.value_at(key);
  std::string kind;
  if (!value.IsMap()) {
    const auto value_kind = core::value_kind_of(value);
    const bool listed =
        value_kind == core::ValueKind::number_list || value_kind == core::ValueKind::string_list;
    kind = core::describe_kind(value_kind, listed ? value.size() : 0) + ", ";
  }
  const std::string default_text = value.IsMap() ? "a section" : core::flow_text(value);
  std::cout << key << " (" << kind << "default " << default_text
            << "): " << core::key_comment(key).value_or("") << "\n";
  if (const auto provenance = core::key_provenance(key))
    std::cout << "  source: " << core::describe_provenance(*provenance, key) << "\n";
}

int run_config(const ConfigArguments& args) {
  if (!args.doc_key.empty()) {
    print_doc(args.doc_key);
    return 0;
  }
  const core::Config config = args.config.resolve();
  if (!args.get_key.empty()) {
    require_known_key(config, args.get_key);
    const YAML::Node value = config.value_at(args.get_key);
    if (value.IsMap()) {
      YAML::Emitter out;
      out << value;
      std::cout << out.c_str() << "\n";
    } else {
      std::cout << core::flow_text(value) << "\n";
    }
    return 0;
  }
  std::cout << config.to_yaml();
  return 0;
}

const bool kRegistered = register_command(
    {"config", [](CLI::App& app) -> std::function<int()> {
       auto* cmd = app.add_subcommand(
           "config",
           "Print the resolved configuration as YAML, after checking every value (the kind of "
           "its default in default.yaml, the accepted names of an enumeration, the ranges); "
           "exit 2 listing every problem");
       auto args = std::make_shared<ConfigArguments>();
       cmd->add_option("--get", args->get_key,
                       "Print only the resolved value of this key (e.g. verify.eps_mean_px)");
       cmd->add_option("--doc", args->doc_key,
                       "Print the kind, default value, comment and source (the paper or the "
                       "project) of this key in default.yaml");
       args->config.add_to(*cmd);
       return [args] { return run_config(*args); };
     }});

}  // namespace
}  // namespace gv2r::app
