#include "core/config/schema.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "core/input/files.hpp"
#include "core/input/text.hpp"

namespace ppsbed::core::config {
namespace {

std::string kindName(const Node& n) {
  switch (n.kind) {
    case Kind::kMap:
      return "a map";
    case Kind::kList:
      return "a list";
    case Kind::kDouble:
      return "a number";
    case Kind::kInt:
      return "an integer";
    case Kind::kBool:
      return "true or false";
    case Kind::kString:
      return "a string";
    case Kind::kVector:
      return n.vector_size > 0 ? "a list of " + std::to_string(n.vector_size) + " numbers"
                               : "a list of numbers";
  }
  return "?";
}

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// A node that stands for a key not given (YAML::Node() is a given null).
YAML::Node kAbsent() { return YAML::Node(YAML::NodeType::Undefined); }

// The problems found in one document: all of them are reported at once.
class Problems {
 public:
  explicit Problems(const std::string& file) : file_(file) {}
  // Records one; the caller goes on with the next key.
  void add(const std::string& path, const std::string& what) {
    items_.push_back("key '" + (path.empty() ? std::string("<root>") : path) + "': " + what);
  }
  void throwIfAny() const {
    if (items_.empty()) return;
    if (items_.size() == 1) throw ConfigError(file_ + ": " + items_[0]);
    std::string msg = fmt::format("{}: {} problems: ", file_, items_.size());
    for (std::size_t i = 0; i < items_.size() && i < kListed; ++i)
      msg += (i ? "; " : "") + items_[i];
    if (items_.size() > kListed) msg += fmt::format("; and {} more", items_.size() - kListed);
    throw ConfigError(msg);
  }

