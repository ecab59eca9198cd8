#include "tools/batch/outcome.hpp"

#include <algorithm>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/msg/body.hpp"
#include "sim/clearance/clearance_sample.hpp"

namespace ppsbed::tools::batch {
namespace {
using T = Value::Type;
using json = nlohmann::json;

std::vector<OutcomeColumn> makeColumns() {
  std::vector<OutcomeColumn> c = {{"min_clearance_m", T::kReal}, {"min_clearance_pair", T::kText}};
  for (auto r : sim::clearance::kRobotPartNames)
    for (auto h : core::kHumanPartNames)
      c.push_back({"dmin__" + std::string(r) + "__" + std::string(h), T::kReal});
  c.push_back({"contacts", T::kInteger});
  c.push_back({"contact_time_s", T::kReal});
  for (auto k : core::kKeypointNames)
    c.push_back({"avoidance_onset_m__" + std::string(k), T::kReal});
  for (auto h : core::kHumanPartNames)
    c.push_back({"iso_time_below_s__" + std::string(h), T::kReal});
  for (auto h : core::kHumanPartNames)
    c.push_back({"iso_min_margin_m__" + std::string(h), T::kReal});
  for (auto h : core::kHumanPartNames)
    c.push_back({"iso_time_below_measured_s__" + std::string(h), T::kReal});
  c.push_back({"pfl_contacts", T::kInteger});
  c.push_back({"pfl_over_limit", T::kInteger});
  c.push_back({"pfl_max_energy_j", T::kReal});
  c.push_back({"pfl_max_energy_ratio", T::kReal});
  for (const char* n : {"ee_error_median_m", "real_time_factor"}) c.push_back({n, T::kReal});
  c.push_back({"target_unreachable", T::kInteger});
  // Camera perception (NULL for the oracle's): what the PPS got, scored against the truth.
  for (const char* n :
       {"perception_p99_m", "perception_passed_p99_m", "perception_hidden_off_skeleton_p99_m"})
    c.push_back({n, T::kReal});
  c.push_back({"perception_hidden_samples", T::kInteger});
  for (const char* hand : {"l_hand", "r_hand"}) {
    c.push_back({std::string("perception_median_m__") + hand, T::kReal});
    c.push_back({std::string("perception_dropout__") + hand, T::kReal});
  }
  c.push_back({"run_status", T::kText});
  c.push_back({"episodes", T::kInteger});
  for (const char* n : {"first_onset_time_s", "first_onset_pps_d_m", "first_onset_clearance_m",
                        "min_episode_clearance_m"})
    c.push_back({n, T::kReal});
  return c;
}

std::optional<double> num(const json& j, const char* key) {
  if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
  return j.at(key).get<double>();
}

int countEvents(const std::string& path, const std::string& kind) {
  std::ifstream in(path);
  int n = 0;
  for (std::string line; std::getline(in, line);)
    if (line.find("," + kind + ",") != std::string::npos) ++n;
  return n;
}

std::vector<Episode> readEpisodes(const json& j) {
  std::vector<Episode> out;
  if (!j.contains("episodes") || !j.at("episodes").is_array()) return out;
  for (const auto& e : j.at("episodes")) {
    Episode ep;
    ep.human_part = e.at("human_part").get<std::string>();
    ep.robot_part = e.at("robot_part").get<std::string>();
    ep.t_enter_s = num(e, "t_enter_s");
    ep.t_leave_s = num(e, "t_leave_s");
    ep.min_pps_d_m = num(e, "min_pps_d_m");
    ep.onset_time_s = num(e, "onset_time_s");
    ep.onset_pps_d_m = num(e, "onset_pps_d_m");
    ep.onset_clearance_m = num(e, "onset_clearance_m");
    ep.min_clearance_m = num(e, "min_clearance_m");
    ep.min_clearance_time_s = num(e, "min_clearance_time_s");
    if (e.contains("switches") && !e.at("switches").is_null())
      ep.switches = e.at("switches").get<long>();
    out.push_back(std::move(ep));
  }
  return out;
}

// The episode columns: count, the earliest onset's figures, the smallest episode clearance.
void episodeFigures(const std::vector<Episode>& eps, bool present,
                    std::map<std::string, std::optional<Value>>& v) {
  if (!present) return;
  v["episodes"] = Value::real(static_cast<double>(eps.size()));
  const Episode* first = nullptr;
  std::optional<double> dmin;
  for (const auto& e : eps) {
    if (e.onset_time_s && (!first || *e.onset_time_s < *first->onset_time_s)) first = &e;
    if (e.min_clearance_m && (!dmin || *e.min_clearance_m < *dmin)) dmin = e.min_clearance_m;
  }
  if (first) {
    v["first_onset_time_s"] = Value::real(*first->onset_time_s);
    if (first->onset_pps_d_m) v["first_onset_pps_d_m"] = Value::real(*first->onset_pps_d_m);
    if (first->onset_clearance_m)
      v["first_onset_clearance_m"] = Value::real(*first->onset_clearance_m);
  }
  if (dmin) v["min_episode_clearance_m"] = Value::real(*dmin);
}

// The power-and-force contacts: how many, how many over the limit, the largest energy and
// the largest energy / permissible energy.
void pflFigures(const json& contacts, std::map<std::string, std::optional<Value>>& v) {
  int over = 0;
  double energy = 0.0, ratio = 0.0;
  for (const auto& c : contacts) {
    if (!c.at("within").get<bool>()) ++over;
    energy = std::max(energy, c.at("energy_j").get<double>());
    ratio = std::max(ratio, c.at("energy_j").get<double>() / c.at("energy_limit_j").get<double>());
  }
  v["pfl_contacts"] = Value::real(static_cast<double>(contacts.size()));
  v["pfl_over_limit"] = Value::real(over);
  if (!contacts.empty()) {
    v["pfl_max_energy_j"] = Value::real(energy);
    v["pfl_max_energy_ratio"] = Value::real(ratio);
  }
}

// summary.json's perception_error_m: the p99 of the keypoints passed with their truth
// visible (`all`), of everything passed (`passed`), the hidden-truth ones' count and their
// distance to the true skeleton, and each hand's median and dropout. A null stays NULL.
void perceptionFigures(const json& pe, std::map<std::string, std::optional<Value>>& v) {
  const auto put = [&](const std::string& column, const json& entry, const char* key) {
    if (entry.is_object() && entry.contains(key) && !entry.at(key).is_null())
      v[column] = Value::real(entry.at(key).get<double>());
  };
  const json none;
  const auto part = [&](const char* key) -> const json& {
    return pe.contains(key) ? pe.at(key) : none;
  };
  put("perception_p99_m", part("all"), "p99");
  put("perception_passed_p99_m", part("passed"), "p99");
  put("perception_hidden_off_skeleton_p99_m", part("hidden"), "off_skeleton_p99");
  put("perception_hidden_samples", part("hidden"), "samples");
  for (const char* hand : {"l_hand", "r_hand"}) {
    put(std::string("perception_median_m__") + hand, part(hand), "median");
    put(std::string("perception_dropout__") + hand, part(hand), "dropout");
  }
}

void summaryFigures(const json& j, std::map<std::string, std::optional<Value>>& v) {
  double best = std::numeric_limits<double>::infinity();
  std::string pair;
  for (const auto& [p, d] : j.at("min_clearance_m").items()) {
    const auto slash = p.find('/');
    v["dmin__" + p.substr(0, slash) + "__" + p.substr(slash + 1)] = Value::real(d.get<double>());
    if (d.get<double>() < best) best = d.get<double>(), pair = p;
  }
  if (!pair.empty()) {
    v["min_clearance_m"] = Value::real(best);
    v["min_clearance_pair"] = Value::string(pair);
  }
  v["contacts"] = Value::real(j.at("contacts").at("count").get<double>());
  v["contact_time_s"] = Value::real(j.at("contacts").at("time_s").get<double>());
  if (j.contains("avoidance_onset_m"))
    for (const auto& [k, d] : j.at("avoidance_onset_m").items())
      if (!d.is_null()) v["avoidance_onset_m__" + k] = Value::real(d.get<double>());
  if (j.contains("iso15066")) {
    const json& iso = j.at("iso15066");
    for (const auto& [h, d] : iso.at("time_below_protective_separation_s").items())
      v["iso_time_below_s__" + h] = Value::real(d.get<double>());
    for (const auto& [h, d] : iso.at("min_margin_m").items())
      v["iso_min_margin_m__" + h] = Value::real(d.get<double>());
    if (iso.contains("time_below_protective_separation_measured_s"))
      for (const auto& [h, d] : iso.at("time_below_protective_separation_measured_s").items())
        v["iso_time_below_measured_s__" + h] = Value::real(d.get<double>());
    if (iso.contains("pfl_contacts")) pflFigures(iso.at("pfl_contacts"), v);
  }
  if (j.contains("perception_error_m")) perceptionFigures(j.at("perception_error_m"), v);
  if (j.contains("ee_error_m"))
    v["ee_error_median_m"] = Value::real(j["ee_error_m"].at("median").get<double>());
  if (j.contains("real_time_factor"))
    v["real_time_factor"] = Value::real(j["real_time_factor"].get<double>());
  if (j.contains("status") && j["status"].is_string()) v["run_status"] = Value::string(j["status"]);
}
}  // namespace

const std::vector<OutcomeColumn>& outcomeColumns() {
  static const std::vector<OutcomeColumn> columns = makeColumns();
  return columns;
}

Outcome readOutcome(const std::string& run_dir) {
  const std::string path = run_dir + "/summary.json";
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the run's summary");
  Outcome out;
  std::map<std::string, std::optional<Value>> v;
  try {
    const json j = json::parse(in);
    summaryFigures(j, v);
    out.episodes = readEpisodes(j);
    episodeFigures(out.episodes, j.contains("episodes"), v);
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": unexpected summary: " + e.what());
  }
  v["target_unreachable"] = Value::real(countEvents(run_dir + "/events.csv", "target_unreachable"));
  for (const auto& c : outcomeColumns()) {
    auto it = v.find(c.name);
    out.values.push_back(it == v.end() ? std::nullopt : it->second);
    if (out.values.back() && c.type == T::kInteger) out.values.back()->type = T::kInteger;
  }
  return out;
}

}  // namespace ppsbed::tools::batch
