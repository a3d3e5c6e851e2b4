#pragma once
// "Did you mean" for misspelt keys and names.
#include <string>
#include <vector>

namespace bedshear {

// The candidate closest to `word` by edit distance, or "" when none is close enough.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

// ", did you mean 'x'?" or "" — ready to append to a message.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace bedshear
