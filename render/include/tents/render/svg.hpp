#pragma once
// A small SVG text builder: elements are appended to a string as they are drawn, with
// coordinates rounded to 0.1 px (a picture needs no more, and it keeps files small) and
// text escaped. No dependency beyond the standard library.

#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tents::render {

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

// Attributes as (name, value) pairs, written in order; values are escaped.
using Attributes = std::vector<std::pair<std::string, std::string>>;

class Svg {
 public:
  // width x height pixels; the viewBox is the same rectangle, so the picture scales.
  Svg(double width, double height);

  void open_group(const Attributes& attributes = {});
  void close_group();
  void line(Point2 a, Point2 b, const Attributes& attributes = {});
  void polygon(std::initializer_list<Point2> points, const Attributes& attributes = {});
  void polygon(const std::vector<Point2>& points, const Attributes& attributes = {});
  void rect(double x, double y, double width, double height, const Attributes& attributes = {});
  void circle(Point2 centre, double radius, const Attributes& attributes = {});
  // `text` is escaped; anchor: start, middle or end.
  void text(Point2 at, std::string_view text, const Attributes& attributes = {});
  // A linear gradient through `stops` colours, evenly spaced: left to right, or top to
  // bottom when `vertical`.
  void linear_gradient(const std::string& id, const std::vector<std::string>& stops,
                       bool vertical = false);
  // Appended as is (for a comment, or a <title>): the caller escapes.
  void raw(std::string_view markup);

  // The finished document (closes the root element); open groups are closed first.
  std::string finish();
  std::size_t size() const { return body_.size(); }

 private:
  void attributes(const Attributes& attributes);
  void points(const Point2* begin, const Point2* end);

  double width_;
  double height_;
  std::string defs_;
  std::string body_;
  int open_groups_ = 0;
};

// The number rounded to 0.1 (trailing ".0" dropped), as SVG coordinates are written.
std::string coordinate(double value);
// XML character escaping of text and attribute values.
std::string escaped(std::string_view text);

}  // namespace tents::render
