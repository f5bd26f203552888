#pragma once
// The message of the std::invalid_argument an action throws, for tables of expected messages.

#include <stdexcept>
#include <string>

namespace pace::test {

// What `action()` throws as std::invalid_argument, or "(no exception)".
std::string message_of(auto&& action) {
  try {
    action();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace pace::test
