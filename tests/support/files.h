#pragma once
/// Scratch files for tests that run the executable: one directory per test process (ctest runs
/// cases in parallel as separate processes), removed when the process exits.
#include <filesystem>
#include <string>

namespace vecsym::testing {

/// `<tmp>/<prefix><pid>`, created on first use and removed (with its contents) at exit.
std::filesystem::path scratch_dir(const std::string& prefix);
/// The whole file as bytes ("" when it cannot be read).
std::string read_file(const std::filesystem::path& path);
/// Writes `bytes` to `path` (binary) and returns `path`.
std::filesystem::path write_file(const std::filesystem::path& path, const std::string& bytes);

}  // namespace vecsym::testing
