#include "experiments/report/svg_canvas.hpp"

#include <cmath>
#include <cstdio>

namespace gv2r::exp {

std::string svg_number(double value, int decimals) {
  if (!std::isfinite(value)) return "0";
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  std::string s = text;
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

namespace {

std::string stroke_attributes(const Stroke& s) {
  std::string a =
      " stroke=\"" + escape_xml(s.colour) + "\" stroke-width=\"" + svg_number(s.width) + "\"";
  if (!s.dash.empty()) a += " stroke-dasharray=\"" + escape_xml(s.dash) + "\"";
  if (s.opacity < 1.0) a += " stroke-opacity=\"" + svg_number(s.opacity) + "\"";
  return a;
}

}  // namespace

SvgCanvas::SvgCanvas(double width, double height, std::string id, std::string title)
    : width_(width), height_(height), id_(std::move(id)), title_(std::move(title)) {}

void SvgCanvas::line(double x0, double y0, double x1, double y1, const Stroke& stroke) {
  body_ += "<line x1=\"" + svg_number(x0) + "\" y1=\"" + svg_number(y0) + "\" x2=\"" +
           svg_number(x1) + "\" y2=\"" + svg_number(y1) + "\"" + stroke_attributes(stroke) + "/>\n";
}

void SvgCanvas::polyline(const std::vector<std::pair<double, double>>& points,
                         const Stroke& stroke) {
  if (points.size() < 2) return;
  std::string list;
  for (const auto& [x, y] : points) list += svg_number(x) + "," + svg_number(y) + " ";
  list.pop_back();
  body_ += "<polyline fill=\"none\" stroke-linejoin=\"round\" points=\"" + list + "\"" +
           stroke_attributes(stroke) + "/>\n";
}

void SvgCanvas::rect(double x, double y, double w, double h, const std::string& fill,
                     const Stroke* stroke, double fill_opacity) {
  body_ += "<rect x=\"" + svg_number(x) + "\" y=\"" + svg_number(y) + "\" width=\"" +
           svg_number(w) + "\" height=\"" + svg_number(h) + "\" fill=\"" + escape_xml(fill) + "\"";
  if (fill_opacity < 1.0) body_ += " fill-opacity=\"" + svg_number(fill_opacity) + "\"";
  body_ += (stroke ? stroke_attributes(*stroke) : std::string()) + "/>\n";
}

void SvgCanvas::circle(double cx, double cy, double r, const std::string& fill,
                       const Stroke* stroke) {
  body_ += "<circle cx=\"" + svg_number(cx) + "\" cy=\"" + svg_number(cy) + "\" r=\"" +
           svg_number(r) + "\" fill=\"" + escape_xml(fill) + "\"" +
           (stroke ? stroke_attributes(*stroke) : std::string()) + "/>\n";
}

void SvgCanvas::text(double x, double y, const std::string& text, double size,
                     const std::string& anchor, const std::string& colour, bool bold,
                     double rotate_deg) {
  body_ += "<text x=\"" + svg_number(x) + "\" y=\"" + svg_number(y) + "\" font-size=\"" +
           svg_number(size) + "\" text-anchor=\"" + escape_xml(anchor) + "\" fill=\"" +
           escape_xml(colour) + "\"";
  if (bold) body_ += " font-weight=\"bold\"";
  if (rotate_deg != 0.0) {
    const std::string angle = svg_number(rotate_deg);
    body_ += " transform=\"rotate(";
    body_ += angle + " " + svg_number(x) + " " + svg_number(y) + ")\"";
  }
  body_ += ">";
  body_ += escape_xml(text);
  body_ += "</text>\n";
}

void SvgCanvas::image(double x, double y, double w, double h, const std::string& href) {
  body_ += "<image x=\"" + svg_number(x) + "\" y=\"" + svg_number(y) + "\" width=\"" +
           svg_number(w) + "\" height=\"" + svg_number(h) +
           "\" preserveAspectRatio=\"none\" href=\"" + escape_xml(href) + "\"/>\n";
}

void SvgCanvas::raw(const std::string& markup) { body_ += markup; }

std::string SvgCanvas::str() const {
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\"";
  if (!id_.empty()) s += " id=\"" + escape_xml(id_) + "\"";
  s += " width=\"" + svg_number(width_) + "\" height=\"" + svg_number(height_) +
       "\" viewBox=\"0 0 " + svg_number(width_) + " " + svg_number(height_) +
       "\" font-family=\"DejaVu Sans, sans-serif\">\n";
  if (!title_.empty()) s += "<title>" + escape_xml(title_) + "</title>\n";
  return s + body_ + "</svg>\n";
}

}  // namespace gv2r::exp