 private:
  static constexpr std::size_t kListed = 20;
  const std::string& file_;
  std::vector<std::string> items_;
};

// "unknown key" with the closest name, or with every name when none is close.
std::string unknownKey(const std::string& key, const std::vector<std::string>& names) {
  if (auto m = closestMatch(key, names)) return "unknown key (did you mean '" + *m + "'?)";
  return fmt::format("unknown key; expected one of: {}", fmt::join(names, ", "));
}

std::string show(const YAML::Node& v) {
  if (!v.IsDefined() || v.IsNull()) return "nothing";
  std::string s = YAML::Dump(v);
  std::replace(s.begin(), s.end(), '\n', ' ');
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return input::quote(s);
}

// A key as text, or nothing when the key is not a scalar (`? [a, b]: 1`).
std::optional<std::string> keyText(const YAML::Node& k) {
  if (!k.IsScalar()) return std::nullopt;
  return k.Scalar();
}

std::optional<double> parseNumber(const YAML::Node& v, const Node& n, Problems& err,
                                  const std::string& path) {
  double x;
  try {
    if (!v.IsScalar()) throw YAML::Exception(YAML::Mark(), "");
    x = v.as<double>();
  } catch (const YAML::Exception&) {
    err.add(path, "expected " + kindName(n) + ", got " + show(v));
    return std::nullopt;
  }
  if (!std::isfinite(x)) {
    err.add(path, "expected a finite number, got " + show(v));
  } else if (n.min && x < *n.min) {
    err.add(path, "value " + show(v) + " is below the minimum " + YAML::Dump(numberNode(*n.min)));
  } else if (n.max && x > *n.max) {
    err.add(path, "value " + show(v) + " is above the maximum " + YAML::Dump(numberNode(*n.max)));
  } else {
    return x;
  }
  return std::nullopt;
}

YAML::Node resolveNode(const Node& n, const YAML::Node& v, Problems& err, const std::string& path);

// The keys of a map as given, each once: a key given twice, or a key that is not a name,
// is a problem (yaml-cpp keeps both and reads the first).
std::vector<std::pair<std::string, YAML::Node>> mapEntries(const YAML::Node& v, Problems& err,
                                                           const std::string& path) {
  std::vector<std::pair<std::string, YAML::Node>> out;
  std::map<std::string, int> line;
  for (const auto& kv : v) {
    const auto key = keyText(kv.first);
    if (!key) {
      err.add(join(path, "?"), "expected a key name, got " + show(kv.first));
      continue;
    }
    const int at = kv.first.Mark().line + 1;
    if (auto [it, fresh] = line.emplace(*key, at); !fresh) {
      err.add(
          join(path, *key),
          fmt::format("expected each key once, got it twice (lines {} and {})", it->second, at));
      continue;
    }
    out.emplace_back(*key, kv.second);
  }
  return out;
}

YAML::Node resolveMap(const Node& n, const YAML::Node& v, Problems& err, const std::string& path) {
  const bool given = v.IsDefined() && !v.IsNull();
  if (!given && n.optional_map) return YAML::Node(YAML::NodeType::Undefined);
  YAML::Node out(YAML::NodeType::Map);
  if (given && !v.IsMap()) {
    err.add(path, "expected a map, got " + show(v));
    return out;
  }
  const auto entries =
      given ? mapEntries(v, err, path) : std::vector<std::pair<std::string, YAML::Node>>{};
  if (n.open_map) {
    for (const auto& [key, value] : entries) {
      if (!n.names.empty() && std::find(n.names.begin(), n.names.end(), key) == n.names.end())
        err.add(join(path, key), unknownKey(key, n.names));
      else
        out[key] = resolveNode(*n.item, value, err, join(path, key));
    }
    return out;
  }
  std::vector<std::string> names;
  for (const auto& [name, child] : n.fields) names.push_back(name);
  std::map<std::string, YAML::Node> given_values;
  for (const auto& [key, value] : entries) {
    if (std::find(names.begin(), names.end(), key) != names.end()) {
      given_values[key] = value;
      continue;
    }
    err.add(join(path, key), unknownKey(key, names));
  }
  for (const auto& [name, child] : n.fields) {
    const auto it = given_values.find(name);
    const YAML::Node sub = it != given_values.end() ? it->second : kAbsent();
    YAML::Node r = resolveNode(*child, sub, err, join(path, name));
    if (r.IsDefined()) out[name] = r;
  }
  return out;
}

YAML::Node resolveScalar(const Node& n, const YAML::Node& v, Problems& err,
                         const std::string& path) {
  switch (n.kind) {
    case Kind::kDouble:
      if (auto x = parseNumber(v, n, err, path)) return numberNode(*x);
      return YAML::Node();
    case Kind::kInt: {
      const auto x = parseNumber(v, n, err, path);
      if (!x) return YAML::Node();
      if (std::floor(*x) != *x) {
        err.add(path, "expected an integer, got " + show(v));
        return YAML::Node();
      }
      return YAML::Node(static_cast<long>(*x));
    }
    case Kind::kBool: {
      try {
        if (v.IsScalar()) return YAML::Node(v.as<bool>());
      } catch (const YAML::Exception&) {
      }
      err.add(path, "expected true or false, got " + show(v));
      return YAML::Node();
    }
    case Kind::kString: {
      if (!v.IsScalar()) {
        err.add(path, "expected a string, got " + show(v));
        return YAML::Node();
      }
      std::string s = v.as<std::string>();
      if (!n.choices.empty() &&
          std::find(n.choices.begin(), n.choices.end(), s) == n.choices.end()) {
        std::string msg = "value " + input::quote(s) +
                          " is not one of: " + fmt::format("{}", fmt::join(n.choices, ", "));
        if (auto m = closestMatch(s, n.choices)) msg += " (did you mean '" + *m + "'?)";
        err.add(path, msg);
      }
      if (n.file_name && !input::isSafeName(s))
        err.add(path, fmt::format("expected {}, got {}", input::kSafeNameRule, input::quote(s)));
      return YAML::Node(s);
    }
    case Kind::kVector: {
      if (!v.IsSequence()) {
        err.add(path, "expected " + kindName(n) + ", got " + show(v));
        return YAML::Node();
      }
      if (n.vector_size > 0 && static_cast<int>(v.size()) != n.vector_size) {
        err.add(path, "expected " + kindName(n) + ", got " + std::to_string(v.size()));
        return YAML::Node();
      }
      YAML::Node out(YAML::NodeType::Sequence);
      out.SetStyle(YAML::EmitterStyle::Flow);
      Node elem = n;
      elem.kind = Kind::kDouble;
      for (std::size_t i = 0; i < v.size(); ++i)
        if (auto x = parseNumber(v[i], elem, err, join(path, std::to_string(i))))
          out.push_back(numberNode(*x));
      return out;
    }
    default:
      return YAML::Node();
  }
}

YAML::Node resolveNode(const Node& n, const YAML::Node& v, Problems& err, const std::string& path) {
  const bool given = v.IsDefined() && !v.IsNull();
  if (n.kind == Kind::kMap) return resolveMap(n, v, err, path);
  if (n.kind == Kind::kList) {
    if (!given) {
      if (n.required) err.add(path, "is required (" + n.description + ")");
      return YAML::Node(YAML::NodeType::Sequence);
    }
    YAML::Node out(YAML::NodeType::Sequence);
    if (!v.IsSequence()) {
      err.add(path, "expected a list, got " + show(v));
      return out;
    }
    for (std::size_t i = 0; i < v.size(); ++i)
      out.push_back(resolveNode(*n.item, v[i], err, join(path, std::to_string(i))));
    return out;
  }
  // A scalar key written with no value (`model:`) is not the default: it is a mistake.
  if (v.IsDefined() && v.IsNull()) {
    err.add(path, "expected " + kindName(n) +
                      (n.description.empty() ? "" : " (" + n.description + ")") + ", got nothing");
    return YAML::Node();
  }
  if (!given) {
    if (n.required) err.add(path, "is required: " + kindName(n) + " (" + n.description + ")");
    if (!n.default_value) return YAML::Node(YAML::NodeType::Undefined);  // optional: absent
    return YAML::Clone(*n.default_value);
  }
  return resolveScalar(n, v, err, path);
}

// A list index of --set (digits only, checked by childOf); past the end when too large.
std::size_t listIndex(const std::string& key) {
  std::size_t i = 0;
  const auto r = std::from_chars(key.data(), key.data() + key.size(), i);
  return r.ec == std::errc() ? i : std::numeric_limits<std::size_t>::max();
}

const Node* childOf(const Node& n, const std::string& key, std::string& error) {
  if (n.kind == Kind::kMap) {
    if (n.open_map &&
        (n.names.empty() || std::find(n.names.begin(), n.names.end(), key) != n.names.end()))
      return n.item.get();
    std::vector<std::string> names = n.names;
    for (const auto& [name, child] : n.fields) {
      if (name == key) return child.get();
      names.push_back(name);
    }
    error = unknownKey(key, names);
    return nullptr;
  }
  if (n.kind == Kind::kList || n.kind == Kind::kVector) {
    if (key.empty() || !std::all_of(key.begin(), key.end(), ::isdigit)) {
      error = "expected a list index";
      return nullptr;
    }
    return n.kind == Kind::kList ? n.item.get() : &n;
  }
  error = "is not a map or list";
  return nullptr;
}

}  // namespace

NodePtr Map(std::vector<std::pair<std::string, NodePtr>> fields, std::string description) {
  auto n = std::make_shared<Node>();
  n->kind = Kind::kMap;
  n->fields = std::move(fields);
  n->description = std::move(description);
  return n;
}
NodePtr OptionalMap(std::vector<std::pair<std::string, NodePtr>> fields, std::string description) {
  NodePtr n = Map(std::move(fields), std::move(description));
  n->optional_map = true;
  return n;
}
NodePtr Optional(NodePtr node) {
  node->default_value.reset();
  node->required = false;
  return node;
}
NodePtr OpenMap(NodePtr value, std::string description) {
  auto n = std::make_shared<Node>();
  n->kind = Kind::kMap;
  n->open_map = true;
  n->item = std::move(value);
  n->description = std::move(description);
  return n;
}
NodePtr NamedMap(std::vector<std::string> names, NodePtr value, std::string description) {
  auto n = OpenMap(std::move(value), std::move(description));
  n->names = std::move(names);
  return n;
}
NodePtr List(NodePtr item, std::string description, bool required) {
  auto n = std::make_shared<Node>();
  n->kind = Kind::kList;
  n->item = std::move(item);
  n->description = std::move(description);
  n->required = required;
  return n;
}
static NodePtr scalar(Kind k, std::optional<YAML::Node> def, std::string d,
                      std::optional<double> lo, std::optional<double> hi) {
  auto n = std::make_shared<Node>();
  n->kind = k;
  n->default_value = std::move(def);
  n->required = !n->default_value;
  n->description = std::move(d);
  n->min = lo;
  n->max = hi;
  return n;
}
NodePtr Double(double def, std::string d, std::optional<double> lo, std::optional<double> hi) {
  return scalar(Kind::kDouble, numberNode(def), std::move(d), lo, hi);
}
NodePtr RequiredDouble(std::string d, std::optional<double> lo, std::optional<double> hi) {
  return scalar(Kind::kDouble, std::nullopt, std::move(d), lo, hi);
}
NodePtr Int(long def, std::string d, std::optional<double> lo, std::optional<double> hi) {
  return scalar(Kind::kInt, YAML::Node(def), std::move(d), lo, hi);
}
NodePtr Bool(bool def, std::string d) {
  return scalar(Kind::kBool, YAML::Node(def), std::move(d), std::nullopt, std::nullopt);
}
NodePtr String(std::string def, std::string d, std::vector<std::string> choices) {
  auto n = scalar(Kind::kString, YAML::Node(def), std::move(d), std::nullopt, std::nullopt);
  n->choices = std::move(choices);
  return n;
}
NodePtr RequiredString(std::string d, std::vector<std::string> choices) {
  auto n = scalar(Kind::kString, std::nullopt, std::move(d), std::nullopt, std::nullopt);
  n->choices = std::move(choices);
  return n;
}
NodePtr Name(std::string def, std::string d) {
  auto n = String(std::move(def), std::move(d));
  n->file_name = true;
  return n;
}
NodePtr Vector(std::vector<double> def, std::string d, int size) {
  YAML::Node v(YAML::NodeType::Sequence);
  v.SetStyle(YAML::EmitterStyle::Flow);
  for (double x : def) v.push_back(numberNode(x));
  auto n = scalar(Kind::kVector, v, std::move(d), std::nullopt, std::nullopt);
  n->vector_size = size;
  return n;
}
NodePtr RequiredVector(std::string d, int size) {
  auto n = scalar(Kind::kVector, std::nullopt, std::move(d), std::nullopt, std::nullopt);
  n->vector_size = size;
  return n;
}

YAML::Node resolve(const Node& schema, const YAML::Node& doc, const std::string& file) {
  Problems problems(file);
  YAML::Node out = resolveNode(schema, doc, problems, "");
  problems.throwIfAny();
  return out;
}

namespace {
// yaml-cpp turns the double-quoted escapes \N and \_ into the single bytes 0x85 and 0xa0,
// not into UTF-8: a scalar holding one would end in an output file that cannot be written.
// `seen` holds the collections already walked, by their position in the text and their depth
// (a map and its first key, a complex one, start at the same place): an alias is the node it
// names, so nested aliases are walked once per depth, not once per expansion.
// `where` names the file (a line number is added) or the --set argument (lines = false).
std::string whereAt(const std::string& where, bool lines, std::size_t line) {
  return lines ? fmt::format("{}: line {}", where, line) : where;
}

void checkScalarsAreUtf8(const std::string& where, bool lines, const YAML::Node& n,
                         std::set<std::pair<int, int>>& seen, int depth = 0) {
  if (n.IsScalar()) {
    const std::string& v = n.Scalar();
    if (const auto bad = input::firstInvalidUtf8(v); bad != std::string::npos)
      throw ConfigError(
          input::expectedGot(whereAt(where, lines, n.Mark().line + 1),
                             "UTF-8 text (write the character itself, not the escape \\N or \\_)",
                             fmt::format("the byte 0x{:02x}", static_cast<unsigned char>(v[bad]))));
    return;
  }
  if (!n.IsMap() && !n.IsSequence()) return;
  if (!seen.insert({n.Mark().pos, depth}).second) return;
  for (const auto& child : n) {
    if (n.IsMap()) {
      checkScalarsAreUtf8(where, lines, child.first, seen, depth + 1);
      checkScalarsAreUtf8(where, lines, child.second, seen, depth + 1);
    } else {
      checkScalarsAreUtf8(where, lines, child, seen, depth + 1);
    }
  }
}

void checkScalarsAreUtf8(const std::string& where, bool lines, const YAML::Node& doc) {
  std::set<std::pair<int, int>> seen;
  checkScalarsAreUtf8(where, lines, doc, seen);
}

// YAML 1.2 allows no control character but tab and line breaks; yaml-cpp reads a NUL
// followed by text as a byte that is not UTF-8 (the sweep fuzzer's finding).
void checkPrintable(const std::string& where, bool lines, const std::string& text) {
  const auto control = std::find_if(text.begin(), text.end(), [](char c) {
    const auto b = static_cast<unsigned char>(c);
    return (b < 0x20 && c != '\t' && c != '\n' && c != '\r') || b == 0x7f;
  });
  if (control != text.end())
    throw ConfigError(input::expectedGot(
        whereAt(where, lines, input::lineOf(text, control - text.begin())),
        "printable text (YAML allows no control character but tab and line breaks)",
        fmt::format("the byte 0x{:02x}", static_cast<unsigned char>(*control))));
}
}  // namespace

void applyOverride(const Node& schema, YAML::Node& doc, const std::string& assignment) {
  if (const auto bad = input::firstInvalidUtf8(assignment); bad != std::string::npos)
    throw ConfigError(input::expectedGot(
        "--set " + input::quote(assignment), "UTF-8 text",
        fmt::format("the byte 0x{:02x}", static_cast<unsigned char>(assignment[bad]))));
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set '" + assignment + "': expected key.path=value");
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  std::vector<std::string> keys;
  std::stringstream ss(path);
  for (std::string k; std::getline(ss, k, '.');) keys.push_back(k);

  const std::string where = "--set " + input::quote(assignment);
  checkPrintable(where, false, assignment);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError("--set " + path + ": cannot parse value '" + text + "': " + e.what());
  }
  checkScalarsAreUtf8(where, false, value);
  const Node* n = &schema;
  std::string walked;
  // yaml-cpp nodes are handles: walk with fresh handles so assignment writes into `doc`.
  std::vector<YAML::Node> chain{doc};
  for (std::size_t i = 0; i < keys.size(); ++i) {
    std::string err;
    const Node* next = childOf(*n, keys[i], err);
    walked = join(walked, keys[i]);
    if (!next) throw ConfigError("--set " + path + ": key '" + walked + "': " + err);
    // The value is checked where it is given: "--set k=v: key 'k': expected a number, got 'v'".
    // An element of a vector (robot.position.2=1.25) is checked as one number of it.
    if (i + 1 == keys.size()) {
      Node element = *next;
      if (n->kind == Kind::kVector) element.kind = Kind::kDouble;
      const std::string where = "--set " + assignment;
      Problems problems(where);
      resolveNode(element, value, problems, walked);
      problems.throwIfAny();
    }
    YAML::Node cur = chain.back();
    const bool is_index = n->kind == Kind::kList || n->kind == Kind::kVector;
    if (i + 1 == keys.size()) {
      if (is_index) {
        const std::size_t idx = listIndex(keys[i]);
        if (!cur.IsSequence() || idx >= cur.size())
          throw ConfigError("--set " + path + ": key '" + walked + "': no element " + keys[i]);
        cur[idx] = value;
      } else {
        cur[keys[i]] = value;
      }
    } else {
      YAML::Node child;
      if (is_index) {
        const std::size_t idx = listIndex(keys[i]);
        if (!cur.IsSequence() || idx >= cur.size())
          throw ConfigError("--set " + path + ": key '" + walked + "': no element " + keys[i]);
        child = cur[idx];
      } else {
        if (!cur[keys[i]].IsDefined() || cur[keys[i]].IsNull())
          cur[keys[i]] = YAML::Node(YAML::NodeType::Map);
        child = cur[keys[i]];
      }
      chain.push_back(child);
    }
    n = next;
  }
}

