#pragma once
/// Detection ─► JSON report (docs/report-format.md, validated against tests/data/contract/report.schema.json).
#include <string>

#include <nlohmann/json.hpp>

#include "vecsym/pipeline.h"

namespace vecsym {

struct ReportOptions {
  /// Include "timing_ms" (off by default: timings differ run to run, the report must not).
  bool timing_ = false;
};

/// Ids used everywhere (report, tagging): "e1", "c1", "s1" from 0-based indices.
std::string element_id(std::size_t index);
std::string class_id(std::size_t index);
std::string symmetry_id(std::size_t index);
std::string pattern_id(std::size_t index);

nlohmann::ordered_json make_report(const Detection& detection, const DetectOptions& options,
                           const ReportOptions& report_options = {});

/// Keys keep the contract's order (ordered_json).
/// Serialise with fixed formatting (2-space indent, numbers rounded to 1e-6): byte-identical
/// output for identical input.
std::string dump_report(const nlohmann::ordered_json& report);

}  // namespace vecsym
