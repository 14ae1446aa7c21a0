#pragma once
// The heap's high-water mark, for the memory benchmark (issue 5): Solver::memory_bytes() counts
// the arrays a solver keeps between steps; what a step allocates for a while (the neighbour
// build's sorted copies, a reorder's permuted field) shows only in the peak. The counting
// replacements of the global operator new and delete are in bench/heap_counter.cpp, which only
// bench_pair_loops and bench_skin_lists link (bench/CMakeLists.txt); they count malloc_usable_size,
// the bytes that glibc's allocator really hands out.
#include <cstddef>

namespace bench::heap {
//! Bytes the global operator new has handed out and not yet got back.
std::size_t live_bytes();
//! The largest live_bytes() since the last reset_peak().
std::size_t peak_bytes();
//! Sets peak_bytes() to live_bytes().
void reset_peak();
}  // namespace bench::heap
