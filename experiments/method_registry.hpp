#pragma once
// Methods an experiment definition may name, each with the function that runs one trial.
// The real methods (genvid2robot, rigvid_style, novaflow_style, rekep_style) are registered
// by the code that implements them; the registry ships with one built-in, `null_method`.

#include <string>
#include <vector>

#include "experiments/trial.hpp"

namespace gv2r::exp {

struct Method {
  std::string name;         // as written in definitions: lower_snake_case
  std::string description;  // one line, shown in errors and --help
  TrialFunction run;        // must be reentrant (see TrialFunction)
};

class MethodRegistry {
 public:
  /// An empty registry (tests build their own with fake methods).
  MethodRegistry() = default;

  /// Adds a method. Throws std::logic_error on an empty name, a missing function or a name
  /// already registered (a programming error, not user input).
  void add(Method method);
  /// Nullptr when not registered.
  const Method* find(const std::string& name) const;
  /// Throws core::InputError "<where>: unknown method '<name>' (registered: a, b)".
  const Method& get(const std::string& name, const std::string& where) const;
  /// Registered names, sorted.
  std::vector<std::string> names() const;

  /// The process-wide registry the `experiment` command uses. It always holds `null_method`.
  /// Register real methods before the command runs, e.g. from apps/genvid2robot/ (a file
  /// linked into the binary; a registration in a static library's otherwise unreferenced
  /// object file would be dropped by the linker):
  ///   static const bool kRegistered = gv2r::exp::register_method({"genvid2robot", "...", fn});
  static MethodRegistry& global();

 private:
  std::vector<Method> methods_;
};

/// MethodRegistry::global().add(method); returns true (for static registration).
bool register_method(Method method);

/// Name of the built-in dry-run method.
inline constexpr const char* kNullMethodName = "null_method";
/// The built-in dry-run / test method: runs nothing and records every trial as failed with
/// core::TrialFailure::not_run. It exists so that definitions, the runner, resume, shards, merge
/// and tables can be exercised end to end (and in CLI tests) without the twin. Never a result.
Method make_null_method();

}  // namespace gv2r::exp
