// The one temporary-directory helper of the tests (every test directory includes it as
// "testing/temp_dir.h"; shepherd_test links the header-only target shepherd_test_support).
#pragma once

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>

namespace shepherd::test_support {

// A fresh, empty directory under the system's temp dir, unique to this process and moment:
// <tmp>/shepherd-<tag>-<pid>-<clock>. The caller owns it (tests leave it for inspection).
// Two calls with one tag in one clock tick would share it. A failure to create it throws
// std::filesystem::filesystem_error (test code: the test fails).
inline std::string UniqueTempDir(const std::string& tag) {
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("shepherd-" + tag + "-" + std::to_string(getpid()) + "-" +
       std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace shepherd::test_support
