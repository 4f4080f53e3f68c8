#pragma once
// A definition's `paper:` reference as plain text for the Markdown tables: the paper's LaTeX
// labels ("Fig. fig:success_rate", "\ref{sec:failure_analysis}", "\label{...}") become words
// ("figure \"success rate\"", "section \"failure analysis\""), so no LaTeX label leaks into
// text meant to be read.

#include <string>

namespace gv2r::exp {

std::string plain_paper_reference(const std::string& text);

}  // namespace gv2r::exp
