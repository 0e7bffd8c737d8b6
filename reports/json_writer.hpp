#pragma once
// results.json: the run record serialised, key for key, so a later run's --baseline can read
// it back. Keys are in declaration order (nlohmann::ordered_json) and doubles are written in
// shortest round-trip form, so the same record always gives the same bytes.
#include <string>
#include <string_view>

#include "reports/run_record.hpp"

namespace dpcheck::reports {

/// Pretty JSON (2-space indent, trailing newline). Non-finite doubles, which JSON cannot
/// hold, are written as the strings "NaN", "Infinity", "-Infinity" and read back as such.
std::string to_results_json(const RunRecord& r);

/// Parses what to_results_json wrote. Throws std::runtime_error naming the JSON path (e.g.
/// "$.provenance.seed") on malformed JSON, a wrong schema id, a missing key or a wrong
/// type. Unknown keys are ignored, so a reader tolerates a newer writer's additions.
RunRecord from_results_json(std::string_view text);

/// A record part as one line of JSON and back, with results.json's field lists (the same
/// values bit for bit); from_part_json throws std::runtime_error naming the field.
std::string to_part_json(const RecordPart& p);
RecordPart from_part_json(std::string_view text);

}  // namespace dpcheck::reports
