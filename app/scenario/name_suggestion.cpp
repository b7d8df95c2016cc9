#include "app/scenario/name_suggestion.h"

#include <algorithm>
#include <cctype>
#include <cstddef>

namespace spine {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Levenshtein distance, one row at a time.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string closestName(const std::string& got, const std::vector<std::string>& allowed) {
  std::string best;
  std::size_t bestDistance = std::max<std::size_t>(1, got.size() / 3) + 1;
  bool tie = false;
  for (const auto& name : allowed) {
    const std::size_t d = editDistance(lower(got), lower(name));
    if (d < bestDistance) {
      bestDistance = d;
      best = name;
      tie = false;
    } else if (d == bestDistance && !best.empty()) {
      tie = true;
    }
  }
  return tie ? "" : best;
}

}  // namespace spine
