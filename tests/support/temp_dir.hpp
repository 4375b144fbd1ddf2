#pragma once
// A fresh folder per test and process, removed afterwards: ctest runs the tests of one program side by side, so a
// fixed name would let one test delete what another is reading.
#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace tsesim::testing {

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("tsesim-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace tsesim::testing
