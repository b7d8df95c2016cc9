// Study files with mistakes (app/study/study_reader.*, app/study/attribute_path.*,
// app/study/case_builder.*): each must stop with one message naming the file, the line and the
// element (docs/studies.md §Error messages), before any case runs. Also the attribute paths on
// their own: their syntax, and setting a value in a scenario document.
#include <catch2/catch.hpp>

#include <tinyxml2.h>

#include "app/scenario/scenario_error.h"
#include "app/study/attribute_path.h"
#include "app/study/case_builder.h"
#include "app/study/study_reader.h"

using namespace spine::study;
using spine::ScenarioError;

namespace {

const std::string kStatic = std::string(SPINE_DATA_DIR) + "/scenarios/static_check.xml";
const std::string kFlexion = std::string(SPINE_DATA_DIR) + "/scenarios/flexion.xml";

// A study around `body` (from line 2 on) with the given base scenario.
std::string studyWith(const std::string& body, const std::string& base = kStatic) {
  return "<study name=\"t\" base=\"" + base + "\">\n" + body + "\n</study>\n";
}

// The error that parsing (and, with `expand`, building the cases of) a study gives.
ScenarioError errorOf(const std::string& text, bool expand = false) {
  try {
    const Study s = parseStudy(text, "t.xml");
    if (expand) expandStudy(s);
  } catch (const ScenarioError& e) {
    return e;
  }
  FAIL("no error for:\n" << text);
  throw std::logic_error("unreachable");
}

const char* kOk = "<output key=\"results.weight_N\"/>\n<design type=\"oat\"/>";

}  // namespace

TEST_CASE("attribute paths: steps, predicates and the attribute", "[study][path]") {
  const AttributePath p = parseAttributePath("muscles/stim[@target='abdominal'][@phase]@value");
  REQUIRE(p.steps.size() == 2);
  CHECK(p.steps[0].element == "muscles");
  CHECK(p.steps[1].element == "stim");
  REQUIRE(p.steps[1].predicates.size() == 2);
  CHECK(p.steps[1].predicates[0].first == "target");
  CHECK(*p.steps[1].predicates[0].second == "abdominal");
  CHECK(!p.steps[1].predicates[1].second);
  CHECK(p.attribute == "value");
  CHECK(parseAttributePath("@name").steps.empty());

  for (const char* bad : {"", "subject", "subject@", "subject/@mass", "stim[target='x']@value", "stim[@target='x@value",
                          "subject@mass/x", "1subject@mass"}) {
    INFO(bad);
    CHECK_THROWS_AS(parseAttributePath(bad), PathError);
  }
}

TEST_CASE("attribute paths: set, create, ambiguous", "[study][path]") {
  tinyxml2::XMLDocument doc;
  doc.Parse("<scenario name=\"x\">\n<muscles trunk=\"true\" legs=\"false\">\n<stim target=\"back\" value=\"0.1\"/>\n"
            "<stim target=\"RA\" value=\"0.2\"/>\n</muscles>\n<stop time=\"1\"/>\n<stop event=\"heel_liftoff\"/>\n</scenario>");
  setAttribute(doc, parseAttributePath("muscles/stim[@target='RA']@value"), "0.3");
  CHECK(*attributeValue(doc, parseAttributePath("muscles/stim[@target='RA']@value")) == "0.3");
  CHECK(*attributeValue(doc, parseAttributePath("muscles/stim[@target='back']@value")) == "0.1");
  // a missing element with [@a='v'] predicates is created with them
  setAttribute(doc, parseAttributePath("discs/level[@name='L4L5']@variant"), "linear-H");
  const tinyxml2::XMLElement* level = doc.RootElement()->FirstChildElement("discs")->FirstChildElement("level");
  REQUIRE(level);
  CHECK(std::string(level->Attribute("name")) == "L4L5");
  CHECK(std::string(level->Attribute("variant")) == "linear-H");
  CHECK(*attributeValue(doc, parseAttributePath("stop[@time]@time")) == "1");
  try {
    setAttribute(doc, parseAttributePath("stop@time"), "2");
    FAIL("no error");
  } catch (const PathError& e) {
    CHECK(std::string(e.what()).find("matches 2 elements") != std::string::npos);
    CHECK(std::string(e.what()).find("lines 6, 7") != std::string::npos);
  }
  CHECK_THROWS_AS(setAttribute(doc, parseAttributePath("muscles/stim@value"), "0"), PathError);
}

