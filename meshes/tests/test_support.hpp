#pragma once
// Helpers shared by the mesh tests: a scratch directory, files from strings, and a check
// that a call throws tents::InputError at a given line with a given message fragment.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "tents/number/error.hpp"
#include "tents/number/rational.hpp"

namespace tents::testing {

// A fresh directory under the system temp dir, removed with everything in it at the end.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("tents-meshes-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" +
             std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string write(const std::string& name, const std::string& content) const {
    std::ofstream(file(name), std::ios::binary) << content;
    return file(name);
  }
  // Names of the files in the directory.
  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(path_)) {
      names.push_back(entry.path().filename().string());
    }
    return names;
  }

 private:
  std::filesystem::path path_;
};

// Expects `call` to throw InputError at `line` with `fragment` in its message.
inline void expect_input_error(const std::function<void()>& call, long line,
                               const std::string& fragment) {
  try {
    call();
    ADD_FAILURE() << "no InputError; expected line " << line << ": " << fragment;
  } catch (const InputError& error) {
    EXPECT_EQ(error.line(), line) << error.located();
    EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos)
        << "message: " << error.what() << "\nexpected fragment: " << fragment;
  }
}

// Runs a stream reader on a string.
template <typename Reader>
auto read_text(Reader reader, const std::string& text) {
  std::istringstream in(text);
  return reader(in, "test-input");
}

inline Rational q(long numerator, long denominator = 1) {
  return Rational(numerator, denominator);
}

}  // namespace tents::testing
