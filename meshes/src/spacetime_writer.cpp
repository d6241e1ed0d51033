#include "tents/meshes/spacetime_writer.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "streaming_writer.hpp"
#include "tents/number/error.hpp"
#include "tents/number/rational.hpp"

namespace tents {
namespace detail {
namespace {

// Temporary names carry the process id so that two runs writing the same output cannot
// interfere.
std::string temp_name(const std::string& path, const std::string& part) {
  return path + ".tents-tmp-" + (part.empty() ? "" : part + "-") + std::to_string(getpid());
}

}  // namespace

StreamingWriter::StreamingWriter(std::string path, int space_dimension,
                                 const std::vector<std::string>& parts)
    : path_(std::move(path)),
      target_(output_target(path_)),
      assembly_path_(temp_name(target_, "")),
      space_dimension_(space_dimension) {
  for (const auto& name : parts) {
    parts_.push_back(std::make_unique<TempPart>(temp_name(target_, name), path_));
  }
}

StreamingWriter::~StreamingWriter() {
  if (!closed_) abort();
}

void StreamingWriter::require_open(const char* operation) const {
  if (closed_) {
    throw std::logic_error(std::string("SpaceTimeWriter::") + operation +
                           " after finish() or abort()");
  }
}

void append_slope(std::string& out, double slope, double speed, NumberStyle style) {
  if (speed == 1.0) return append_exact(out, slope, style);
  const Rational ratio = Rational(slope) / Rational(speed);
  double as_double = 0.0;
  if (exactly_double(ratio, &as_double)) return append_exact(out, as_double, style);
  out += exact_text(ratio);
}

ConeDoubles cone_doubles(double slope, double speed) {
  if (speed == 1.0) return {slope, 1.0};
  double as_double = 0.0;
  if (exactly_double(Rational(slope) / Rational(speed), &as_double)) return {as_double, 1.0};
  return {slope, speed};
}

void append_metric(std::string& out, int n, std::span<const double> metric, NumberStyle style) {
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i <= j; ++i) {
      const auto k = static_cast<std::size_t>(j * (j + 1) / 2 + i);
      if (k > 0) out += ' ';
      if (metric.empty()) {
        out += i == j ? '1' : '0';
      } else {
        append_exact(out, metric[k], style);
      }
    }
  }
}

long StreamingWriter::add_vertex(std::span<const double> space_and_time, double slope, double speed,
                                 std::span<const double> metric) {
  require_open("add_vertex");
  if (space_and_time.size() != static_cast<std::size_t>(space_dimension_) + 1) {
    throw std::invalid_argument("add_vertex: expected " + std::to_string(space_dimension_ + 1) +
                                " numbers");
  }
  if (!std::all_of(space_and_time.begin(), space_and_time.end(),
                   [](double x) { return std::isfinite(x); }) ||
      !std::isfinite(slope) || !std::isfinite(speed) || !(speed > 0)) {
    throw std::invalid_argument("add_vertex: coordinates and slope must be finite");
  }
  const std::size_t packed =
      static_cast<std::size_t>(space_dimension_) * (space_dimension_ + 1) / 2;
  if (!metric.empty() &&
      (metric.size() != packed ||
       !std::all_of(metric.begin(), metric.end(), [](double m) { return std::isfinite(m); }))) {
    throw std::invalid_argument("add_vertex: the metric needs " + std::to_string(packed) +
                                " finite entries");
  }
  write_vertex(vertex_count_, space_and_time, slope, speed, metric);
  return vertex_count_++;
}

void StreamingWriter::add_simplex(std::span<const long> vertex_ids, long tent, long level) {
  add_simplex(vertex_ids, tent, level, tent);
}

