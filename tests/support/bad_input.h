#pragma once
/// The checks of the hostile-input catalogue (tests/test_bad_input.cpp): running the executable
/// and the two behaviours every case expects, a clear error or correct handling.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "process.h"

namespace vecsym::testing::bad_input {

namespace fs = std::filesystem;
using Run = ProcessRun;

/// Deadlines. The machine the suite runs on may be loaded and the build may carry sanitizers,
/// so these are far above what the cases need on an idle machine (well under a second each,
/// except the 1,000,000-segment path and the 50 MB document: a few seconds in a release build).
constexpr double kSmallSeconds = 120;
constexpr double kBigSeconds = 540;

/// True in the ASan+UBSan build: there the address-space limit cannot hold (the shadow memory
/// alone reserves terabytes), and time and memory are several times those of a release build.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
constexpr bool kSanitized = __has_feature(address_sanitizer);
#else
constexpr bool kSanitized = false;
#endif

/// The scratch directory of this test process.
fs::path scratch();
/// Writes `bytes` to scratch()/name.
fs::path write_file(const std::string& name, const std::string& bytes);
/// A file of tests/data/bad.
fs::path bad(const std::string& name);

/// Run the executable with `args`, stdin from `stdin_path`, killed after `deadline` seconds.
Run run(const std::vector<std::string>& args, double deadline = kSmallSeconds,
        const fs::path& stdin_path = "/dev/null", const ProcessLimits& limits = {});

/// A clear error: one stderr line starting "vecsym: " (then `prefix`), nothing on stdout, exit 2.
void require_error(const Run& r, const std::string& prefix = "");
/// Correct handling: exit 0, empty stderr, a document that loads again.
void require_document(const Run& r);
/// Correct handling for --format=json: exit 0, empty stderr, a JSON report.
nlohmann::json require_report(const Run& r);
/// detect → clear gives back the input (after canonicalisation); detect and clear both succeed.
std::string require_round_trip(const fs::path& in, double deadline = kSmallSeconds,
                               const std::vector<std::string>& extra = {});
/// Edit on an input: either a clear error (nothing to edit) or a document; never anything else.
void require_edit_is_safe(const fs::path& in, const std::vector<std::string>& ids = {},
                          double deadline = kSmallSeconds);

std::string triangle(const std::string& id, double x, double y);
inline const std::string kSvgOpen = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 100\">";

}  // namespace vecsym::testing::bad_input
