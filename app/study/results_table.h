// results.csv of a study: one row per case, in case order (docs/studies.md §results.csv):
//
//   case,block,changed,<parameter>...,<output>...,status,wall_s,message
//
// case: the case folder name; block and changed: the design's structure (oat, morris; empty
// otherwise); the parameter values as written into the scenario; the outputs copied from the
// case's summary.json (exactly as written there; empty when the case did not end "ok" or the key
// is missing, which the message then says); status "ok", "failed" or "pending" (not run yet);
// wall_s the run's wall time (the only column that differs between two runs of a study).
#pragma once

#include <string>

#include "app/study/case_builder.h"
#include "app/study/study.h"

namespace spine::study {

struct GatherCounts {
  int ok = 0, failed = 0, pending = 0;
};

// Reads every case folder of OUT and writes OUT/results.csv.
GatherCounts writeResultsTable(const Study& s, const Expansion& x, const std::string& out);

// A CSV field: quoted (with doubled quotes) when it holds a comma, a quote or a line break.
std::string csvField(const std::string& s);

}  // namespace spine::study
