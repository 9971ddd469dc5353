// A render stopped by SIGINT or SIGTERM (Ctrl-C, a batch system's time limit) writes nothing:
// images are written under a temporary name and renamed only at the end, so an interrupted
// render leaves neither a partial image nor its temporary file.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <csignal>
#include <thread>

#include "cli_helpers.h"

extern char** environ;

namespace entropic::test {
namespace {

// The CLI tests' sphere at 65536 spp on one thread: about ten seconds, so the signal arrives
// during the render.
std::string slow_scene() {
  std::string scene = kSphereScene;
  size_t at = scene.find("pixelsamples\" [ 4 ]");
  scene.replace(at, std::string("pixelsamples\" [ 4 ]").size(), "pixelsamples\" [ 65536 ]");
  return scene;
}

class Interrupt : public Cli, public testing::WithParamInterface<int> {};

TEST_P(Interrupt, StopsTheRenderAndLeavesNoFile) {
  std::string scene = write("slow.pbrt", slow_scene());
  std::string out = (dir_ / "out.exr").string();
  std::string binary = ENTROPIC_BINARY;
  std::vector<std::string> words = {binary, "render", scene, "--quiet", "--nthreads", "1",
                                    "--outfile", out};
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  pid_t pid;
  ASSERT_EQ(posix_spawn(&pid, binary.c_str(), nullptr, nullptr, argv.data(), environ), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  kill(pid, GetParam());
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == GetParam()) << status;
  EXPECT_TRUE(fs::is_directory(dir_));
  // Only the scene file is left in the folder.
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) files += entry.path() != scene;
  EXPECT_EQ(files, 0u);
}

INSTANTIATE_TEST_SUITE_P(Signals, Interrupt, testing::Values(SIGINT, SIGTERM),
                         [](const testing::TestParamInfo<int>& info) {
                           return std::string(info.param == SIGINT ? "SIGINT" : "SIGTERM");
                         });

}  // namespace
}  // namespace entropic::test
