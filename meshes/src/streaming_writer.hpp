#pragma once
// The machinery every space-time writer shares: checking what is handed over, streaming the
// lines of each part of the file to a temporary file beside the output, and assembling the
// final file under a temporary name that is renamed into place only once it is complete.
// A format says which parts it has, how a vertex and a simplex become lines, and how the
// parts and the headers are laid out (write_file).

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "numbers.hpp"
#include "temp_part.hpp"
#include "tents/meshes/spacetime_writer.hpp"

namespace tents::detail {

// slope / speed exactly, as the native format stores it: the double when it is one,
// otherwise p/q. Appended to `out`.
void append_slope(std::string& out, double slope, double speed, NumberStyle style);

// The isotropic part of a cone for formats that hold floats only (Gmsh, VTU): a "slope" and
// a "speed" whose ratio is exactly slope / speed. (the ratio, 1) when the ratio is a double,
// so that the slope column shows the cone; otherwise the two doubles as given.
struct ConeDoubles {
  double slope;
  double speed;
};
ConeDoubles cone_doubles(double slope, double speed);

// The n(n+1)/2 packed entries of the metric, space-separated, exactly; the identity for an
// isotropic cone (empty `metric`). Appended to `out`.
void append_metric(std::string& out, int n, std::span<const double> metric, NumberStyle style);

class StreamingWriter : public SpaceTimeWriter {
 public:
  StreamingWriter(std::string path, int space_dimension, const std::vector<std::string>& parts);
  ~StreamingWriter() override;

  long add_vertex(std::span<const double> space_and_time, double slope, double speed,
                  std::span<const double> metric) final;
  void add_simplex(std::span<const long> vertex_ids, long tent, long level) final;
  void add_simplex(std::span<const long> vertex_ids, long tent, long level, long group) final;
  void finish() final;
  void abort() final;

 protected:
  virtual void write_vertex(long id, std::span<const double> space_and_time, double slope,
                            double speed, std::span<const double> metric) = 0;
  virtual void write_simplex(long id, std::span<const long> vertex_ids, long tent, long level) = 0;
  // The simplex's group, right after write_simplex; formats with no place for it ignore it.
  virtual void write_group(long /*id*/, long /*group*/) {}
  // Writes the whole file to `out`, copying the parts with append_part.
  virtual void write_file(std::ostream& out) = 0;

  std::ostream& part(std::size_t index) { return parts_[index]->out(); }
  // Writes `text` to a part: lines are built in a reused string and written whole, which
  // costs far less than formatting number by number through the stream.
  void put(std::size_t index, const std::string& text) {
    parts_[index]->bytes().write(text.data(), text.size());
  }
  // The part's buffer itself, for writers that format straight into it.
  FileOutput& part_bytes(std::size_t index) { return parts_[index]->bytes(); }
  const std::string& part_path(std::size_t index) const { return parts_[index]->path(); }
  // Into the file being assembled, the kernel copies the part (file_output.hpp).
  void append_part(std::size_t index, std::ostream& out) const;

  int space_dimension() const { return space_dimension_; }
  long vertex_count() const { return vertex_count_; }
  long simplex_count() const { return simplex_count_; }

 private:
  void require_open(const char* operation) const;

  std::string path_;    // as given: the name in messages
  std::string target_;  // what the finished file replaces (output_target)
  std::string assembly_path_;
  TempFileRegistration assembly_registration_{assembly_path_};  // see temp_files.hpp
  FileOutput* assembly_ = nullptr;                              // while finish() writes the file
  std::ostream* assembly_stream_ = nullptr;
  int space_dimension_;
  std::vector<std::unique_ptr<TempPart>> parts_;
  long vertex_count_ = 0;
  long simplex_count_ = 0;
  bool closed_ = false;  // finished or aborted
};

// The formats; `path` has been checked to have the right extension and dimension.
std::unique_ptr<SpaceTimeWriter> make_gmsh_writer(const std::string& path, int space_dimension,
                                                  NumberStyle style);
std::unique_ptr<SpaceTimeWriter> make_vtu_writer(const std::string& path, int space_dimension,
                                                 NumberStyle style, VtuEncoding encoding);
std::unique_ptr<SpaceTimeWriter> make_native_writer(const std::string& path, int space_dimension,
                                                    NumberStyle style);

}  // namespace tents::detail
