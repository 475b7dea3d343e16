// The message of the std::invalid_argument that f throws, or "accepted": for the tests of the
// validation at construction.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

namespace ictl_support {

inline std::string rejection(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace ictl_support

/// Expects `statement` to throw std::invalid_argument whose message contains the given text.
#define EXPECT_REJECTED(statement, ...)                                                      \
  do {                                                                                       \
    const std::string msg_ = ictl_support::rejection([&] { static_cast<void>(statement); }); \
    EXPECT_NE(msg_.find(__VA_ARGS__), std::string::npos) << "message: " << msg_;             \
  } while (0)
