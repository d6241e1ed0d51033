#include "tents/render/frame.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tents/render/colours.hpp"

namespace tents::render {
namespace {

constexpr const char* kInk = "#222222";
constexpr double kFont = 14.0;

double nice_step(double span, int target) {
  const double raw = span / std::max(1, target);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double fraction = raw / power;
  const double nice = fraction < 1.5 ? 1.0 : fraction < 3.5 ? 2.0 : fraction < 7.5 ? 5.0 : 10.0;
  return nice * power;
}

std::string font(double size) {
  return coordinate(size);
}

}  // namespace

Range padded(Range range) {
  if (!(range.hi > range.lo)) {
    const double pad = range.lo == 0.0 ? 0.5 : std::fabs(range.lo) / 2;
    return {range.lo - pad, range.hi + pad};
  }
  return range;
}

std::vector<double> nice_ticks(Range range, int target) {
  range = padded(range);
  const double step = nice_step(range.span(), target);
  std::vector<double> ticks;
  const double first = std::ceil(range.lo / step - 1e-9) * step;
  for (int i = 0; i < 100; ++i) {
    const double t = first + i * step;
    if (t > range.hi + step * 1e-9) break;
    ticks.push_back(std::fabs(t) < step * 1e-9 ? 0.0 : t);
  }
  return ticks;
}

std::string tick_label(double value, double step) {
  int decimals = 0;
  if (step > 0 && step < 1)
    decimals = std::min(12, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

Box equal_aspect(const Box& outer, Range u, Range v) {
  const double scale = std::min(outer.width / u.span(), outer.height / v.span());
  Box box = outer;
  box.width = u.span() * scale;
  box.height = v.span() * scale;
  box.left = outer.left + (outer.width - box.width) / 2;
  box.top = outer.top + (outer.height - box.height) / 2;
  return box;
}

void draw_axes(Svg& svg, const PlotMap& map, const std::string& u_name, const std::string& v_name) {
  svg.open_group({{"id", "axes"}, {"stroke", kInk}, {"fill", kInk}, {"font-size", font(kFont)}});
  const Box& b = map.box;
  svg.line({b.left, b.bottom()}, {b.right(), b.bottom()}, {{"stroke-width", "1.5"}});
  svg.line({b.left, b.top}, {b.left, b.bottom()}, {{"stroke-width", "1.5"}});
  const std::vector<double> u_ticks =
      nice_ticks(map.u, std::max(2, static_cast<int>(b.width / 110)));
  const double u_step = u_ticks.size() > 1 ? u_ticks[1] - u_ticks[0] : 1.0;
  for (const double t : u_ticks) {
    const Point2 p = map(t, map.v.lo);
    svg.line({p.x, b.bottom()}, {p.x, b.bottom() + 6});
    svg.text({p.x, b.bottom() + 22}, tick_label(t, u_step),
             {{"text-anchor", "middle"}, {"stroke", "none"}});
  }
  const std::vector<double> v_ticks =
      nice_ticks(map.v, std::max(2, static_cast<int>(b.height / 70)));
  const double v_step = v_ticks.size() > 1 ? v_ticks[1] - v_ticks[0] : 1.0;
  for (const double t : v_ticks) {
    const Point2 p = map(map.u.lo, t);
    svg.line({b.left - 6, p.y}, {b.left, p.y});
    svg.text({b.left - 10, p.y + 5}, tick_label(t, v_step),
             {{"text-anchor", "end"}, {"stroke", "none"}});
  }
  svg.text({b.left + b.width / 2, b.bottom() + 44}, u_name,
           {{"text-anchor", "middle"},
            {"stroke", "none"},
            {"font-size", font(kFont + 2)},
            {"font-style", "italic"}});
  const Point2 v_at{b.left - 52, b.top + b.height / 2};
  svg.text(v_at, v_name,
           {{"text-anchor", "middle"},
            {"stroke", "none"},
            {"font-size", font(kFont + 2)},
            {"font-style", "italic"},
            {"transform", "rotate(-90 " + coordinate(v_at.x) + " " + coordinate(v_at.y) + ")"}});
  svg.close_group();
}

void draw_title(Svg& svg, double width, const std::string& title) {
  svg.open_group({{"id", "title"}});
  svg.text({width / 2, 30}, title,
           {{"text-anchor", "middle"},
            {"font-size", font(kFont + 5)},
            {"fill", kInk},
            {"font-weight", "bold"}});
  svg.close_group();
}

void draw_caption(Svg& svg, double left, double top, const std::vector<std::string>& lines) {
  svg.open_group({{"id", "caption"}, {"font-size", font(kFont - 1)}, {"fill", "#444444"}});
  for (std::size_t i = 0; i < lines.size(); ++i) svg.text({left, top + 18.0 * i}, lines[i]);
  svg.close_group();
}

void draw_scale_bar(Svg& svg, double left, double top, double pixels_per_unit, double span,
                    const std::string& unit_name) {
  // The largest round length that fits in 140 px, at most a third of the span.
  double length = nice_step(std::min(span / 3, 140.0 / pixels_per_unit), 1);
  while (length * pixels_per_unit > 140.0) length /= 2;
  const double px = length * pixels_per_unit;
  svg.open_group({{"id", "scale"}, {"stroke", kInk}, {"fill", kInk}, {"font-size", font(kFont)}});
  svg.text({left, top}, "scale", {{"stroke", "none"}, {"font-weight", "bold"}});
  const double y = top + 16;
  svg.line({left, y}, {left + px, y}, {{"stroke-width", "3"}});
  svg.line({left, y - 6}, {left, y + 6}, {{"stroke-width", "1.5"}});
  svg.line({left + px, y - 6}, {left + px, y + 6}, {{"stroke-width", "1.5"}});
  svg.text({left + px + 8, y + 5}, tick_label(length, length) + " " + unit_name,
           {{"stroke", "none"}});
  svg.close_group();
}

Legend::Legend(Svg& svg, double left, double top) : svg_(svg), left_(left), y_(top) {
  svg_.open_group({{"id", "legend"}, {"font-size", font(kFont)}, {"fill", kInk}});
}

Legend::~Legend() {
  svg_.close_group();
}

void Legend::heading(const std::string& text) {
  svg_.text({left_, y_ + 14}, text, {{"font-weight", "bold"}});
  y_ += 24;
}

void Legend::ramp(Range range, bool integers) {
  range = padded(range);
  const std::string id = "ramp" + std::to_string(ramps_++);
  // Vertical: the gradient runs from the top (hi) to the bottom (lo).
  std::vector<std::string> stops = ramp_stops(11);
  std::reverse(stops.begin(), stops.end());
  svg_.linear_gradient(id, stops, true);
  const double height = 180;
  const double bar = 22;
  svg_.raw("<rect x=\"" + coordinate(left_) + "\" y=\"" + coordinate(y_) + "\" width=\"" +
           coordinate(bar) + "\" height=\"" + coordinate(height) + "\" fill=\"url(#" + id +
           ")\" stroke=\"#222222\" stroke-width=\"1\" "
           "class=\"colour-ramp\"/>\n");
  std::vector<double> ticks = nice_ticks(range, 5);
  if (integers) {
    std::vector<double> whole;
    for (const double t : ticks) {
      if (t == std::floor(t)) whole.push_back(t);
    }
    ticks = whole;
  }
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  for (const double t : ticks) {
    const double y = y_ + height - (t - range.lo) / range.span() * height;
    svg_.line({left_ + bar, y}, {left_ + bar + 5, y}, {{"stroke", "#222222"}});
    svg_.text({left_ + bar + 9, y + 5}, tick_label(t, integers ? 1.0 : step));
  }
  y_ += height + 16;
}

void Legend::swatch(const std::string& colour, const std::string& label) {
  svg_.rect(left_, y_, 22, 16, {{"fill", colour}, {"stroke", "#222222"}, {"stroke-width", "0.8"}});
  svg_.text({left_ + 30, y_ + 13}, label);
  y_ += 22;
}

void Legend::line_sample(const Attributes& style, const std::string& label) {
  svg_.line({left_, y_ + 8}, {left_ + 22, y_ + 8}, style);
  svg_.text({left_ + 30, y_ + 13}, label);
  y_ += 22;
}

}  // namespace tents::render
