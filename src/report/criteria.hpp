// The paper's qualitative results (issue 11, item 4) as predicates over one seed's results.json
// of one experiment, so the report can say in how many scene seeds each appears. A predicate
// answers nothing (nullopt) when the results lack what it needs (an experiment cut short).
// "The majority" is strictly more than half of the row's runs; shares are of all runs of a row.
#pragma once
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace animat::report {

struct Criterion {
  std::string experiment;
  std::string text;  // as issue 11 words it
  std::function<std::optional<bool>(const nlohmann::ordered_json& results)> holds;
};

const std::vector<Criterion>& paper_criteria();

}  // namespace animat::report
