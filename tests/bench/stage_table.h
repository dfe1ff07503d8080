#pragma once
/// The per-stage table: each row's report timing_ms by stage, in pipeline order, and the time
/// the process spent outside the pipeline.
#include <ostream>
#include <string>
#include <vector>

#include "measure.h"

namespace vecsym::bench {

/// `field` of a summary in ms with one decimal, "-" when it has no values.
std::string summary_ms(const Summary& s, double Summary::*field);

/// A number of the report's `document` (curves, samples, matches) as an integer, "-" if absent.
std::string document_count(const CaseResult& r, const char* key);

/// One line per row that has stage times (skipped rows are left out), in the order given.
void print_stage_table(const std::vector<const Row*>& rows, std::ostream& out);

}  // namespace vecsym::bench
