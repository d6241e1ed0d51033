// The 1D x TIME and 2D x TIME pictures (pictures.hpp).

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "tents/number/error.hpp"
#include "tents/render/colours.hpp"
#include "tents/render/frame.hpp"
#include "tents/render/pictures.hpp"

namespace tents::render {
namespace {

constexpr double kMarginLeft = 96;
constexpr double kMarginTop = 56;
constexpr double kLegendWidth = 250;
constexpr double kMarginBottom = 118;
constexpr const char* kNonCausal = "#d62020";

std::string base_name(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string colour_by_name(ColourBy by) {
  switch (by) {
    case ColourBy::level:
      return "level";
    case ColourBy::time:
      return "time";
    case ColourBy::tent:
      return "tent";
    case ColourBy::group:
      return "group";
  }
  return "level";
}

// What a simplex (or an edge) is coloured by, and the legend that explains it.
class Colouring {
 public:
  Colouring(const SlabScene& scene, ColourBy by) : scene_(scene), by_(by) {
    if (by == ColourBy::tent && scene.tent.empty()) {
      throw InputError(scene.name, 0,
                       "--color-by tent: the file has no tent ids (a .stm 'tents' section or "
                       ".vtu 'tent' cell data); use level, time or group");
    }
    const int n = scene.n;
    for (std::size_t v = 0; v * (n + 1) < scene.points.size(); ++v) {
      const double t = scene.points[v * (n + 1) + n];
      time_.lo = std::min(time_.lo, t);
      time_.hi = std::max(time_.hi, t);
    }
    for (const int l : scene.level) max_level_ = std::max(max_level_, l);
  }

  Range time_range() const { return padded(time_); }
  int max_level() const { return max_level_; }

  // The colour of a value: a level, a time, or an id.
  std::string of_level(int level) const {
    if (level < 0) return "#999999";  // on or after a cycle: no level
    return ramp_colour(max_level_ > 0 ? static_cast<double>(level) / max_level_ : 0.0);
  }
  std::string of_time(double t) const {
    const Range r = time_range();
    return ramp_colour((t - r.lo) / r.span());
  }
  std::string of_simplex(std::size_t s, double mean_time) const {
    switch (by_) {
      case ColourBy::level:
        return of_level(scene_.level[s]);
      case ColourBy::time:
        return of_time(mean_time);
      case ColourBy::tent:
        return category_colour(scene_.tent[s]);
      case ColourBy::group:
        return category_colour(scene_.group[s]);
    }
    return "#999999";
  }

  void legend(Legend& legend) const {
    switch (by_) {
      case ColourBy::level:
        legend.heading("level (certifier)");
        if (max_level_ <= 11) {
          for (int l = max_level_; l >= 0; --l) legend.swatch(of_level(l), std::to_string(l));
        } else {
          legend.ramp({0.0, static_cast<double>(max_level_)}, true);
        }
        break;
      case ColourBy::time:
        legend.heading("time t");
        legend.ramp(time_range(), false);
        break;
      case ColourBy::tent:
      case ColourBy::group:
        legend.heading(by_ == ColourBy::tent ? "tent id mod 10" : "group id mod 10");
        for (int i = 0; i < 10; ++i) legend.swatch(category_colour(i), std::to_string(i));
        break;
    }
  }

 private:
  const SlabScene& scene_;
  ColourBy by_;
  Range time_{std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest()};
  int max_level_ = 0;
};

// The smallest stride s such that the simplices of the levels l with l % s == 0 have at
// most `budget` elements (`per_level[l]` each); 1 when everything fits.
int level_stride(const std::vector<long>& per_level, long budget) {
  for (int s = 1; s <= static_cast<int>(per_level.size()); ++s) {
    long total = 0;
    for (std::size_t l = 0; l < per_level.size(); l += static_cast<std::size_t>(s))
      total += per_level[l];
    if (total <= budget) return s;
  }
  return std::max<int>(1, static_cast<int>(per_level.size()) + 1);
}

std::string count_text(long count, const char* one, const char* many) {
  return std::to_string(count) + " " + (count == 1 ? one : many);
}

std::string facts_line(const SlabScene& scene) {
  std::ostringstream line;
  line << "certifier (exact): " << (scene.certified ? "CERTIFIED" : "NOT CERTIFIED") << ", "
       << scene.levels << " levels, " << scene.groups << " groups, k = " << scene.k << ", "
       << scene.noncausal_count << " non-causal interior faces";
  return line.str();
}

Range coordinate_range(const SlabScene& scene, int axis) {
  Range r{std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest()};
  const int n = scene.n;
  for (std::size_t v = 0; v * (n + 1) < scene.points.size(); ++v) {
    r.lo = std::min(r.lo, scene.points[v * (n + 1) + axis]);
    r.hi = std::max(r.hi, scene.points[v * (n + 1) + axis]);
  }
  if (r.lo > r.hi) r = {0.0, 1.0};
  return padded(r);
}

std::string draw_1d(const SlabScene& scene, const PictureOptions& options) {
  const Colouring colouring(scene, options.colour_by);
  const double width = options.width;
  const double height = options.height;
  Svg svg(width, height);
  svg.rect(0, 0, width, height, {{"fill", "white"}});
  draw_title(svg, width,
             options.title.empty() ? base_name(scene.name) + ": 1D x TIME, coloured by " +
                                         colour_by_name(options.colour_by)
                                   : options.title);
  const Box box{kMarginLeft, kMarginTop, width - kMarginLeft - kLegendWidth,
                height - kMarginTop - kMarginBottom};
  const PlotMap map{box, coordinate_range(scene, 0), coordinate_range(scene, 1)};

  const std::size_t simplices = scene.simplices.size() / 3;
  std::vector<long> per_level(static_cast<std::size_t>(colouring.max_level()) + 1, 0);
  for (const int l : scene.level) per_level[static_cast<std::size_t>(std::max(l, 0))] += 1;
  const int stride = level_stride(per_level, options.max_elements);
  const auto drawn = [&](std::size_t s) {
    return stride == 1 || std::max(scene.level[s], 0) % stride == 0;
  };

  svg.open_group({{"id", "simplices"},
                  {"stroke", "#5a5a5a"},
                  {"stroke-width", "0.6"},
                  {"stroke-linejoin", "round"}});
  long polygons = 0;
  for (std::size_t s = 0; s < simplices; ++s) {
    if (!drawn(s)) continue;
    std::vector<Point2> corners;
    double mean_time = 0.0;
    for (int i = 0; i < 3; ++i) {
      const auto v = static_cast<std::size_t>(scene.simplices[s * 3 + i]);
      corners.push_back(map(scene.points[v * 2], scene.points[v * 2 + 1]));
      mean_time += scene.points[v * 2 + 1] / 3;
    }
    svg.polygon(corners, {{"fill", colouring.of_simplex(s, mean_time)}});
    ++polygons;
  }
  svg.close_group();

  long dashed = 0;
  if (scene.noncausal_known) {
    svg.open_group({{"id", "noncausal"},
                    {"stroke", kNonCausal},
                    {"stroke-width", "2"},
                    {"stroke-dasharray", "6 4"},
                    {"stroke-linecap", "round"}});
    for (std::size_t f = 0; f + 1 < scene.noncausal_faces.size(); f += 2) {
      // Thinned by levels: an edge goes with the triangle it was found in.
      if (f / 2 < scene.noncausal_simplex.size() &&
          !drawn(static_cast<std::size_t>(scene.noncausal_simplex[f / 2]))) {
        continue;
      }
      const auto a = static_cast<std::size_t>(scene.noncausal_faces[f]);
      const auto b = static_cast<std::size_t>(scene.noncausal_faces[f + 1]);
      svg.line(map(scene.points[a * 2], scene.points[a * 2 + 1]),
               map(scene.points[b * 2], scene.points[b * 2 + 1]));
      ++dashed;
    }
    svg.close_group();
  }
  draw_axes(svg, map, "x (space)", "t (time)");

  const double legend_left = box.right() + 36;
  {
    Legend legend(svg, legend_left, kMarginTop);
    colouring.legend(legend);
    legend.gap(10);
    legend.heading("edges");
    legend.line_sample({{"stroke", "#5a5a5a"}, {"stroke-width", "1"}}, "triangle edge");
    if (scene.noncausal_known) {
      legend.line_sample(
          {{"stroke", kNonCausal}, {"stroke-width", "2"}, {"stroke-dasharray", "6 4"}},
          "non-causal interior edge");
    }
    legend.gap(14);
    draw_scale_bar(svg, legend_left, legend.y() + 8, box.width / map.u.span(), map.u.span(),
                   "in x");
  }
  std::vector<std::string> caption{
      count_text(static_cast<long>(simplices), "triangle", "triangles") +
          (stride > 1 ? " (" + std::to_string(polygons) + " drawn: every " +
                            std::to_string(stride) + "th level)"
                      : "") +
          ", " + count_text(static_cast<long>(scene.points.size() / 2), "vertex", "vertices") +
          (scene.noncausal_known
               ? ", " + std::to_string(dashed) + " non-causal interior edges dashed"
               : ""),
      facts_line(scene)};
  draw_caption(svg, kMarginLeft, box.bottom() + 74, caption);
  return svg.finish();
}

// The oblique projection: y recedes up and to the right, t is vertical.
struct Oblique {
  double left, bottom, s, q;  // origin in px, px per space unit, px per time unit
  Range x, y, t;
  static constexpr double a = 0.5 * 0.8660254037844386;  // 0.5 cos 30 degrees
  static constexpr double b = 0.5 * 0.5;                 // 0.5 sin 30 degrees
  Point2 operator()(double px, double py, double pt) const {
    return {left + s * ((px - x.lo) + a * (py - y.lo)),
            bottom - q * (pt - t.lo) - s * b * (py - y.lo)};
  }
};

void oblique_axes(Svg& svg, const Oblique& p) {
  svg.open_group({{"id", "axes"}, {"stroke", "#222222"}, {"fill", "#222222"}, {"font-size", "14"}});
  const auto axis = [&](int which) {
    const Range r = which == 0 ? p.x : which == 1 ? p.y : p.t;
    const auto at = [&](double value) {
      // y recedes from the front right corner, so that its labels stay clear of t's.
      return which == 0   ? p(value, p.y.lo, p.t.lo)
             : which == 1 ? p(p.x.hi, value, p.t.lo)
                          : p(p.x.lo, p.y.lo, value);
    };
    svg.line(at(r.lo), at(r.hi), {{"stroke-width", "1.5"}});
    const double pixels = std::hypot(at(r.hi).x - at(r.lo).x, at(r.hi).y - at(r.lo).y);
    const std::vector<double> ticks = nice_ticks(r, std::max(2, static_cast<int>(pixels / 90)));
    const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
    for (const double value : ticks) {
      const Point2 q = at(value);
      if (which == 0) {
        svg.line(q, {q.x, q.y + 6});
        svg.text({q.x, q.y + 22}, tick_label(value, step),
                 {{"text-anchor", "middle"}, {"stroke", "none"}});
      } else if (which == 1) {
        svg.line(q, {q.x + 6, q.y});
        svg.text({q.x + 10, q.y + 5}, tick_label(value, step),
                 {{"text-anchor", "start"}, {"stroke", "none"}});
      } else {
        svg.line({q.x - 6, q.y}, q);
        svg.text({q.x - 10, q.y + 5}, tick_label(value, step),
                 {{"text-anchor", "end"}, {"stroke", "none"}});
      }
    }
    const Point2 end = at(r.hi);
    const char* name = which == 0 ? "x" : which == 1 ? "y" : "t";
    const Point2 middle = at((r.lo + r.hi) / 2);
    const Point2 label = which == 0   ? Point2{middle.x, middle.y + 44}
                         : which == 1 ? Point2{end.x + 14, end.y - 10}
                                      : Point2{end.x, end.y - 12};
    svg.text(label, name,
             {{"text-anchor", "middle"},
              {"stroke", "none"},
              {"font-size", "17"},
              {"font-style", "italic"},
              {"font-weight", "bold"}});
  };
  for (int which = 0; which < 3; ++which) axis(which);
  svg.close_group();
}

// A triangle of a front: its vertices and the front's level.
struct FrontTriangle {
  std::array<int, 3> v;
  int level;
};

// The fronts after `levels` (ascending): for each L, the upper boundary of R_L, the
// tetrahedra of level <= L, with the slab's bottom: the faces of R_L whose other side is
// not in R_L and that have their tetrahedron below them, and the bottom faces R_L does not
// cover. Which side is below is read in doubles: it only places a
// triangle in the picture, it decides nothing.
std::vector<FrontTriangle> fronts(const SlabScene& scene, const std::vector<int>& levels) {
  const std::size_t tets = scene.simplices.size() / 4;
  std::map<std::array<int, 3>, std::array<long, 2>> across;
  for (std::size_t s = 0; s < tets; ++s) {
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> key{};
      int k = 0;
      for (int i = 0; i < 4; ++i) {
        if (i != skip) key[static_cast<std::size_t>(k++)] = scene.simplices[s * 4 + i];
      }
      std::sort(key.begin(), key.end());
      auto [it, fresh] = across.emplace(key, std::array<long, 2>{static_cast<long>(s), -1});
      if (!fresh) it->second[1] = static_cast<long>(s);
    }
  }
  const auto at = [&](int v, int axis) {
    return scene.points[static_cast<std::size_t>(v) * 3 + axis];
  };
  const auto in = [&](long s, int level) {
    return s >= 0 && scene.level[static_cast<std::size_t>(s)] >= 0 &&
           scene.level[static_cast<std::size_t>(s)] <= level;
  };
  std::vector<FrontTriangle> out;
  for (const int level : levels) {
    for (const auto& [key, sides] : across) {
      for (int side = 0; side < 2; ++side) {
        const long s = sides[static_cast<std::size_t>(side)];
        const long other = sides[static_cast<std::size_t>(1 - side)];
        // Below the face: s in R_L; or s above a face on the slab's bottom that no
        // tetrahedron of R_L covers yet (the front has not moved there).
        const bool bottom = other < 0 && !in(s, level);
        if (!bottom && (!in(s, level) || in(other, level))) continue;
        int opposite = -1;
        for (int i = 0; i < 4; ++i) {
          const int v = scene.simplices[static_cast<std::size_t>(s) * 4 + i];
          if (v != key[0] && v != key[1] && v != key[2]) opposite = v;
        }
        const double a = at(key[1], 0) - at(key[0], 0), b = at(key[1], 1) - at(key[0], 1);
        const double c = at(key[2], 0) - at(key[0], 0), d = at(key[2], 1) - at(key[0], 1);
        const double det = a * d - b * c;
        if (det == 0.0 || opposite < 0) continue;  // vertical: a tent pole or the domain's side
        const double r = at(key[1], 2) - at(key[0], 2), q = at(key[2], 2) - at(key[0], 2);
        const double gx = (d * r - b * q) / det, gy = (a * q - c * r) / det;
        const double plane = at(key[0], 2) + gx * (at(opposite, 0) - at(key[0], 0)) +
                             gy * (at(opposite, 1) - at(key[0], 1));
        if (bottom ? at(opposite, 2) > plane : at(opposite, 2) < plane) {
          out.push_back({key, level});
        }
      }
    }
  }
  return out;
}

std::string draw_2d(const SlabScene& scene, const PictureOptions& options) {
  const Colouring colouring(scene, options.colour_by);
  const double width = options.width;
  const double height = options.height;
  Svg svg(width, height);
  svg.rect(0, 0, width, height, {{"fill", "white"}});
  draw_title(svg, width,
             options.title.empty()
                 ? base_name(scene.name) + ": 2D x TIME, oblique projection, coloured by " +
                       colour_by_name(options.colour_by)
                 : options.title);
  const Range x = coordinate_range(scene, 0), y = coordinate_range(scene, 1),
              t = coordinate_range(scene, 2);
  const Box box{kMarginLeft + 10, kMarginTop + 20, width - kMarginLeft - kLegendWidth - 20,
                height - kMarginTop - kMarginBottom - 30};
  Oblique p{box.left, box.bottom(), 0, 0, x, y, t};
  p.s = box.width / (x.span() + Oblique::a * y.span());
  p.s = std::min(p.s, 0.45 * box.height / (Oblique::b * y.span()));
  p.q = (box.height - p.s * Oblique::b * y.span()) / t.span();

  // Each edge once, with the lowest level and the mean time of the tetrahedra that have it.
  struct Edge {
    int a, b, level;
  };
  std::map<std::pair<int, int>, std::size_t> index;
  std::vector<Edge> edges;
  const std::size_t tets = scene.simplices.size() / 4;
  for (std::size_t s = 0; s < tets; ++s) {
    for (int i = 0; i < 4; ++i) {
      for (int j = i + 1; j < 4; ++j) {
        int a = scene.simplices[s * 4 + i], b = scene.simplices[s * 4 + j];
        if (a > b) std::swap(a, b);
        const auto [it, fresh] = index.emplace(std::pair{a, b}, edges.size());
        if (fresh) {
          edges.push_back({a, b, scene.level[s]});
        } else {
          edges[it->second].level = std::min(edges[it->second].level, scene.level[s]);
        }
      }
    }
  }
  std::vector<long> per_level(static_cast<std::size_t>(colouring.max_level()) + 1, 0);
  for (const Edge& e : edges) per_level[static_cast<std::size_t>(std::max(e.level, 0))] += 1;
  const int stride = level_stride(per_level, options.max_elements);
  const auto coordinate_of = [&](int v, int axis) {
    return scene.points[static_cast<std::size_t>(v) * 3 + axis];
  };
  std::vector<const Edge*> order;
  for (const Edge& e : edges) {
    if (stride == 1 || std::max(e.level, 0) % stride == 0) order.push_back(&e);
  }
  // Far edges (large y) first, so that the near ones are drawn over them.
  std::stable_sort(order.begin(), order.end(), [&](const Edge* e, const Edge* f) {
    return coordinate_of(e->a, 1) + coordinate_of(e->b, 1) >
           coordinate_of(f->a, 1) + coordinate_of(f->b, 1);
  });

  // The domain's bounding box at the bottom of the slab, for depth.
  svg.open_group({{"id", "frame"},
                  {"stroke", "#bbbbbb"},
                  {"stroke-width", "1"},
                  {"fill", "none"},
                  {"stroke-dasharray", "3 3"}});
  svg.polygon({p(x.lo, y.lo, t.lo), p(x.hi, y.lo, t.lo), p(x.hi, y.hi, t.lo), p(x.lo, y.hi, t.lo)});
  svg.close_group();
  std::vector<int> front_levels;
  std::vector<FrontTriangle> front_triangles;
  if (options.fronts > 0) {
    const int last = colouring.max_level();
    for (int k = 1; k <= options.fronts; ++k) {
      const int level = static_cast<int>((static_cast<long>(k) * (last + 1) + options.fronts - 1) /
                                         options.fronts) -
                        1;
      if (front_levels.empty() || level > front_levels.back()) front_levels.push_back(level);
    }
    front_triangles = fronts(scene, front_levels);
    if (static_cast<long>(front_triangles.size()) > options.max_elements) {
      throw InputError(scene.name, 0,
                       "--fronts " + std::to_string(options.fronts) + " draws " +
                           std::to_string(front_triangles.size()) +
                           " triangles, more than --max-elements " +
                           std::to_string(options.max_elements) + ": ask for fewer fronts");
    }
    // Lower fronts first, and within a front the far triangles first.
    std::stable_sort(front_triangles.begin(), front_triangles.end(),
                     [&](const FrontTriangle& e, const FrontTriangle& f) {
                       if (e.level != f.level) return e.level < f.level;
                       const auto depth = [&](const FrontTriangle& g) {
                         return coordinate_of(g.v[0], 1) + coordinate_of(g.v[1], 1) +
                                coordinate_of(g.v[2], 1);
                       };
                       return depth(e) > depth(f);
                     });
    order.clear();
  }
  svg.open_group({{"id", "fronts"},
                  {"stroke", "#333333"},
                  {"stroke-width", "0.5"},
                  {"stroke-opacity", "0.6"},
                  {"fill-opacity", "0.55"},
                  {"stroke-linejoin", "round"}});
  for (const FrontTriangle& f : front_triangles) {
    std::vector<Point2> corners;
    double mean_time = 0.0;
    for (const int v : f.v) {
      corners.push_back(p(coordinate_of(v, 0), coordinate_of(v, 1), coordinate_of(v, 2)));
      mean_time += coordinate_of(v, 2) / 3;
    }
    svg.polygon(corners,
                {{"fill", options.colour_by == ColourBy::time ? colouring.of_time(mean_time)
                                                              : colouring.of_level(f.level)}});
  }
  svg.close_group();
  svg.open_group({{"id", "edges"},
                  {"stroke-width", order.size() > 4000 ? "0.5" : "0.9"},
                  {"stroke-linecap", "round"}});
  for (const Edge* e : order) {
    const double mean_time = (coordinate_of(e->a, 2) + coordinate_of(e->b, 2)) / 2;
    const std::string colour = options.colour_by == ColourBy::time    ? colouring.of_time(mean_time)
                               : options.colour_by == ColourBy::level ? colouring.of_level(e->level)
                                                                      : "";
    svg.line(p(coordinate_of(e->a, 0), coordinate_of(e->a, 1), coordinate_of(e->a, 2)),
             p(coordinate_of(e->b, 0), coordinate_of(e->b, 1), coordinate_of(e->b, 2)),
             {{"stroke", colour}});
  }
  svg.close_group();
  oblique_axes(svg, p);

  const double legend_left = box.right() + 46;
  {
    Legend legend(svg, legend_left, kMarginTop);
    colouring.legend(legend);
    legend.gap(10);
    if (options.fronts > 0) {
      legend.heading("fronts");
      legend.swatch(colouring.of_level(front_levels.back()), "after level L");
    } else {
      legend.heading("edges");
      legend.line_sample({{"stroke", "#555555"}, {"stroke-width", "1"}}, "tetrahedron edge");
    }
    legend.gap(14);
    draw_scale_bar(svg, legend_left, legend.y() + 8, p.s, x.span(), "in x");
    svg.text({legend_left, legend.y() + 54}, "(y drawn at half length)",
             {{"font-size", "13"}, {"fill", "#444444"}});
  }
  std::string fronts_text;
  for (const int level : front_levels) {
    fronts_text += (fronts_text.empty() ? "" : ", ") + std::to_string(level);
  }
  std::vector<std::string> caption{
      options.fronts > 0
          ? count_text(static_cast<long>(tets), "tetrahedron", "tetrahedra") + "; " +
                count_text(static_cast<long>(front_levels.size()), "front", "fronts") +
                ", after levels " + fronts_text + " (" +
                count_text(static_cast<long>(front_triangles.size()), "triangle", "triangles") + ")"
          : count_text(static_cast<long>(tets), "tetrahedron", "tetrahedra") + ", " +
                count_text(static_cast<long>(edges.size()), "edge", "edges") +
                (stride > 1
                     ? " (" + std::to_string(order.size()) + " drawn: the tetrahedra of every " +
                           std::to_string(stride) + "th level)"
                     : "") +
                (options.colour_by == ColourBy::time
                     ? "; each edge coloured by its mean time"
                     : "; each edge coloured by the lowest level of its tetrahedra"),
      facts_line(scene)};
  draw_caption(svg, kMarginLeft, box.bottom() + 74, caption);
  return svg.finish();
}

}  // namespace

std::string draw_slab(const SlabScene& scene, const PictureOptions& options) {
  if (options.colour_by == ColourBy::tent || options.colour_by == ColourBy::group) {
    if (scene.n == 2) {
      throw InputError(scene.name, 0,
                       "--color-by tent or group draws 1D slabs only (an edge of a 2D slab lies "
                       "in many tents); use level or time");
    }
  }
  if (scene.n == 1 && options.fronts > 0) {
    throw InputError(scene.name, 0,
                     "--fronts draws 2D x TIME slabs (a 1D slab shows its fronts as they are)");
  }
  if (scene.n == 1) return draw_1d(scene, options);
  if (scene.n == 2) return draw_2d(scene, options);
  throw InputError(scene.name, 0,
                   "render draws 1D x TIME and 2D x TIME slabs, not " + std::to_string(scene.n) +
                       "D x TIME (write a .vtu of a 2D slab for ParaView, or slice it)");
}

}  // namespace tents::render
