#include "tents/render/svg.hpp"

#include <cmath>
#include <cstdio>

namespace tents::render {

std::string coordinate(double value) {
  if (!std::isfinite(value)) return "0";
  double rounded = std::round(value * 10.0) / 10.0;
  if (rounded == 0.0) rounded = 0.0;  // no "-0"
  char buffer[32];
  if (rounded == std::floor(rounded)) {
    std::snprintf(buffer, sizeof buffer, "%.0f", rounded);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.1f", rounded);
  }
  return buffer;
}

std::string escaped(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        // Control characters are not allowed in XML 1.0 text.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') {
          out += '?';
        } else {
          out += c;
        }
    }
  }
  return out;
}

Svg::Svg(double width, double height) : width_(width), height_(height) {}

void Svg::attributes(const Attributes& attributes) {
  for (const auto& [name, value] : attributes) {
    body_ += ' ';
    body_ += name;
    body_ += "=\"";
    body_ += escaped(value);
    body_ += '"';
  }
}

void Svg::points(const Point2* begin, const Point2* end) {
  body_ += " points=\"";
  for (const Point2* p = begin; p != end; ++p) {
    if (p != begin) body_ += ' ';
    body_ += coordinate(p->x);
    body_ += ',';
    body_ += coordinate(p->y);
  }
  body_ += '"';
}

void Svg::open_group(const Attributes& a) {
  body_ += "<g";
  attributes(a);
  body_ += ">\n";
  ++open_groups_;
}

void Svg::close_group() {
  if (open_groups_ == 0) return;
  body_ += "</g>\n";
  --open_groups_;
}

void Svg::line(Point2 a, Point2 b, const Attributes& attrs) {
  body_ += "<line x1=\"" + coordinate(a.x) + "\" y1=\"" + coordinate(a.y) + "\" x2=\"" +
           coordinate(b.x) + "\" y2=\"" + coordinate(b.y) + "\"";
  attributes(attrs);
  body_ += "/>\n";
}

void Svg::polygon(std::initializer_list<Point2> pts, const Attributes& attrs) {
  body_ += "<polygon";
  points(pts.begin(), pts.end());
  attributes(attrs);
  body_ += "/>\n";
}

void Svg::polygon(const std::vector<Point2>& pts, const Attributes& attrs) {
  body_ += "<polygon";
  points(pts.data(), pts.data() + pts.size());
  attributes(attrs);
  body_ += "/>\n";
}

void Svg::rect(double x, double y, double width, double height, const Attributes& attrs) {
  body_ += "<rect x=\"" + coordinate(x) + "\" y=\"" + coordinate(y) + "\" width=\"" +
           coordinate(width) + "\" height=\"" + coordinate(height) + "\"";
  attributes(attrs);
  body_ += "/>\n";
}

void Svg::circle(Point2 centre, double radius, const Attributes& attrs) {
  body_ += "<circle cx=\"" + coordinate(centre.x) + "\" cy=\"" + coordinate(centre.y) + "\" r=\"" +
           coordinate(radius) + "\"";
  attributes(attrs);
  body_ += "/>\n";
}

void Svg::text(Point2 at, std::string_view content, const Attributes& attrs) {
  body_ += "<text x=\"" + coordinate(at.x) + "\" y=\"" + coordinate(at.y) + "\"";
  attributes(attrs);
  body_ += '>';
  body_ += escaped(content);
  body_ += "</text>\n";
}

void Svg::linear_gradient(const std::string& id, const std::vector<std::string>& stops,
                          bool vertical) {
  defs_ += "<linearGradient id=\"" + escaped(id) + "\" x1=\"0\" y1=\"0\" x2=\"" +
           (vertical ? "0" : "1") + "\" y2=\"" + (vertical ? "1" : "0") + "\">\n";
  for (std::size_t i = 0; i < stops.size(); ++i) {
    const double offset = stops.size() == 1 ? 0.0 : 100.0 * i / (stops.size() - 1);
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.1f%%", offset);
    defs_ +=
        "<stop offset=\"" + std::string(buffer) + "\" stop-color=\"" + escaped(stops[i]) + "\"/>\n";
  }
  defs_ += "</linearGradient>\n";
}

void Svg::raw(std::string_view markup) {
  body_ += markup;
}

std::string Svg::finish() {
  while (open_groups_ > 0) close_group();
  const std::string w = coordinate(width_);
  const std::string h = coordinate(height_);
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
      w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h +
      "\" font-family=\"DejaVu Sans, Arial, Helvetica, sans-serif\">\n";
  if (!defs_.empty()) out += "<defs>\n" + defs_ + "</defs>\n";
  out += body_;
  out += "</svg>\n";
  return out;
}

}  // namespace tents::render
