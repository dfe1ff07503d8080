#pragma once
/// Scratch files for tests that run the executable: one directory per test process (ctest runs
/// cases in parallel as separate processes).
#include <filesystem>
#include <string>

namespace vecsym::testing {

/// `<tmp>/<prefix><pid>`, created on first use.
std::filesystem::path scratch_dir(const std::string& prefix);
/// The whole file as bytes ("" when it cannot be read).
std::string read_file(const std::filesystem::path& path);

}  // namespace vecsym::testing
