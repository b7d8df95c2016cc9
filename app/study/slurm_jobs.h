// A study on a Slurm cluster (docs/studies.md §Slurm): Slurm schedules, spinesim only writes the
// job scripts. Into OUT/slurm/:
//   cases.sbatch   a job array, one index per case:
//                  spinesim study case STUDY.xml --out OUT --index $SLURM_ARRAY_TASK_ID
//   gather.sbatch  spinesim study gather STUDY.xml --out OUT, to run after the array
//                  (--dependency=afterany:<array job>: also when some cases failed)
//   submit.sh      submits both with sbatch, the gather job dependent on the array
// Paths in the scripts are absolute, so the jobs do not depend on the submit directory.
#pragma once

#include <string>

#include "app/study/case_builder.h"
#include "app/study/study.h"

namespace spine::study {

struct SlurmSettings {
  std::string study_file;      // as given on the command line
  std::string out;             // the study folder
  std::string spinesim;        // the executable the jobs run
  std::string data_dir;        // --data for the runs ("" = default)
  std::string partition;       // #SBATCH --partition ("" = the cluster's default)
  std::string time_limit;      // #SBATCH --time per case ("" = the partition's default)
  int max_running = 0;         // --array=...%M: at most M cases at once (0 = no limit)
};

struct SlurmScripts {
  std::string cases, gather, submit;   // their paths
};

SlurmScripts writeSlurmScripts(const Study& s, const Expansion& x, const SlurmSettings& settings);

// Submits the two jobs with `sbatch --parsable` (started with posix_spawnp, no shell) and returns
// the job ids "array gather"; throws std::runtime_error with sbatch's message when it fails.
std::string submitSlurmJobs(const SlurmScripts& scripts);

// Quotes a string for a POSIX shell script: '...' with ' written as '\''.
std::string shellQuoted(const std::string& s);

}  // namespace spine::study
