// The folder of a study run (docs/studies.md §The study folder):
//
//   OUT/study.json              the study, its parameters and every case's design point (for the report)
//   OUT/results.csv             one row per case (app/study/results_table.h)
//   OUT/cases/NNNN/scenario.xml the complete scenario of case NNNN
//   OUT/cases/NNNN/log.txt      what `spinesim run` printed
//   OUT/cases/NNNN/summary.json, timeseries.csv ...   the run's own output
//   OUT/cases/NNNN/status.json  written last, when the run has ended: "ok" or "failed", its
//                               message, exit code and wall time. A case with a status.json is
//                               finished and is not run again (resume).
//
// A case folder whose scenario.xml differs from the case's scenario (the study file was changed)
// is stale: its scenario is rewritten and its status.json removed, so the case runs again.
#pragma once

#include <optional>
#include <string>

#include "app/study/case_builder.h"
#include "app/study/study.h"

namespace spine::study {

std::string caseFolder(const std::string& out, const Expansion& x, int index);

// Writes OUT/study.json and the scenario.xml of every case (or of case `only`).
void prepareStudyFolder(const Study& s, const Expansion& x, const std::string& out, std::optional<int> only = {});

struct CaseStatus {
  std::string status;        // "ok", "failed"; "pending" when there is no status.json
  std::string message;       // why it failed
  int exit_code = -1;
  double wall_s = 0;
};

CaseStatus readCaseStatus(const std::string& caseDir);
void writeCaseStatus(const std::string& caseDir, const CaseStatus& st);   // atomically (rename)

// Writes a file atomically: to a temporary name in the same folder, then renamed.
void writeFileAtomically(const std::string& path, const std::string& text);
std::string readWholeFile(const std::string& path);   // "" when missing

// Holds OUT/run.lock (flock) while a `study run` works on the folder, so that a second `study run`
// on the same folder stops with a message instead of running the same cases twice. The lock goes
// with the process (also when it is killed).
class FolderLock {
 public:
  explicit FolderLock(const std::string& out);   // throws std::runtime_error when another process holds it
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int m_fd = -1;
};

}  // namespace spine::study
