// The study report (scripts/study_report.py, scripts/study_analysis.py) through its self-check
// scripts/check_study_report.py: the measures (quantiles, tornado swings and elasticities, Morris
// mu*/sigma, first-order indices) against hand calculations, and the whole report on synthetic oat,
// morris and lhs study folders.
#include <catch2/catch.hpp>

#include "test/support/process.h"

TEST_CASE("study report: measures by hand and the report of each design", "[study][report]") {
  spine_test::TempDir dir("spinesim_study_report");
  const std::string script = std::string(SPINE_SCRIPTS_DIR) + "/check_study_report.py";
  const std::string out = dir.file("out.txt");
  const int status = std::system(("python3 " + spine_test::shellQuote(script) + " > " + spine_test::shellQuote(out) + " 2>&1").c_str());
  const std::string text = spine_test::readFile(out);
  INFO(text);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(text.find(" passed, 0 failed") != std::string::npos);
}
