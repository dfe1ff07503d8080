// Scratch files for tests (files.h).
#include "files.h"

#include <fstream>
#include <map>
#include <sstream>
#include <system_error>

#include <unistd.h>

namespace vecsym::testing {

namespace {

/// The scratch directories this process made; the destructor (at exit) removes them.
struct ScratchRegistry {
  std::map<std::string, std::filesystem::path> dirs_;
  ~ScratchRegistry() {
    for (const auto& [prefix, dir] : dirs_) {
      std::error_code ignored;
      std::filesystem::remove_all(dir, ignored);
    }
  }
};

ScratchRegistry& registry() {
  static ScratchRegistry r;
  return r;
}

}  // namespace

std::filesystem::path scratch_dir(const std::string& prefix) {
  auto& dirs = registry().dirs_;
  auto at = dirs.find(prefix);
  if (at != dirs.end()) return at->second;
  std::filesystem::path d = std::filesystem::temp_directory_path() / (prefix + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  dirs.emplace(prefix, d);
  return d;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::filesystem::path write_file(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

}  // namespace vecsym::testing
