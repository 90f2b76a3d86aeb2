// Helpers of the experiment tests: temporary folders and whole-file reads.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "gtest/gtest.h"
#include "testing/temp_dir.h"

namespace shepherd::experiment::testing {

// A new empty folder under the system's temporary folder, named after the running test
// (testing/temp_dir.h).
inline std::filesystem::path TempFolder(const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return test_support::UniqueTempDir(tag + "-" + info->name());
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
