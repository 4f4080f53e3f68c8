#include "experiments/report/html_page.hpp"

#include "experiments/report/svg_canvas.hpp"

namespace gv2r::exp {
namespace {

const char* kStyle = R"(
body { font-family: "DejaVu Sans", sans-serif; margin: 24px auto; max-width: 1180px;
       color: #222; background: #fafafa; }
h1 { font-size: 22px; margin-bottom: 4px; }
h2 { font-size: 17px; border-bottom: 1px solid #ccc; padding-bottom: 3px; margin-top: 28px; }
section { margin-bottom: 12px; }
figure { display: inline-block; vertical-align: top; margin: 6px 10px 10px 0;
         background: #fff; border: 1px solid #ddd; padding: 4px; }
figure { max-width: 100%; box-sizing: border-box; }
figure svg { max-width: 100%; height: auto; }
figcaption { font-size: 12px; color: #555; max-width: 560px; margin-top: 3px; }
table { border-collapse: collapse; font-size: 12px; margin: 6px 0; background: #fff; }
th, td { border: 1px solid #ccc; padding: 3px 7px; text-align: left; vertical-align: top; }
th { background: #eee; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.missing { color: #8a5a00; background: #fff5dc; border-left: 4px solid #e0a000;
           padding: 6px 10px; font-size: 13px; }
.ok { color: #16702c; font-weight: bold; }
.bad { color: #b01a1a; font-weight: bold; }
.small { font-size: 12px; color: #555; }
.note { color: #8a5a00; font-size: 12px; }
.swatch { display: inline-block; width: 11px; height: 11px; border: 1px solid #555;
          vertical-align: middle; }
h3 { font-size: 14px; margin: 16px 0 4px; }
.sheet { display: flex; flex-wrap: wrap; gap: 10px; }
.card { background: #fff; border: 1px solid #ccc; padding: 6px; width: 360px; font-size: 12px; }
.card.accepted { border: 2px solid #2ca02c; }
.card.selected { border: 3px solid #1f5fbf; }
.card img { width: 174px; margin-right: 2px; }
.film { display: flex; flex-wrap: wrap; gap: 4px; }
.film figure { margin: 0; font-size: 11px; color: #555; text-align: center; }
.film img { width: 232px; display: block; }
table.terms { font-size: 11px; }
table.terms th, table.terms td { padding: 2px 4px; }
)";

}  // namespace

HtmlPage::HtmlPage(std::string title) : title_(std::move(title)) {}

void HtmlPage::section(const std::string& id, const std::string& heading) {
  if (open_section_) body_ += "</section>\n";
  body_ += "<section id=\"" + escape_xml(id) + "\"><h2>" + escape_xml(heading) + "</h2>\n";
  open_section_ = true;
}

void HtmlPage::raw(const std::string& markup) { body_ += markup; }

void HtmlPage::paragraph(const std::string& text) { body_ += "<p>" + escape_xml(text) + "</p>\n"; }

void HtmlPage::missing(const std::string& text) {
  body_ += "<p class=\"missing\">" + escape_xml(text) + "</p>\n";
}

void HtmlPage::figure(const std::string& markup, const std::string& caption) {
  body_ += "<figure>" + markup + "<figcaption>" + escape_xml(caption) + "</figcaption></figure>\n";
}

std::string HtmlPage::str() const {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" +
         escape_xml(title_) + "</title>\n<style>" + kStyle + "</style></head>\n<body>\n<h1>" +
         escape_xml(title_) + "</h1>\n" + body_ + (open_section_ ? "</section>\n" : "") +
         "</body></html>\n";
}

std::string html_table(const std::vector<std::string>& header,
                       const std::vector<std::vector<std::string>>& rows,
                       const std::string& css_class) {
  std::string t = css_class.empty() ? "<table>" : "<table class=\"" + css_class + "\">";
  t += "<tr>";
  for (const std::string& h : header) t += "<th>" + escape_xml(h) + "</th>";
  t += "</tr>\n";
  for (const auto& row : rows) {
    t += "<tr>";
    for (const std::string& cell : row) t += "<td>" + escape_xml(cell) + "</td>";
    t += "</tr>\n";
  }
  return t + "</table>\n";
}

}  // namespace gv2r::exp
