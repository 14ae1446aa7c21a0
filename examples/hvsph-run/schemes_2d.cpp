// The 2d (planar) specialisations of hvsph-run (schemes.hpp), instantiated here so that each
// geometry compiles in its own translation unit.
#include "run.hpp"
#include "schemes.hpp"

#define HVSPH_RUNNER_INSTANTIATE(D, I, E, dimension, eos) \
  template int runner::run_scene<D, I, E>(const runner::Scene&, const runner::RunOptions&);
HVSPH_RUNNER_SCHEMES_2D(HVSPH_RUNNER_INSTANTIATE)
