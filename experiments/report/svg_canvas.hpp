#pragma once
// SVG markup of one figure, built element by element: the drawing primitives the report's
// plots and image overlays share. Coordinates are SVG user units (pixels at 1:1), y down.
// Text is escaped; numbers are written with at most two decimals.

#include <string>
#include <utility>
#include <vector>

#include "core/common/xml_escape.hpp"

namespace gv2r::exp {

using core::escape_xml;  ///< for SVG and HTML alike (core/common/xml_escape.hpp)

struct Stroke {
  Stroke(std::string colour_ = "#000", double width_ = 1.0, std::string dash_ = "",
         double opacity_ = 1.0)
      : colour(std::move(colour_)), width(width_), dash(std::move(dash_)), opacity(opacity_) {}
  std::string colour;
  double width;
  std::string dash;  ///< stroke-dasharray, e.g. "4 3"; empty = solid
  double opacity;
};

class SvgCanvas {
 public:
  /// `id` becomes the <svg> element's id (may be empty); `title` its <title> (tooltip, a11y).
  SvgCanvas(double width, double height, std::string id = "", std::string title = "");

  double width() const { return width_; }
  double height() const { return height_; }

  void line(double x0, double y0, double x1, double y1, const Stroke& stroke);
  /// An open polyline through the points (nothing for fewer than two).
  void polyline(const std::vector<std::pair<double, double>>& points, const Stroke& stroke);
  void rect(double x, double y, double w, double h, const std::string& fill,
            const Stroke* stroke = nullptr, double fill_opacity = 1.0);
  void circle(double cx, double cy, double r, const std::string& fill,
              const Stroke* stroke = nullptr);
  /// anchor: "start" | "middle" | "end". `rotate_deg` turns the text about (x, y).
  void text(double x, double y, const std::string& text, double size = 12.0,
            const std::string& anchor = "start", const std::string& colour = "#222",
            bool bold = false, double rotate_deg = 0.0);
  /// An embedded raster image (a data: URI, e.g. png_data_uri()).
  void image(double x, double y, double w, double h, const std::string& href);
  /// Element markup added as is (the caller escapes).
  void raw(const std::string& markup);

  /// The whole <svg> element.
  std::string str() const;

 private:
  double width_, height_;
  std::string id_, title_;
  std::string body_;
};

/// A number with at most `decimals` decimals and no trailing zeros ("3", "2.5", "-0.25").
std::string svg_number(double value, int decimals = 2);

}  // namespace gv2r::exp
