#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/config/schema.hpp"

namespace cfg = ppsbed::core::config;

namespace {
cfg::NodePtr schema() {
  return cfg::Map(
      {{"duration_s", cfg::Double(10.0, "run length", 0.0)},
       {"control",
        cfg::Map({{"avoidance", cfg::Bool(true, "reshape bounds")},
                  {"solver", cfg::String("active_set", "solver", {"active_set", "ipopt"})},
                  {"x_d", cfg::Vector({0, 0, 0}, "target", 3)}})},
       {"keyframes", cfg::List(cfg::Map({{"t", cfg::RequiredDouble("time")}}))}});
}

std::string errorOf(const std::string& text) {
  try {
    cfg::resolve(*schema(), YAML::Load(text), "scen.yaml");
  } catch (const cfg::ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(SchemaBadInput, UnknownKeySuggests) {
  const std::string e = errorOf("control: {avoidence: true}");
  EXPECT_NE(e.find("scen.yaml"), std::string::npos);
  EXPECT_NE(e.find("control.avoidence"), std::string::npos);
  EXPECT_NE(e.find("did you mean 'avoidance'"), std::string::npos);
}

TEST(SchemaBadInput, OutOfRange) {
  const std::string e = errorOf("duration_s: -1");
  EXPECT_NE(e.find("duration_s"), std::string::npos);
  EXPECT_NE(e.find("minimum"), std::string::npos);
}

TEST(SchemaBadInput, WrongTypes) {
  EXPECT_NE(errorOf("duration_s: abc").find("expected a number"), std::string::npos);
  EXPECT_NE(errorOf("control: {avoidance: 3}").find("true or false"), std::string::npos);
  EXPECT_NE(errorOf("control: {x_d: [1, 2]}").find("3 numbers"), std::string::npos);
  EXPECT_NE(errorOf("control: {solver: ipot}").find("did you mean 'ipopt'"), std::string::npos);
  EXPECT_NE(errorOf("duration_s: .nan").find("finite"), std::string::npos);
}

TEST(SchemaBadInput, MissingRequired) {
  const std::string e = errorOf("keyframes: [{}]");
  EXPECT_NE(e.find("keyframes.0.t"), std::string::npos);
  EXPECT_NE(e.find("required"), std::string::npos);
}

TEST(SchemaBadInput, OverrideUnknownKey) {
  YAML::Node doc(YAML::NodeType::Map);
  try {
    cfg::applyOverride(*schema(), doc, "control.solvr=ipopt");
    FAIL() << "no error";
  } catch (const cfg::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'solver'"), std::string::npos);
  }
  EXPECT_THROW(cfg::applyOverride(*schema(), doc, "no_equals_sign"), cfg::ConfigError);
}

TEST(SchemaBadInput, OverrideValueIsBlamedOnTheSetArgument) {
  // The file is valid; the bad value comes from the command line and must be named so.
  YAML::Node doc = YAML::Load("duration_s: 3");
  for (const std::string& set :
       {std::string("duration_s=abc"), std::string("duration_s=-2"),
        std::string("control.x_d=[1, 2]"), std::string("keyframes.0.t=x")}) {
    YAML::Node d = YAML::Clone(doc);
    if (set.rfind("keyframes", 0) == 0) d = YAML::Load("keyframes: [{t: 1}]");
    try {
      cfg::applyOverride(*schema(), d, set);
      FAIL() << set << ": no error";
    } catch (const cfg::ConfigError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("--set " + set + ": key '", 0), 0u) << what;
      EXPECT_EQ(what.find("scen.yaml"), std::string::npos) << what;
    }
  }
}

TEST(SchemaBadInput, NamedMapListsItsNames) {
  auto s = cfg::Map(
      {{"valence", cfg::NamedMap({"head", "l_hand", "r_hand"}, cfg::Double(0.0, "θ", -1, 1))}});
  try {
    cfg::resolve(*s, YAML::Load("valence: {nose: 1}"), "scen.yaml");
    FAIL() << "no error";
  } catch (const cfg::ConfigError& e) {
    EXPECT_STREQ(
        e.what(),
        "scen.yaml: key 'valence.nose': unknown key; expected one of: head, l_hand, r_hand");
  }
  YAML::Node doc(YAML::NodeType::Map);
  try {
    cfg::applyOverride(*s, doc, "valence.l_hnd=1");
    FAIL() << "no error";
  } catch (const cfg::ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "--set valence.l_hnd: key 'valence.l_hnd': unknown key (did you mean 'l_hand'?)");
  }
}

TEST(SchemaBadInput, FileErrors) {
  EXPECT_THROW(cfg::loadFile("/nonexistent/x.yaml"), cfg::ConfigError);
}

// Issue 19 / 17: every problem of a file in one error, not only the first.
TEST(SchemaBadInput, EveryBadKeyIsReportedAtOnce) {
  const std::string e =
      errorOf("duraton_s: 1\ncontrol: {avoidence: true, solver: qp, x_d: [1, 2]}\n");
  EXPECT_NE(e.find("scen.yaml: 4 problems: "), std::string::npos) << e;
  EXPECT_NE(e.find("key 'duraton_s': unknown key (did you mean 'duration_s'?)"), std::string::npos)
      << e;
  EXPECT_NE(e.find("key 'control.avoidence'"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'control.solver': value 'qp' is not one of"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'control.x_d': expected a list of 3 numbers, got 2"), std::string::npos)
      << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << "one line";
}

TEST(SchemaBadInput, ManyProblemsAreListedUpToALimit) {
  std::string text;
  for (int i = 0; i < 50; ++i) text += "bad" + std::to_string(i) + ": 1\n";
  const std::string e = errorOf(text);
  EXPECT_NE(e.find("50 problems"), std::string::npos) << e;
  EXPECT_NE(e.find("and 30 more"), std::string::npos) << e;
}

// yaml-cpp keeps both entries of a key given twice and reads the first: refused instead.
TEST(SchemaBadInput, AKeyGivenTwiceIsRefused) {
  const std::string e = errorOf("duration_s: 1\ncontrol: {avoidance: true}\nduration_s: 2\n");
  EXPECT_NE(e.find("key 'duration_s': expected each key once, got it twice (lines 1 and 3)"),
            std::string::npos)
      << e;
}

// `solver:` with no value used to mean the default: a silent default for a mistake.
TEST(SchemaBadInput, AScalarKeyWithoutValueIsRefused) {
  const std::string e = errorOf("control:\n  solver:\n");
  EXPECT_NE(e.find("key 'control.solver': expected a string (solver), got nothing"),
            std::string::npos)
      << e;
  EXPECT_EQ(errorOf("control:\nkeyframes:\n"), "") << "maps and lists may be empty";
}

TEST(SchemaBadInput, KeysThatAreNotNamesAreRefused) {
  const std::string e = errorOf("? [a, b]\n: 1\n");
  EXPECT_NE(e.find("expected a key name"), std::string::npos) << e;
}

TEST(SchemaBadInput, LongTokensAreQuotedShort) {
  const std::string big(200000, 'x');
  const std::string e = errorOf("control: {solver: " + big + "}");
  EXPECT_NE(e.find("(200000 bytes)"), std::string::npos) << e.substr(0, 300);
  EXPECT_LT(e.size(), 400u);
}

TEST(SchemaBadInput, NamesMustStayInTheirFolder) {
  const auto s = cfg::Map({{"name", cfg::Name("scenario", "a name")}});
  for (const char* bad : {"../../etc", "a/b", "..", ".hidden", "-rf"}) {
    try {
      cfg::resolve(*s, YAML::Load(std::string("name: '") + bad + "'"), "s.yaml");
      ADD_FAILURE() << bad;
    } catch (const cfg::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("key 'name': expected a name of letters"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_EQ(cfg::resolve(*s, YAML::Load("name: static_reach"), "s.yaml")["name"].as<std::string>(),
            "static_reach");
}

namespace {
std::string loadError(const std::string& path) {
  try {
    cfg::loadFile(path);
  } catch (const cfg::ConfigError& e) {
    return e.what();
  }
  return "";
}
std::string tempYaml(const std::string& name, const std::string& text) {
  const std::string p = testing::TempDir() + "/" + name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}
}  // namespace

TEST(SchemaBadInput, AFolderIsNotAYamlFile) {
  const std::string dir = testing::TempDir() + "/folder.yaml";
  std::filesystem::create_directories(dir);
  const std::string e = loadError(dir);
  EXPECT_NE(e.find("folder.yaml: expected a YAML file (a regular file), got a folder"),
            std::string::npos)
      << e;
}

TEST(SchemaBadInput, TheRootMustBeAMap) {
  EXPECT_NE(loadError(tempYaml("scalar.yaml", "just a string\n"))
                .find("expected a map of keys at the root of the file, got a single value"),
            std::string::npos);
  EXPECT_NE(loadError(tempYaml("list.yaml", "- 1\n- 2\n")).find("got a list"), std::string::npos);
  EXPECT_TRUE(cfg::loadFile(tempYaml("empty.yaml", "")).IsMap());
}

TEST(SchemaBadInput, BytesThatAreNotUtf8AreRefusedWithTheirLine) {
  const std::string e = loadError(tempYaml("latin1.yaml", "name: a\ndescription: caf\xe9\n"));
  EXPECT_NE(e.find("latin1.yaml: line 2: expected UTF-8 text, got the byte 0xe9"),
            std::string::npos)
      << e;
  YAML::Node doc(YAML::NodeType::Map);
  try {
    cfg::applyOverride(*schema(), doc, "control.solver=\xff");
    ADD_FAILURE();
  } catch (const cfg::ConfigError& err) {
    EXPECT_NE(std::string(err.what()).find("expected UTF-8 text, got the byte 0xff"),
              std::string::npos);
  }
}

TEST(SchemaBadInput, AHugeListIndexInASetIsAnError) {
  YAML::Node doc = YAML::Load("keyframes: [{t: 1}]");
  EXPECT_THROW(cfg::applyOverride(*schema(), doc, "keyframes.99999999999999999999999.t=2"),
               cfg::ConfigError);
}

TEST(SchemaBadInput, ControlBytesAreRefusedWithTheirLine) {
  // A NUL followed by text is what yaml-cpp turned into the byte 0xa0 (the sweep fuzzer).
  const std::string e =
      loadError(tempYaml("nul.yaml", std::string("name: a\ndescription: n\0_ame\n", 27)));
  EXPECT_NE(e.find("nul.yaml: line 2: expected printable text"), std::string::npos) << e;
  EXPECT_NE(e.find("got the byte 0x00"), std::string::npos) << e;
  EXPECT_NE(loadError(tempYaml("ff.yaml", "name: a\f\n")).find("line 1: expected printable"),
            std::string::npos);
  EXPECT_TRUE(cfg::loadFile(tempYaml("tabs.yaml", "name: a\t\r\ndescription: b\n")).IsMap())
      << "tab and CR LF are text";
}

TEST(SchemaBadInput, EscapesThatYamlCppWritesAsBytesThatAreNotUtf8AreRefused) {
  for (const char* escape : {"\\N", "\\_"}) {
    const std::string e = loadError(tempYaml(
        "escape.yaml", std::string("name: a\nkeyframes:\n  - {t: \"x") + escape + "\"}\n"));
    EXPECT_NE(e.find("escape.yaml: line 3: expected UTF-8 text"), std::string::npos)
        << escape << ": " << e;
  }
  YAML::Node doc(YAML::NodeType::Map);
  try {
    cfg::applyOverride(*schema(), doc, "description=\"a\\Nb\"");
    ADD_FAILURE() << "the escape came through --set";
  } catch (const cfg::ConfigError& err) {
    EXPECT_NE(std::string(err.what()).find("expected UTF-8 text"), std::string::npos) << err.what();
  }
  EXPECT_THROW(cfg::applyOverride(*schema(), doc, std::string("description=a\0b", 15)),
               cfg::ConfigError);
  EXPECT_EQ(cfg::loadFile(tempYaml("nbsp.yaml",
                                   "description: \"a\xc2\xa0"
                                   "b\"\n"))["description"]
                .as<std::string>(),
            "a\xc2\xa0"
            "b")
      << "the character itself is UTF-8";
}

TEST(SchemaBadInput, NestedAliasesAreCheckedWithoutExpandingThem) {
  std::string text = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  for (char c = 'b'; c <= 'z'; ++c) {  // 10^25 scalars once expanded
    text += std::string(1, c) + ": &" + c + " [";
    for (int i = 0; i < 10; ++i) text += std::string(i ? ", *" : "*") + static_cast<char>(c - 1);
    text += "]\n";
  }
  EXPECT_TRUE(cfg::loadFile(tempYaml("aliases.yaml", text)).IsMap());
}
