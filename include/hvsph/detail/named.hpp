#pragma once
#include <stdexcept>
#include <string>

namespace hvsph::detail {

//! "a, b, c": the `name` members of a table's entries.
template <class Table>
std::string joined_names(const Table& table) {
  std::string out;
  for (const auto& entry : table) out += (out.empty() ? "" : ", ") + std::string(entry.name);
  return out;
}

//! The entry of `table` called `name`; throws std::invalid_argument
//! "unknown <what> '<name>' (known: ...)".
template <class Table>
const auto& find_named(const Table& table, const std::string& name, const char* what) {
  for (const auto& entry : table) {
    if (name == entry.name) return entry;
  }
  throw std::invalid_argument("unknown " + std::string(what) + " '" + name +
                              "' (known: " + joined_names(table) + ")");
}

}  // namespace hvsph::detail
