#include "tents/render/colours.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace tents::render {
namespace {

struct Rgb {
  double r, g, b;
};

// Anchors of the ramp, evenly spaced; between them the channels are interpolated linearly.
constexpr std::array<Rgb, 6> kRamp{
    {{43, 26, 90}, {48, 84, 160}, {32, 138, 156}, {58, 176, 110}, {160, 200, 60}, {246, 214, 50}}};

constexpr std::array<const char*, 10> kCategories{"#1b6ca8", "#e07b24", "#3a9d5d", "#c4373b",
                                                  "#7d5ba6", "#8c6d46", "#d86fb4", "#6f6f6f",
                                                  "#a3a32b", "#2aa7b8"};

std::string hex(const Rgb& c) {
  char buffer[8];
  const auto channel = [](double v) {
    return static_cast<int>(std::lround(std::clamp(v, 0.0, 255.0)));
  };
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", channel(c.r), channel(c.g), channel(c.b));
  return buffer;
}

}  // namespace

std::string ramp_colour(double u) {
  if (!std::isfinite(u)) u = 0.0;
  u = std::clamp(u, 0.0, 1.0);
  const double position = u * (kRamp.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(position), kRamp.size() - 2);
  const double f = position - static_cast<double>(i);
  const Rgb& a = kRamp[i];
  const Rgb& b = kRamp[i + 1];
  return hex({a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)});
}

std::vector<std::string> ramp_stops(int count) {
  std::vector<std::string> stops;
  for (int i = 0; i < count; ++i)
    stops.push_back(ramp_colour(count == 1 ? 0.0 : i / (count - 1.0)));
  return stops;
}

std::string category_colour(long id) {
  const long index = ((id % 10) + 10) % 10;
  return kCategories[static_cast<std::size_t>(index)];
}

}  // namespace tents::render
