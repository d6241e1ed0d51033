#pragma once
// Output files written whole or not at all: text goes to a temporary file beside the target
// and is renamed into place when complete. A symbolic link is written through (the file it
// names is replaced; the link stays), as the mesh writers do.

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "tents/meshes/spacetime_writer.hpp"
#include "tents/meshes/temp_files.hpp"
#include "tents/number/error.hpp"

namespace tents::cli {

class TempOutput {
 public:
  explicit TempOutput(std::string path) : path_(std::move(path)) {
    if (path_.empty()) return;
    target_ = output_target(path_);
    temp_ = target_ + ".tents-tmp-" + std::to_string(getpid());
    registration_.emplace(temp_);
    stream_ = std::make_unique<std::ofstream>(temp_);
    if (!*stream_) throw InputError(path_, 0, "cannot write file");
  }
  ~TempOutput() {
    if (stream_) {
      stream_.reset();
      std::remove(temp_.c_str());
    }
  }
  TempOutput(const TempOutput&) = delete;
  TempOutput& operator=(const TempOutput&) = delete;
  std::ostream* stream() { return stream_.get(); }
  void commit() {
    if (!stream_) return;
    stream_->close();
    const bool ok = !stream_->fail();
    stream_.reset();
    if (!ok || std::rename(temp_.c_str(), target_.c_str()) != 0) {
      std::remove(temp_.c_str());
      throw InputError(path_, 0, "cannot write file");
    }
  }

 private:
  std::string path_;    // as given: the name in messages
  std::string target_;  // what the finished file replaces
  std::string temp_;
  std::optional<TempFileRegistration> registration_;  // a fatal signal removes the file too
  std::unique_ptr<std::ofstream> stream_;
};

inline void write_report_file(const std::string& path, const nlohmann::ordered_json& report) {
  TempOutput out(path);
  *out.stream() << report.dump(2) << "\n";
  out.commit();
}

}  // namespace tents::cli