YAML::Node loadFile(const std::string& path) {
  if (!ppsbed::core::input::pathExists(path))
    throw ConfigError(path + ": cannot open file (no such file)");
  const std::string text = input::readInputFileAs<ConfigError>(path, "YAML file", kMaxYamlBytes);
  // YAML is UTF-8 here; yaml-cpp does not check, and a byte that is not would end in an
  // output file (config.yaml, the JSON of a batch plan) that cannot be written.
  if (const auto bad = input::firstInvalidUtf8(text); bad != std::string::npos)
    throw ConfigError(input::expectedGot(
        fmt::format("{}: line {}", path, input::lineOf(text, bad)), "UTF-8 text",
        fmt::format("the byte 0x{:02x}", static_cast<unsigned char>(text[bad]))));
  checkPrintable(path, true, text);
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(path + ": line " + std::to_string(e.mark.line + 1) +
                      ": YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": cannot read YAML: " + input::quote(e.what()));
  }
  if (!doc.IsDefined() || doc.IsNull()) return YAML::Node(YAML::NodeType::Map);
  checkScalarsAreUtf8(path, true, doc);
  if (!doc.IsMap())
    throw ConfigError(
        input::expectedGot(path, "a map of keys at the root of the file",
                           doc.IsSequence() ? "a list" : "a single value " + show(doc)));
  return doc;
}

