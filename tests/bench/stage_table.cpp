// print_stage_table(): the report's timing_ms of each row, one column per stage.
#include "stage_table.h"

#include <algorithm>

#include "table.h"

namespace vecsym::bench {

std::string summary_ms(const Summary& s, double Summary::*field) { return s.count_ ? fixed(s.*field, 1) : "-"; }

std::string document_count(const CaseResult& r, const char* key) {
  auto it = r.document_.find(key);
  return it == r.document_.end() ? "-" : fixed(it->second, 0);
}

void print_stage_table(const std::vector<const Row*>& rows, std::ostream& out) {
  std::vector<std::string> stages;
  for (const Row* row : rows)
    for (const auto& s : row->result_.stage_order_)
      if (std::find(stages.begin(), stages.end(), s) == stages.end()) stages.push_back(s);
  stages = pipeline_order(stages);
  const bool has_total = std::find(stages.begin(), stages.end(), "total") != stages.end();
  std::vector<std::string> headers = {"case"};
  headers.insert(headers.end(), stages.begin(), stages.end());
  if (has_total) headers.push_back("outside");
  Table t(headers);
  for (const Row* row : rows) {
    if (row->skipped_ || row->result_.stages_ms_.empty()) continue;
    std::vector<std::string> cells = {row->case_.name_};
    for (const auto& s : stages) {
      auto it = row->result_.stages_ms_.find(s);
      cells.push_back(it == row->result_.stages_ms_.end() ? "-" : fixed(it->second.median_, 1));
    }
    if (has_total) cells.push_back(summary_ms(row->result_.outside_ms_, &Summary::median_));
    t.add(cells);
  }
  t.print(out);
}

}  // namespace vecsym::bench
