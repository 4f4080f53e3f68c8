#include "experiments/method_registry.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/common/error.hpp"

namespace gv2r::exp {

void MethodRegistry::add(Method method) {
  if (method.name.empty()) throw std::logic_error("MethodRegistry: empty method name");
  if (!method.run)
    throw std::logic_error("MethodRegistry: method '" + method.name + "' has no function");
  if (find(method.name) != nullptr)
    throw std::logic_error("MethodRegistry: method '" + method.name + "' registered twice");
  methods_.push_back(std::move(method));
}

const Method* MethodRegistry::find(const std::string& name) const {
  for (const auto& method : methods_)
    if (method.name == name) return &method;
  return nullptr;
}

const Method& MethodRegistry::get(const std::string& name, const std::string& where) const {
  if (const Method* method = find(name)) return *method;
  std::string known;
  for (const auto& n : names()) known += (known.empty() ? "" : ", ") + n;
  throw core::InputError(where + ": unknown method '" + name +
                         "' (registered: " + (known.empty() ? "none" : known) + ")");
}

std::vector<std::string> MethodRegistry::names() const {
  std::vector<std::string> result;
  for (const auto& method : methods_) result.push_back(method.name);
  std::sort(result.begin(), result.end());
  return result;
}

MethodRegistry& MethodRegistry::global() {
  static MethodRegistry* registry = [] {
    auto* r = new MethodRegistry();
    r->add(make_null_method());
    return r;
  }();
  return *registry;
}

bool register_method(Method method) {
  MethodRegistry::global().add(std::move(method));
  return true;
}

Method make_null_method() {
  return {kNullMethodName,
          "dry run / test only: executes nothing, records each trial as failed (not_run)",
          [](const TrialSpec&, const core::Config&) {
            TrialRecord record;
            record.success = false;
            record.failure = core::TrialFailure::not_run;
            return record;
          }};
}

}  // namespace gv2r::exp
