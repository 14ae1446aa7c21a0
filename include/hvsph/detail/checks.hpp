#pragma once
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hvsph::detail {

//! Formats a value the way error messages show it.
template <class T>
std::string to_text(const T& value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

//! Throws std::invalid_argument "<where>: <parameter> must be <rule>, got <value>" unless ok.
template <class T>
void require(bool ok, const std::string& where, const std::string& parameter,
             const std::string& rule, const T& value) {
  if (!ok) {
    throw std::invalid_argument(where + ": " + parameter + " must be " + rule + ", got " +
                                to_text(value));
  }
}

//! require() for the common case "finite and > 0".
inline void require_positive(const std::string& where, const std::string& parameter, double value) {
  require(std::isfinite(value) && value > 0.0, where, parameter, "> 0", value);
}

}  // namespace hvsph::detail
