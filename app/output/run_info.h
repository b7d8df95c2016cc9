// What a run folder needs to reproduce itself (docs/output.md):
//   scenario.xml  the scenario as the run used it, every default written out
//                 (app/scenario/scenario_writer.h; --variant already applied), so that
//                 `spinesim run DIR/scenario.xml` repeats the run;
//   run.json      program version (CMake project version and `git describe` at configure time),
//                 command line, UTC date, host, data directory and the SHA-256 of scenario.xml.
#pragma once

#include <string>

#include "app/scenario/scenario.h"

namespace spine {

// The program version, e.g. "0.1 (git 5877673-dirty)".
std::string programVersion();

// SHA-256 of a byte string as 64 lower-case hex digits (FIPS 180-4).
std::string sha256Hex(const std::string& bytes);

// Writes DIR/scenario.xml and DIR/run.json; throws std::runtime_error naming the file it cannot write.
// When the scenario was read from DIR/scenario.xml itself, that file is kept as it is.
void writeRunInfo(const std::string& dir, const Scenario& scenario, const std::string& dataDir);

}  // namespace spine