TEST_CASE("study errors name the file, the line and the element", "[study][reader]") {
  struct Bad {
    std::string text;
    bool expand;
    int line;
    std::string where, piece;
  };
  const std::vector<Bad> cases = {
      {"<studdy name=\"t\" base=\"x\"/>", false, 1, "studdy", "<study> as the root element"},
      {studyWith(std::string("<paramter name=\"m\" path=\"subject@mass\" min=\"1\" max=\"2\"/>\n") + kOk), false, 2,
       "paramter", "did you mean \"parameter\""},
      {studyWith(std::string("<parameter name=\"m\" path=\"subject@mass\" mn=\"1\" max=\"2\"/>\n") + kOk), false, 2,
       "parameter@mn", "unknown attribute (did you mean \"min\"?)"},
      {studyWith(std::string("<parameter name=\"m\"\n path=\"subject[mass\" min=\"1\" max=\"2\"/>\n") + kOk), false, 3,
       "parameter@path", "malformed path"},
      {studyWith(std::string("<parameter name=\"m\" path=\"subject@mass\" max=\"2\"/>\n") + kOk), false, 2,
       "parameter@min", "missing required attribute"},
      {studyWith(std::string("<parameter name=\"m\" path=\"subject@mass\" min=\"3\" max=\"2\"/>\n") + kOk), false, 2,
       "parameter@max", "is not above min"},
      {studyWith(std::string("<parameter name=\"status\" path=\"subject@mass\" min=\"1\" max=\"2\"/>\n") + kOk), false, 2,
       "parameter@name", "a column results.csv has anyway"},
      {studyWith("<parameter name=\"m\" path=\"subject@mass\" min=\"60\" max=\"80\"/>\n<design type=\"morris\" levels=\"3\"/>\n"
                 "<output key=\"t_end_s\"/>"),
       false, 3, "design@levels", "an even number of levels"},
      {studyWith("<parameter name=\"m\" path=\"subject@mass\" min=\"60\" max=\"80\"/>\n<design type=\"oat\" samples=\"3\"/>\n"
                 "<output key=\"t_end_s\"/>"),
       false, 3, "design@samples", "does not apply to a oat design"},
      {studyWith("<parameter name=\"m\" path=\"subject@mass\" distribution=\"normal\" mean=\"70\" sd=\"5\"/>\n<design type=\"grid\"/>\n"
                 "<output key=\"t_end_s\"/>"),
       false, 2, "parameter", "has no range [min, max]"},
      {studyWith("<parameter name=\"m\" path=\"subject@mass\" min=\"60\" max=\"80\"/>\n<output key=\"t_end_s\"/>"), false, 1,
       "study", "no <design>"},
      // paths that lead nowhere in the base scenario, or to two elements
      {studyWith(std::string("<parameter name=\"kp\" path=\"muscles/lambda@kp\" min=\"1\" max=\"2\"/>\n") + kOk), true, 2,
       "parameter@path", "has no value at muscles/lambda@kp"},
      {studyWith(std::string("<parameter name=\"T\" path=\"stop@threshold\" min=\"0.1\" max=\"1\"/>\n") + kOk, kFlexion), true, 2,
       "parameter@path", "matches 2 elements"},
      // a value the scenario reader refuses: the message names the parameter's line and the reader's problem
      {studyWith("<parameter name=\"m\" path=\"subject@mass\" min=\"60\" max=\"300\"/>\n<design type=\"grid\" levels=\"2\"/>\n"
                 "<output key=\"t_end_s\"/>"),
       true, 2, "parameter", "subject@mass: 300 kg is out of range"},
      {studyWith("<set path=\"stop@time\" value=\"-1\"/>\n<parameter name=\"m\" path=\"subject@mass\" min=\"60\" max=\"70\"/>\n" +
                 std::string(kOk)),
       true, 2, "set@value", "stop@time"},
      {studyWith(std::string("<parameter name=\"m\" path=\"subject@mass\" min=\"60\" max=\"80\"/>\n") + kOk, "/nonexistent/x.xml"),
       true, 0, "file", "cannot open"},
  };
  for (const Bad& b : cases) {
    INFO(b.text);
    const ScenarioError e = errorOf(b.text, b.expand);
    INFO(e.what());
    CHECK(e.line() == b.line);
    CHECK(e.where() == b.where);
    CHECK(std::string(e.what()).find(b.piece) != std::string::npos);
    CHECK(std::string(e.what()).find("; expected ") != std::string::npos);
  }
}

TEST_CASE("a study's cases are complete scenarios with the parameter values", "[study][reader]") {
  const Study s = parseStudy(studyWith("<set path=\"stop@time\" value=\"0.2\"/>\n"
                                       "<parameter name=\"m\" path=\"subject@mass\" min=\"60\" max=\"80\"/>\n"
                                       "<parameter name=\"sex\" path=\"subject@sex\" values=\"male female\"/>\n"
                                       "<design type=\"oat\"/>\n<output key=\"results.weight_N\"/>"),
                             "t.xml");
  const Expansion x = expandStudy(s);
  REQUIRE(x.base_values == std::vector<std::string>{"68", "male"});
  REQUIRE(x.cases.size() == 4);   // base, mass 60, mass 80, female
  CHECK(x.cases[2].values == std::vector<std::string>{"80", "male"});
  CHECK(x.cases[2].scenario_xml.find("<subject mass=\"80\" height=\"1.78\" sex=\"male\"/>") != std::string::npos);
  CHECK(x.cases[3].scenario_xml.find("sex=\"female\"") != std::string::npos);
  CHECK(x.cases[0].scenario_xml.find("<stop time=\"0.2\"/>") != std::string::npos);
  CHECK(caseFolderName(3, 4) == "0003");
  CHECK(caseFolderName(12345, 20000) == "12345");
}
