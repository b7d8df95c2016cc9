// Study -> cases: each a complete, resolved scenario (docs/studies.md §Cases).
//
// The base scenario's XML document is copied for every case, the <set> values and the case's
// parameter values are written into it by their attribute paths, and the result is read by the
// scenario reader (so a case is checked exactly as a scenario file would be) and written out with
// every setting explicit (app/scenario/scenario_writer.h). All cases are built and checked before
// anything runs; a case that is not a valid scenario is an error naming the study file's line.
#pragma once

#include <string>
#include <vector>

#include "app/study/design.h"
#include "app/study/study.h"

namespace spine::study {

struct Case {
  int index = 0;
  DesignPoint point;
  std::vector<std::string> values;   // per parameter, as written into the scenario
  std::string scenario_xml;          // the complete scenario of this case
};

struct Expansion {
  std::vector<std::string> base_values;   // per parameter, its value in the base case
  std::vector<Case> cases;
};

// Throws ScenarioError (the study's or the base scenario's file and line).
Expansion expandStudy(const Study& study);

// The folder name of case `index` of `count`: zero-padded to at least 4 digits ("0007").
std::string caseFolderName(int index, int count);

}  // namespace spine::study
