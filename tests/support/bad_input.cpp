// The checks of the hostile-input catalogue (bad_input.h).
#include "bad_input.h"

#include <catch2/catch.hpp>

#include <sstream>

#include "canonical.h"
#include "files.h"
#include "vecsym/document.h"

namespace vecsym::testing::bad_input {

fs::path scratch() {
  static const fs::path dir = scratch_dir("vecsym_test_bad_input_");
  return dir;
}

fs::path write_file(const std::string& name, const std::string& bytes) {
  return testing::write_file(scratch() / name, bytes);
}

fs::path bad(const std::string& name) { return fs::path(VECSYM_TEST_DATA) / "bad" / name; }

Run run(const std::vector<std::string>& args, double deadline, const fs::path& stdin_path,
        const ProcessLimits& limits) {
  return run_vecsym(args, deadline, stdin_path, scratch(), limits);
}

void require_error(const Run& r, const std::string& prefix) {
  require_clear_error(r, "vecsym: " + prefix);
}

void require_document(const Run& r) {
  INFO("stderr: " << r.err_.substr(0, 500) << " (" << r.seconds_ << " s)");
  REQUIRE_FALSE(r.timed_out_);
  REQUIRE(r.code_ == 0);
  CHECK(r.err_.empty());
  auto again = vecsym::load_document(r.out_);
  INFO("output does not load: " << (again ? "" : again.error().message_));
  CHECK(static_cast<bool>(again));
}

nlohmann::json require_report(const Run& r) {
  INFO("stderr: " << r.err_.substr(0, 500) << " (" << r.seconds_ << " s)");
  REQUIRE_FALSE(r.timed_out_);
  REQUIRE(r.code_ == 0);
  CHECK(r.err_.empty());
  nlohmann::json report = nlohmann::json::parse(r.out_, nullptr, false);
  REQUIRE_FALSE(report.is_discarded());
  REQUIRE(report.contains("document"));
  return report;
}

std::string require_round_trip(const fs::path& in, double deadline, const std::vector<std::string>& extra) {
  std::vector<std::string> args{"detect"};
  args.insert(args.end(), extra.begin(), extra.end());
  args.push_back(in.string());
  Run detected = run(args, deadline);
  require_document(detected);
  fs::path tagged = write_file(in.filename().string() + ".tagged.svg", detected.out_);
  Run cleared = run({"clear", tagged.string()}, deadline);
  require_document(cleared);
  const std::string input = read_file(in);
  CHECK(vecsym::test::canonical_xml(cleared.out_) == vecsym::test::canonical_xml(input));
  return detected.out_;
}

void require_edit_is_safe(const fs::path& in, const std::vector<std::string>& ids, double deadline) {
  std::vector<std::string> args{"edit", "--spacing=1.5"};
  for (const auto& id : ids) args.push_back("--id=" + id);
  args.push_back(in.string());
  Run r = run(args, deadline);
  INFO("edit stderr: " << r.err_);
  REQUIRE_FALSE(r.timed_out_);
  if (r.code_ == 0)
    require_document(r);
  else
    require_error(r);
}

std::string triangle(const std::string& id, double x, double y) {
  std::ostringstream s;
  s << "<path id=\"" << id << "\" d=\"M " << x << ' ' << y << " L " << x + 10 << ' ' << y << " L "
    << x + 5 << ' ' << y + 10 << " Z\"/>";
  return s.str();
}

}  // namespace vecsym::testing::bad_input
