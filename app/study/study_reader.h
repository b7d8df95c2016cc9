// Study XML -> Study (app/study/study.h), every value checked. Format: docs/studies.md.
//
// Errors throw spine::ScenarioError (app/scenario/scenario_error.h), the same one-line form as the
// scenario reader's:  <file>:<line>: <element>[@attribute]: <what was wrong>; expected <...>
// Whether the paths lead somewhere in the base scenario is checked when the cases are built
// (app/study/case_builder.h), with messages that name the <parameter> line of the study file.
#pragma once

#include <string>

#include "app/scenario/scenario_error.h"
#include "app/study/study.h"

namespace spine::study {

Study readStudy(const std::string& path);
Study parseStudy(const std::string& xmlText, const std::string& nameForMessages);

// The base scenario's path: as written if absolute, else relative to the study file's folder.
std::string basePath(const Study& s);

}  // namespace spine::study
