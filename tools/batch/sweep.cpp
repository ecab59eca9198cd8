#include "tools/batch/sweep.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <sstream>

#include "core/input/files.hpp"
#include "scenarios/scenario.hpp"

namespace ppsbed::tools::batch {
namespace cfg = core::config;

namespace {
[[noreturn]] void fail(const std::string& file, const std::string& key, const std::string& msg) {
  throw cfg::ConfigError(file + ": key '" + key + "': " + msg);
}

// JSON text of a plan or a run's parameters. cfg::loadFile refuses what made yaml-cpp hand
// over bytes that are not UTF-8 (a NUL, the escapes \N and \_: the sweep fuzzer's finding),
// on which nlohmann's dump() throws; should another way appear, they are written as U+FFFD.
std::string textOf(const nlohmann::ordered_json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string lastSegment(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

// Characters kept in a run id; others become '-'.
std::string slug(const std::string& s) {
  std::string out;
  for (char c : s) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' ||
                      c == '_' || c == '=' || c == '+';
    out.push_back(keep ? c : '-');
  }
  return out;
}
// A run id is a folder name (at most 255 bytes, and the log adds ".log"): a longer one keeps
// its first kKeptBytes and ends with a hash of the whole, so it stays unique and stable.
std::string boundedId(const std::string& id) {
  constexpr std::size_t kMaxBytes = 120, kKeptBytes = 100;
  if (id.size() <= kMaxBytes) return id;
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a
  for (unsigned char c : id) h = (h ^ c) * 1099511628211ull;
  return fmt::format("{}~{:016x}", id.substr(0, kKeptBytes), h);
}
}  // namespace

cfg::NodePtr sweepSchema() {
  static const cfg::NodePtr schema = cfg::Map({
      {"name", cfg::Name("sweep", "a short name (default output folder runs/sweep_<name>)")},
      {"description", cfg::String("", "what the sweep is for")},
      {"scenario", cfg::RequiredString("the base scenario file, relative to the sweep file")},
      {"set", cfg::List(cfg::String("", "a.b=value"),
                        "overrides applied to every run (before the parameters)")},
      {"parameters",
       cfg::OpenMap(
           cfg::List(cfg::String("", "one value (YAML scalar)"), "", true),
           "dotted scenario key (several joined by ',' take the same value) → list of values")},
      {"seeds", cfg::List(cfg::Int(1, "a seed", 0, 9.2e18),
                          "seeds of every combination (empty: the scenario's seed)")},
  });
  return schema;
}

Sweep loadSweep(const std::string& path) {
  const YAML::Node doc = cfg::loadFile(path);
  const YAML::Node r = cfg::resolve(*sweepSchema(), doc, path);
  Sweep s;
  s.file = path;
  s.name = r["name"].as<std::string>();
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  const std::string scenario = r["scenario"].as<std::string>();
  if (scenario.empty()) fail(path, "scenario", "expected a scenario file, got an empty string");
  s.scenario = std::filesystem::path(scenario).is_absolute()
                   ? scenario
                   : (base / scenario).lexically_normal().string();
  if (!ppsbed::core::input::pathExists(s.scenario))
    fail(path, "scenario", "file '" + s.scenario + "' does not exist");
  for (const auto& v : r["set"]) {
    const std::string a = v.as<std::string>();
    if (a.find('=') == std::string::npos)
      fail(path, "set", "expected key.path=value, got '" + a + "'");
    s.set.push_back(a);
  }
  for (const auto& kv : r["parameters"]) {
    SweepParameter p;
    p.name = kv.first.as<std::string>();
    std::stringstream ss(p.name);
    for (std::string k; std::getline(ss, k, ',');) {
      k.erase(0, k.find_first_not_of(" \t"));
      k.erase(k.find_last_not_of(" \t") + 1);
      if (k.empty() || k.find('=') != std::string::npos)
        fail(path, "parameters." + p.name, "expected dotted scenario keys separated by ','");
      if (k == "seed")
        fail(path, "parameters." + p.name, "list seeds under 'seeds', not as a parameter");
      p.keys.push_back(k);
    }
    for (const auto& v : kv.second) p.values.push_back(v.as<std::string>());
    if (p.values.empty()) fail(path, "parameters." + p.name, "expected a non-empty list of values");
    s.parameters.push_back(std::move(p));
  }
  for (const auto& v : r["seeds"]) s.seeds.push_back(v.as<long>());
  return s;
}

std::vector<SweepRun> expandSweep(const Sweep& s) {
  std::size_t combos = 1;
  for (const auto& p : s.parameters) combos *= p.values.size();
  const std::vector<long> seeds = s.seeds.empty() ? std::vector<long>{-1} : s.seeds;
  std::vector<SweepRun> runs;
  for (std::size_t c = 0; c < combos; ++c) {
    // Mixed-radix digits of c, the first parameter most significant.
    std::vector<std::size_t> digit(s.parameters.size());
    std::size_t rest = c;
    for (std::size_t i = s.parameters.size(); i-- > 0;) {
      digit[i] = rest % s.parameters[i].values.size();
      rest /= s.parameters[i].values.size();
    }
    for (long seed : seeds) {
      SweepRun r;
      r.index = static_cast<int>(runs.size());
      r.seed = seed;
      r.overrides = s.set;
      r.parameters = nlohmann::ordered_json::object();
      std::string id = fmt::format("{:04d}", r.index);
      for (std::size_t i = 0; i < s.parameters.size(); ++i) {
        const SweepParameter& p = s.parameters[i];
        const std::string& v = p.values[digit[i]];
        std::string label;
        for (const auto& k : p.keys) {
          r.overrides.push_back(k + "=" + v);
          if (!label.empty()) label.append("+");
          label.append(lastSegment(k));
        }
        r.parameters[p.name] = v;
        id.append("_").append(slug(fmt::format("{}={}", label, v)));
      }
      if (seed >= 0) {
        r.parameters["seed"] = seed;
        id += "_s" + std::to_string(seed);
      }
      r.id = boundedId(id);
      runs.push_back(std::move(r));
    }
  }
  return runs;
}

void validateSweep(const Sweep& s, const std::vector<SweepRun>& runs) {
  for (const SweepRun& r : runs) {
    std::vector<std::string> sets = r.overrides;
    if (r.seed >= 0) sets.push_back("seed=" + std::to_string(r.seed));
    try {
      scenarios::loadScenario(s.scenario, sets);
    } catch (const cfg::ConfigError& e) {
      throw cfg::ConfigError(s.file + ": run " + r.id + " (" + textOf(r.parameters) +
                             "): " + e.what());
    }
  }
}

std::string planOf(const Sweep& s, const std::vector<SweepRun>& runs) {
  nlohmann::ordered_json j;
  j["scenario"] = s.scenario;
  j["runs"] = nlohmann::ordered_json::array();
  for (const SweepRun& r : runs)
    j["runs"].push_back({{"id", r.id}, {"overrides", r.overrides}, {"seed", r.seed}});
  return textOf(j);
}

}  // namespace ppsbed::tools::batch
