#pragma once
//! Loop pragmas that vanish when OpenMP is not enabled (no -Wunknown-pragmas noise).
#if defined(_OPENMP)
#include <omp.h>
#define HVSPH_PARALLEL_FOR _Pragma("omp parallel for schedule(static)")
#define HVSPH_PARALLEL_FOR_DYNAMIC _Pragma("omp parallel for schedule(dynamic, 256)")
#else
#define HVSPH_PARALLEL_FOR
#define HVSPH_PARALLEL_FOR_DYNAMIC
#endif
