#include "experiments/paper_reference.hpp"

#include <map>
#include <regex>

namespace gv2r::exp {
namespace {

std::string kind_word(const std::string& prefix) {
  static const std::map<std::string, std::string> words = {
      {"fig", "figure"},  {"sec", "section"},   {"tab", "table"},
      {"eq", "equation"}, {"alg", "algorithm"}, {"app", "appendix"}};
  const auto it = words.find(prefix);
  return it == words.end() ? prefix : it->second;
}

std::string words_of(std::string key) {
  for (char& c : key)
    if (c == '_' || c == '-' || c == ':') c = ' ';
  return key;
}

}  // namespace

std::string plain_paper_reference(const std::string& text) {
  // \label{...} says nothing to a reader.
  std::string out = std::regex_replace(text, std::regex(R"(\\label\{[^}]*\})"), "");
  // [Fig.|Sec.|Table|Tab.|Eq.] [\ref{]fig:name[}] -> figure "name".
  static const std::regex reference(
      R"((?:\b(?:Figs?|Fig|Sec|Secs|Table|Tab|Eq|Alg|App)\.?\s*)?(?:\\(?:auto|c|C)?ref\{)?\b(fig|sec|tab|eq|alg|app):([A-Za-z0-9_:\-]+)\}?)");
  std::string result;
  auto begin = std::sregex_iterator(out.begin(), out.end(), reference);
  std::size_t last = 0;
  for (auto it = begin; it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    result += out.substr(last, static_cast<std::size_t>(m.position(0)) - last);
    result += kind_word(m[1].str()) + " \"" + words_of(m[2].str()) + "\"";
    last = static_cast<std::size_t>(m.position(0) + m.length(0));
  }
  result += out.substr(last);
  // A \ref{...} of another kind: its content alone.
  return std::regex_replace(result, std::regex(R"(\\(?:auto|c|C)?ref\{([^}]*)\})"), "$1");
}

}  // namespace gv2r::exp