void StreamingWriter::add_simplex(std::span<const long> vertex_ids, long tent, long level,
                                  long group) {
  require_open("add_simplex");
  if (vertex_ids.size() != static_cast<std::size_t>(space_dimension_) + 2) {
    throw std::invalid_argument("add_simplex: expected " + std::to_string(space_dimension_ + 2) +
                                " vertex ids");
  }
  if (tent < 0 || level < 0 || group < 0) {
    throw std::invalid_argument("add_simplex: tent, level and group must be non-negative");
  }
  for (const long id : vertex_ids) {
    if (id < 0 || id >= vertex_count_) {
      throw std::invalid_argument("add_simplex: vertex id " + std::to_string(id) +
                                  " was never added");
    }
  }
  write_simplex(simplex_count_, vertex_ids, tent, level);
  write_group(simplex_count_, group);
  ++simplex_count_;
}

void StreamingWriter::finish() {
  require_open("finish");
  try {
    for (auto& part : parts_) part->close();
    {
      FileOutput file(assembly_path_);
      if (!file.is_open()) {
        throw InputError(path_, 0, "cannot create the temporary file " + assembly_path_);
      }
      std::ostream out(&file);
      assembly_ = &file;
      assembly_stream_ = &out;
      try {
        write_file(out);
      } catch (...) {
        assembly_ = nullptr;
        assembly_stream_ = nullptr;
        throw;
      }
      assembly_ = nullptr;
      assembly_stream_ = nullptr;
      if (!file.close() || out.fail()) throw InputError(path_, 0, "cannot write the output file");
    }
    // rename() replaces the output atomically: readers see the old file or the complete
    // new one, never a partial one.
    if (std::rename(assembly_path_.c_str(), target_.c_str()) != 0) {
      throw InputError(path_, 0, "cannot move the finished file into place");
    }
  } catch (...) {
    abort();
    throw;
  }
  closed_ = true;
  for (auto& part : parts_) part->remove();
}

void StreamingWriter::append_part(std::size_t index, std::ostream& out) const {
  if (&out != assembly_stream_) return parts_[index]->append_to(out);
  const std::string& part = parts_[index]->path();
  switch (assembly_->append_file(part)) {
    case FileOutput::Appended::appended:
      return;
    case FileOutput::Appended::cannot_open:
      throw InputError(path_, 0, "cannot reopen the temporary file " + part);
    case FileOutput::Appended::failed:
      throw InputError(path_, 0, "cannot write the output file");
  }
}

void StreamingWriter::abort() {
  closed_ = true;
  for (auto& part : parts_) part->remove();
  std::remove(assembly_path_.c_str());
}

namespace {

std::string lowercase_extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

}  // namespace
}  // namespace detail

std::string output_target(const std::string& path) {
  namespace fs = std::filesystem;
  fs::path target(path);
  std::error_code error;
  // The kernel's limit on links followed in one lookup (ELOOP) is 40.
  for (int hops = 0; fs::is_symlink(fs::symlink_status(target, error)); ++hops) {
    if (hops == 40) throw InputError(path, 0, "too many levels of symbolic links");
    const fs::path next = fs::read_symlink(target, error);
    if (error) throw InputError(path, 0, "cannot read the symbolic link " + target.string());
    target = next.is_absolute() ? next : target.parent_path() / next;
  }
  return target.string();
}

std::unique_ptr<SpaceTimeWriter> make_spacetime_writer(const std::string& path, int space_dimension,
                                                       const WriterOptions& options) {
  const std::string extension = detail::lowercase_extension(path);
  if (extension != ".msh" && extension != ".vtu" && extension != ".stm") {
    throw InputError(
        path, 0, "unknown space-time mesh format '" + extension + "' (expected .msh, .vtu, .stm)");
  }
  if (space_dimension < 1 || space_dimension > 3) {
    throw InputError(path, 0,
                     "space dimension must be 1, 2 or 3, not " + std::to_string(space_dimension));
  }
  if (extension == ".stm") {
    return detail::make_native_writer(path, space_dimension,
                                      options.numbers.value_or(NumberStyle::hex));
  }
  if (space_dimension > 2) {
    throw InputError(path, 0, "format " + extension + " holds at most 2D x TIME; use .stm");
  }
  const NumberStyle style = options.numbers.value_or(NumberStyle::decimal);
  if (extension == ".msh") return detail::make_gmsh_writer(path, space_dimension, style);
  return detail::make_vtu_writer(path, space_dimension, style, options.vtu_encoding);
}

}  // namespace tents