YAML::Node numberNode(double x) {
  char text[32];
  const auto r = std::to_chars(text, text + sizeof text, x);
  return YAML::Node(std::string(text, r.ptr));
}

std::string toYaml(const YAML::Node& node) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << node;
  return std::string(out.c_str()) + "\n";
}

std::string describe(const Node& schema) {
  std::string out;
  std::function<void(const Node&, const std::string&)> walk = [&](const Node& n,
                                                                  const std::string& path) {
    if (n.kind == Kind::kMap && !n.open_map) {
      for (const auto& [name, child] : n.fields) walk(*child, join(path, name));
      return;
    }
    std::string def = n.default_value ? show(*n.default_value) : (n.required ? "(required)" : "-");
    std::string type = kindName(n);
    if (n.kind == Kind::kList) type = "a list";
    if (n.open_map) type = "a map of names to " + kindName(*n.item);
    out += path + "\t" + type + "\t" + def + "\t" + n.description + "\n";
    if (n.kind == Kind::kList && n.item) walk(*n.item, path + ".N");
  };
  walk(schema, "");
  return out;
}

std::optional<std::string> closestMatch(const std::string& word,
                                        const std::vector<std::string>& candidates) {
  auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      cur[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j)
        cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
      std::swap(prev, cur);
    }
    return prev[b.size()];
  };
  std::optional<std::string> best;
  std::size_t best_d = std::string::npos;
  for (const auto& c : candidates) {
    const std::size_t d = distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  if (!best || best_d > std::max<std::size_t>(2, word.size() / 3)) return std::nullopt;
  return best;
}

}  // namespace ppsbed::core::config
