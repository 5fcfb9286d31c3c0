#pragma once
// A list of names the user typed (shapes, exemplars) checked against the ones that exist, so that a
// typo is reported at once, with the names to choose from, instead of after minutes of work.
// Each layer throws its own error with the message.
#include <algorithm>
#include <string>
#include <vector>

namespace auvnet {

// "" when every name in `wanted` is in `valid`; otherwise, for the first that is not:
// "WHAT 'NAME' is not among WHERE; the names there: A, B, C" (`valid` in its own order).
inline std::string unknown_name_message(const std::vector<std::string>& wanted, const std::vector<std::string>& valid,
                                        const std::string& what, const std::string& where) {
  for (const std::string& name : wanted) {
    if (std::find(valid.begin(), valid.end(), name) != valid.end()) continue;
    std::string message = what + " '" + name + "' is not among " + where + "; the names there:";
    for (size_t i = 0; i < valid.size(); ++i) message += (i == 0 ? " " : ", ") + valid[i];
    if (valid.empty()) message += " (none)";
    return message;
  }
  return "";
}

}  // namespace auvnet
