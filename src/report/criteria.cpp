#include "report/criteria.hpp"

#include "sim/paper.hpp"

namespace animat::report {
namespace {

using Json = nlohmann::ordered_json;

// Row `label` of a choice experiment's results, or nullptr.
const Json* row(const Json& r, const std::string& label) {
  if (!r.contains("rows")) return nullptr;
  for (const auto& x : r["rows"])
    if (x.value("row", "") == label) return &x;
  return nullptr;
}

// count(row) > half of its runs, for count key sim::choice::kFirst or kSecond.
std::optional<bool> majority(const Json& r, const std::string& label, const char* key) {
  const Json* x = row(r, label);
  if (!x || (*x)["runs"].get<int>() == 0) return std::nullopt;
  return 2 * (*x)[key].get<int>() > (*x)["runs"].get<int>();
}

std::optional<int> count(const Json& r, const std::string& label, const char* key) {
  const Json* x = row(r, label);
  if (!x) return std::nullopt;
  return (*x)[key].get<int>();
}

std::optional<double> share(const Json& r, const std::string& label) {
  const Json* x = row(r, label);
  if (!x || (*x)["runs"].get<int>() == 0) return std::nullopt;
  return (*x)[sim::choice::kFirst].get<double>() / (*x)["runs"].get<int>();
}

std::optional<bool> both(std::optional<bool> a, std::optional<bool> b) {
  if (!a || !b) return std::nullopt;
  return *a && *b;
}

std::vector<Criterion> make() {
  std::vector<Criterion> c;
  c.push_back({"exp1", "A median above B with exact p < 0.01", [](const Json& r) -> std::optional<bool> {
                 if (!r.contains("A") || !r.contains("mann_whitney")) return std::nullopt;
                 return r["A"]["median_s"].get<double>() > r["B"]["median_s"].get<double>() &&
                        r["mann_whitney"]["p_two_sided_exact"].get<double>() < 0.01;
               }});
  c.push_back({"exp1", "A median >= 10,000 s", [](const Json& r) -> std::optional<bool> {
                 if (!r.contains("A")) return std::nullopt;
                 return r["A"]["median_s"].get<double>() >= 10000;
               }});
  c.push_back({"exp2_new", "E_P1 the majority at W_plan 0.65", [](const Json& r) { return majority(r, sim::row::kWPlan065, sim::choice::kFirst); }});
  c.push_back({"exp2_new", "E_P2 the majority at W_plan 0.45", [](const Json& r) { return majority(r, sim::row::kWPlan045, sim::choice::kSecond); }});
  c.push_back({"exp2_new", "E_P1 count not rising as W_plan falls", [](const Json& r) -> std::optional<bool> {
                 auto a = count(r, sim::row::kWPlan065, sim::choice::kFirst), b = count(r, sim::row::kWPlan055, sim::choice::kFirst), d = count(r, sim::row::kWPlan045, sim::choice::kFirst);
                 if (!a || !b || !d) return std::nullopt;
                 return *a >= *b && *b >= *d;
               }});
  c.push_back({"exp2_new", "control >= 9/10 E_P1", [](const Json& r) -> std::optional<bool> {
                 auto s = share(r, sim::row::kNoEp2);
                 if (!s) return std::nullopt;
                 return *s >= 0.9 - 1e-9;
               }});
  c.push_back({"exp2_exhausted", "every test reaches E_P1", [](const Json& r) -> std::optional<bool> {
                 if (!r.contains("reached_Ep1")) return std::nullopt;
                 return r["reached_Ep1"].get<int>() == r["runs"].get<int>();
               }});
  c.push_back({"exp2_exhausted", "forgetting mean 60-300 s after the direct path", [](const Json& r) -> std::optional<bool> {
                 if (!r.contains("forgetting_s") || r["reached_Ep1"].get<int>() == 0) return std::nullopt;
                 const double m = r["forgetting_s"]["mean"].get<double>();
                 return m >= 60 && m <= 300;
               }});
  c.push_back({"exp3_danger", "Fisher p < 0.01 with the E_P1 share higher at E_P 0.1 than at 0.5", [](const Json& r) -> std::optional<bool> {
                 auto lo = share(r, sim::row::kDangerEp01), hi = share(r, sim::row::kDangerEp05);
                 if (!lo || !hi || !r.contains("fisher")) return std::nullopt;
                 return r["fisher"]["p_two_sided"].get<double>() < 0.01 && *lo > *hi;
               }});
  c.push_back({"exp3_danger", "E_P2 the majority at E_P 0.5", [](const Json& r) { return majority(r, sim::row::kDangerEp05, sim::choice::kSecond); }});
  c.push_back({"exp3_danger", "no-DA controls >= 90 % E_P1", [](const Json& r) -> std::optional<bool> {
                 auto a = share(r, sim::row::kNoDangerEp05), b = share(r, sim::row::kNoDangerEp01);
                 if (!a || !b) return std::nullopt;
                 return *a >= 0.9 - 1e-9 && *b >= 0.9 - 1e-9;
               }});
  c.push_back({"exp3_tmaze", "right the majority at ratio 1 and 1.5",
               [](const Json& r) { return both(majority(r, sim::row::kTmaze1, sim::choice::kSecond), majority(r, sim::row::kTmaze15, sim::choice::kSecond)); }});
  c.push_back({"exp3_tmaze", "fewer rights at ratio 2 than at 1", [](const Json& r) -> std::optional<bool> {
                 auto one = count(r, sim::row::kTmaze1, sim::choice::kSecond), two = count(r, sim::row::kTmaze2, sim::choice::kSecond);
                 if (!one || !two) return std::nullopt;
                 return *two < *one;
               }});
  return c;
}

}  // namespace

const std::vector<Criterion>& paper_criteria() {
  static const std::vector<Criterion> c = make();
  return c;
}

}  // namespace animat::report
