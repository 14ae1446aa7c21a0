#pragma once
#include <cstddef>
#include <vector>

namespace hvsph::detail {

//! Bytes a vector holds allocated (its capacity), for the memory_bytes() reports.
template <class T, class A>
std::size_t capacity_bytes(const std::vector<T, A>& v) {
  return v.capacity() * sizeof(T);
}

}  // namespace hvsph::detail
