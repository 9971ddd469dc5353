// Runs the entropic executable as a user does, for the command-line tests.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace entropic::test {

namespace fs = std::filesystem;

struct Result {
  int status;
  std::string output;  // stdout and stderr together
};

// A fresh scratch folder `name-<pid>` in the temporary folder: the process id keeps
// concurrent runs of the suite (other build trees) apart.
inline fs::path scratch_dir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / (name + "-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Runs entropic with `args` in the folder `directory` (the current one if empty).
inline Result run_in(const std::string& directory, const std::string& args) {
  std::string cmd = std::string(ENTROPIC_BINARY) + " " + args + " 2>&1";
  if (!directory.empty()) cmd = "cd '" + directory + "' && " + cmd;
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

inline Result run(const std::string& args) { return run_in("", args); }

// A 16x16, 4 spp scene of a sphere under a constant sky: seven lines, the sphere on line 7.
inline constexpr const char* kSphereScene = R"(LookAt 0 0 5  0 0 0  0 1 0
Camera "perspective" "float fov" [ 30 ]
Film "rgb" "integer xresolution" [ 16 ] "integer yresolution" [ 16 ]
Sampler "independent" "integer pixelsamples" [ 4 ]
WorldBegin
LightSource "infinite" "rgb L" [ 1 1 1 ]
Shape "sphere"
)";

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = scratch_dir("entropic-cli-" +
                       std::string(testing::UnitTest::GetInstance()->current_test_info()->name()));
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  fs::path dir_;
};

}  // namespace entropic::test
