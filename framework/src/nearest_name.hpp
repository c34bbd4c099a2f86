#pragma once
// Internal to thicket::framework: the "did you mean" suggestion for a misspelt key or value.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace thicket {

// The candidate closest to `word` by optimal-string-alignment distance (Levenshtein plus
// adjacent transpositions, case-insensitive), if it is close enough to be a plausible typo:
// at most max(1, |word| / 3) edits; failing that, the first candidate that `word` begins
// (a truncated name of at least 3 letters). Ties go to the earlier candidate.
[[nodiscard]] std::optional<std::string> nearest_name(std::string_view word,
                                                      const std::vector<std::string>& candidates);

}  // namespace thicket
