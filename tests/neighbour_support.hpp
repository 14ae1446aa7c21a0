#pragma once
// Reading a neighbour search's lists in tests (test_neighbour.cpp, test_skin_lists.cpp).
#include <cstddef>
#include <cstdint>
#include <vector>

//! The neighbours of i in the order the search lists them.
template <class S>
std::vector<std::uint32_t> listed_neighbours(const S& search, std::size_t i) {
  std::vector<std::uint32_t> out;
  for (const std::uint32_t j : search.neighbours(i)) out.push_back(j);
  return out;
}
