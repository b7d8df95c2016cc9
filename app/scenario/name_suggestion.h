// "Did you mean ...?" for the readers' error messages (scenario XML, study XML): the one allowed
// name closest to a misspelt one.
#pragma once

#include <string>
#include <vector>

namespace spine {

// The allowed name closest to `got` by edit distance, compared case-insensitively, when exactly
// one is closest and it is close enough (at most a third of the letters edited, at least one);
// otherwise "".
std::string closestName(const std::string& got, const std::vector<std::string>& allowed);

}  // namespace spine
