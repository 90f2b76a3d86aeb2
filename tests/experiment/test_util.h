// Helpers of the experiment tests: temporary folders and whole-file reads.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "gtest/gtest.h"

namespace shepherd::experiment::testing {

// A new empty folder under the system's temporary folder, named after the running test.
inline std::filesystem::path TempFolder(const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path dir = std::filesystem::temp_directory_path() /
                              ("shepherd-" + tag + "-" + info->name() + "-" +
                               std::to_string(static_cast<long>(::getpid())));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

inline std::string SourceDir() {
  const char* dir = std::getenv("SHEPHERD_SOURCE_DIR");
  return dir ? dir : ".";
}

}  // namespace shepherd::experiment::testing
