// Where spinesim finds its data/ and scripts/ folders when no --data option is given.
//
// An installed program (`cmake --install build --prefix P`: P/bin/spinesim,
// P/share/spinesim/{data,scripts}) looks next to its own executable; a program run from the
// build tree uses the source tree's folders, compiled in as SPINE_DATA_DIR / SPINE_SCRIPTS_DIR.
#pragma once

#include <string>

namespace spine::cli {

std::string installedDataDir();     // the data/ folder to use by default
std::string installedScriptsDir();  // the scripts/ folder (report.py, viewer.py)

}  // namespace spine::cli
