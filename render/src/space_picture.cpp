// The space mesh picture (pictures.hpp): 1D or 2D, non-acute elements filled in orange.

#include <algorithm>
#include <limits>

#include "tents/number/error.hpp"
#include "tents/render/frame.hpp"
#include "tents/render/pictures.hpp"

namespace tents::render {
namespace {

constexpr const char* kAcute = "#d7e3f0";
constexpr const char* kNonAcute = "#f08a24";

std::string base_name(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

Range axis_range(const SpaceScene& scene, int axis) {
  Range r{std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest()};
  for (std::size_t v = 0; v * scene.n < scene.points.size(); ++v) {
    r.lo = std::min(r.lo, scene.points[v * scene.n + axis]);
    r.hi = std::max(r.hi, scene.points[v * scene.n + axis]);
  }
  if (r.lo > r.hi) r = {0.0, 1.0};
  return padded(r);
}

}  // namespace

std::string draw_space_mesh(const SpaceScene& scene, const PictureOptions& options) {
  if (scene.n != 1 && scene.n != 2) {
    throw InputError(scene.name, 0,
                     "render draws 1D and 2D space meshes, not " + std::to_string(scene.n) + "D");
  }
  const std::size_t corners = static_cast<std::size_t>(scene.n) + 1;
  const std::size_t elements = scene.simplices.size() / corners;
  if (static_cast<long>(elements) > options.max_elements) {
    throw InputError(scene.name, 0,
                     "the mesh has " + std::to_string(elements) +
                         " elements, more than --max-elements " +
                         std::to_string(options.max_elements) +
                         " (raise it: the SVG grows about 80 bytes per element)");
  }
  const long non_acute = std::count(scene.non_acute.begin(), scene.non_acute.end(), 1);
  const double width = options.width;
  const double height = options.height;
  Svg svg(width, height);
  svg.rect(0, 0, width, height, {{"fill", "white"}});
  draw_title(svg, width,
             options.title.empty()
                 ? base_name(scene.name) + ": space mesh, non-acute elements marked"
                 : options.title);
  const Box outer{96, 56, width - 96 - 250, height - 56 - 118};
  const Range x = axis_range(scene, 0);
  const Range y =
      scene.n == 2 ? axis_range(scene, 1) : Range{-0.5 * x.span() / 10, 0.5 * x.span() / 10};
  const Box box = scene.n == 2
                      ? equal_aspect(outer, x, y)
                      : Box{outer.left, outer.top + outer.height / 2 - 40, outer.width, 80};
  const PlotMap map{box, x, y};
  const auto at = [&](std::size_t v) {
    return scene.n == 2 ? map(scene.points[v * 2], scene.points[v * 2 + 1])
                        : map(scene.points[v], 0.0);
  };
  svg.open_group({{"id", "elements"},
                  {"stroke", "#333333"},
                  {"stroke-width", "0.8"},
                  {"stroke-linejoin", "round"}});
  for (std::size_t e = 0; e < elements; ++e) {
    const bool bad = e < scene.non_acute.size() && scene.non_acute[e] != 0;
    if (scene.n == 2) {
      std::vector<Point2> points;
      for (std::size_t i = 0; i < 3; ++i)
        points.push_back(at(static_cast<std::size_t>(scene.simplices[e * 3 + i])));
      svg.polygon(points,
                  {{"fill", bad ? kNonAcute : kAcute}, {"class", bad ? "non-acute" : "acute"}});
    } else {
      const Point2 a = at(static_cast<std::size_t>(scene.simplices[e * 2]));
      const Point2 b = at(static_cast<std::size_t>(scene.simplices[e * 2 + 1]));
      svg.line(a, b, {{"stroke-width", "4"}, {"stroke", kAcute}, {"class", "acute"}});
    }
  }
  svg.close_group();
  if (scene.n == 1) {
    svg.open_group({{"id", "vertices"}, {"fill", "#333333"}});
    for (std::size_t v = 0; v < scene.points.size(); ++v) svg.circle(at(v), 3);
    svg.close_group();
  }
  draw_axes(svg, map, "x", scene.n == 2 ? "y" : "");
  const double legend_left = outer.right() + 36;
  {
    Legend legend(svg, legend_left, 56);
    legend.heading("elements");
    legend.swatch(kAcute,
                  "acute: " + std::to_string(elements - static_cast<std::size_t>(non_acute)));
    legend.swatch(kNonAcute, "non-acute: " + std::to_string(non_acute));
    legend.gap(14);
    draw_scale_bar(svg, legend_left, legend.y() + 8, box.width / x.span(), x.span(), "");
  }
  draw_caption(
      svg, 96, outer.bottom() + 74,
      {std::to_string(elements) + " elements, " + std::to_string(scene.points.size() / scene.n) +
           " vertices; non-acute: some dihedral angle >= 90 degrees (decided exactly)",
       "the paper's progress rule needs an acute mesh; tents pitch --mode box takes any mesh"});
  return svg.finish();
}

}  // namespace tents::render
