// Runs the cases of a study as child processes, N at a time (docs/studies.md §Running).
//
// Each case is `spinesim run CASE/scenario.xml --out CASE --quiet`, started with posix_spawn and a
// real argument vector (no shell), its stdout and stderr in CASE/log.txt. When it ends, its
// status.json is written: "ok" for exit code 0, otherwise "failed" with the run's last
// "spinesim: ..." message (or the exit code, or the signal). A failed case does not stop the
// others. Finished cases (with a status.json) are skipped unless retry_failed asks for failed ones.
#pragma once

#include <string>
#include <vector>

#include "app/study/case_builder.h"

namespace spine::study {

struct RunSettings {
  std::string out;             // the study folder
  int jobs = 2;                // processes at once
  std::string spinesim;        // the executable to start (argv[0] of the runs)
  bool run_self = false;       // start the running program itself (/proc/self/exe): one program for all cases
  std::string data_dir;        // --data for the runs ("" = their default)
  bool retry_failed = false;   // run failed cases again
  bool progress = true;        // one line per finished case on stdout
};

struct RunCounts {
  int ran = 0, skipped = 0, failed = 0;
};

// Runs the cases of `indices` that are not finished. The case folders must have been prepared.
RunCounts runCases(const Expansion& x, const RunSettings& settings, const std::vector<int>& indices);

// The path of the running executable (/proc/self/exe), to start case runs and Slurm jobs with.
std::string selfExecutable();

}  // namespace spine::study
