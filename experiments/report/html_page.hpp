#pragma once
// The report's HTML document: one self-contained page (inline CSS, no script, nothing
// fetched) of sections holding figures, tables and notes.

#include <string>
#include <vector>

namespace gv2r::exp {

class HtmlPage {
 public:
  explicit HtmlPage(std::string title);
  /// Starts a section with an <h2> heading; `id` is the section element's id.
  void section(const std::string& id, const std::string& heading);
  /// Markup added as is (figures, tables) to the current section.
  void raw(const std::string& markup);
  /// A paragraph of escaped text.
  void paragraph(const std::string& text);
  /// A visible note that a figure's data is missing (class "missing").
  void missing(const std::string& text);
  /// A figure: the markup (an <svg> or <img>) with an escaped caption.
  void figure(const std::string& markup, const std::string& caption);
  std::string str() const;

 private:
  std::string title_;
  std::string body_;
  bool open_section_ = false;
};

/// An HTML table: a header row and rows of cells (cells are escaped).
std::string html_table(const std::vector<std::string>& header,
                       const std::vector<std::vector<std::string>>& rows,
                       const std::string& css_class = "");

}  // namespace gv2r::exp
