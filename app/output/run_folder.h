// The output folder of one run. At the start the run claims it: the folder is created, the files
// an earlier run left there (timeseries.csv, timeseries.sto, summary.json) are removed, and a
// summary.json with "end_reason": "running" is written at once -- so a stale summary can never
// pass for the new run's, and a run that dies without a word (SIGKILL, power loss) leaves a
// summary that says it never finished. The final summary replaces it atomically.
#pragma once

#include <string>

#include "app/output/json_writer.h"
#include "app/scenario/scenario.h"

namespace spine {

// The files a run writes into its folder (removed when a new run claims the folder).
const char* const kRunOutputFiles[] = {"timeseries.csv", "timeseries.sto", "summary.json"};

// The first keys of every summary.json: scenario, file, variant.
Json summaryIdentity(const Scenario& sc);

// Creates `dir` with its parents (throws OutputError with the system's reason, e.g. "cannot
// create folder a/b: Permission denied"), removes the old outputs and writes the "running"
// summary: `identity` (scenario, file, variant) plus end_reason and a message.
void claimRunFolder(const std::string& dir, Json identity);

// DIR/summary.json, written atomically (temporary file + rename); throws OutputError.
void writeSummary(const std::string& dir, const Json& summary);

}  // namespace spine
