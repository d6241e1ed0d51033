// Nothing left behind (issue 17, item 8): temporary parts of outputs are registered while
// they exist, and a fatal signal removes them before the program dies of it.

#include "tents/meshes/temp_files.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "tents/meshes/spacetime_writer.hpp"
#include "test_support.hpp"

namespace tents {
namespace {

using testing::ScratchDir;

TEST(TempFiles, RegisteredWhileTheyLive) {
  const int before = registered_temp_file_count();
  {
    const std::string path = "/nonexistent/a";
    const TempFileRegistration registration(path);
    EXPECT_EQ(registered_temp_file_count(), before + 1);
  }
  EXPECT_EQ(registered_temp_file_count(), before);
}

TEST(TempFiles, RemovingUnlinksOnlyRegisteredPaths) {
  ScratchDir dir;
  const std::string registered = dir.write("part.tents-tmp-1", "x");
  const std::string other = dir.write("keep.txt", "y");
  {
    const TempFileRegistration registration(registered);
    remove_registered_temp_files();
  }
  EXPECT_FALSE(std::filesystem::exists(registered));
  EXPECT_TRUE(std::filesystem::exists(other));
}

TEST(TempFiles, WriterPartsAreRegisteredUntilAborted) {
  ScratchDir dir;
  const int before = registered_temp_file_count();
  auto writer = make_spacetime_writer(dir.file("out.stm"), 1);
  EXPECT_GT(registered_temp_file_count(), before);
  writer->abort();
  writer.reset();
  EXPECT_EQ(registered_temp_file_count(), before);
  EXPECT_TRUE(dir.listing().empty());
}

// In a child process: the handler removes the registered part and the child dies of the
// signal it got (its exit status is the signal's).
void expect_signal_cleans_up(int signal_number) {
  ScratchDir dir;
  const std::string part = dir.file("out.stm.tents-tmp-parts");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The test may run with the signal ignored (a background job): the handler is only
    // installed for signals that are not.
    signal(signal_number, SIG_DFL);
    install_temp_file_cleanup();
    std::ofstream(part) << "partial";
    const TempFileRegistration registration(part);
    raise(signal_number);
    _exit(0);  // not reached: the signal ends the child
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status));
  if (WIFSIGNALED(status)) {
    EXPECT_EQ(WTERMSIG(status), signal_number);
  }
  EXPECT_FALSE(std::filesystem::exists(part));
}

TEST(TempFiles, SigtermRemovesPartsAndKills) {
  expect_signal_cleans_up(SIGTERM);
}

TEST(TempFiles, SigintRemovesPartsAndKills) {
  expect_signal_cleans_up(SIGINT);
}

TEST(TempFiles, AbortRemovesParts) {
  expect_signal_cleans_up(SIGABRT);
}

}  // namespace
}  // namespace tents
