#pragma once
// Helpers shared by the tests: the message of the std::invalid_argument a call throws.
#include <stdexcept>
#include <string>

//! what() of the std::invalid_argument that f() throws, or "<no exception>".
template <class F>
std::string what_of(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no exception>";
}

//! Whether `text` contains `part`.
inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}
