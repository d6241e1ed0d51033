#pragma once
// What every picture has around its drawing: a title, axes with ticks and labels, a
// legend (colour ramp or swatches, line styles), a scale bar and a caption. Each goes into
// its own <g id="..."> (title, axes, legend, scale, caption) so that tests and readers can
// find it.

#include <string>
#include <vector>

#include "tents/render/svg.hpp"

namespace tents::render {

struct Range {
  double lo = 0.0;
  double hi = 1.0;
  double span() const { return hi - lo; }
};

// The range widened to a positive span (a flat range gets +-0.5, or +-|lo|/2).
Range padded(Range range);
// Round tick values (1, 2 or 5 times a power of ten) inside [lo, hi], about `target` many.
std::vector<double> nice_ticks(Range range, int target);
// The tick's label with as many decimals as the step between ticks needs.
std::string tick_label(double value, double step);

struct Box {
  double left = 0.0;
  double top = 0.0;
  double width = 1.0;
  double height = 1.0;
  double right() const { return left + width; }
  double bottom() const { return top + height; }
};

// A linear map from data (horizontal u, vertical v, v upwards) to the pixel box.
struct PlotMap {
  Box box;
  Range u, v;
  Point2 operator()(double x, double y) const {
    return {box.left + (x - u.lo) / u.span() * box.width,
            box.bottom() - (y - v.lo) / v.span() * box.height};
  }
};

// The box inside `outer` for data ranges u, v drawn to the same scale on both axes (the
// box shrinks along one axis, centred).
Box equal_aspect(const Box& outer, Range u, Range v);

// Axes on the box's left and bottom edges, with ticks, labels and the axis names.
void draw_axes(Svg& svg, const PlotMap& map, const std::string& u_name, const std::string& v_name);

void draw_title(Svg& svg, double width, const std::string& title);
// Up to a few lines of small text under the drawing.
void draw_caption(Svg& svg, double left, double top, const std::vector<std::string>& lines);
// A bar of `length` data units (a round number near a fifth of the span) drawn
// `pixels_per_unit` px per unit at (left, top), with its label.
void draw_scale_bar(Svg& svg, double left, double top, double pixels_per_unit, double span,
                    const std::string& unit_name);

// The legend: a column of entries at (left, top), going down.
class Legend {
 public:
  Legend(Svg& svg, double left, double top);
  ~Legend();
  void heading(const std::string& text);
  // A vertical colour ramp from `range.lo` (bottom) to `range.hi` (top), with ticks.
  void ramp(Range range, bool integers);
  // One swatch per level, for few discrete values.
  void swatch(const std::string& colour, const std::string& label);
  void line_sample(const Attributes& style, const std::string& label);
  void gap(double pixels) { y_ += pixels; }
  double y() const { return y_; }

 private:
  Svg& svg_;
  double left_;
  double y_;
  int ramps_ = 0;
};

}  // namespace tents::render
