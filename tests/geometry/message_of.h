#pragma once
// The message of the error of type Error that `action` throws, or "" when it throws none: the
// tests check what a refusal says, not only that something was thrown. Another
// exception type escapes, and fails the test.
#include <functional>
#include <string>

namespace auvnet::test {

template <class Error>
std::string message_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace auvnet::test
