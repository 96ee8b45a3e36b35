#pragma once
// Shared by the benchmark programs: the clock, the name of the kernels built, and FIRE run for a
// fixed number of iterations.
#include <petsctao.h>

#include "solve/relaxer.hpp"
// jobs/bench-kernels also builds these programs against older trees, which lack the dispatch.
#if __has_include("core/kernel_isa.hpp")
#include "core/kernel_isa.hpp"
#define SF_KERNELS sf::kernel_isa_name(sf::kernel_isa())
#else
#define SF_KERNELS "scalar"
#endif

inline double now()
{
  PetscLogDouble t;
  PetscTime(&t);
  return t;
}

// FIRE on an energy for exactly `iterations` iterations (no stopping test), the cost per
// iteration being stats->seconds / stats->iterations.
inline PetscErrorCode time_fire(sf::Energy &energy, PetscInt iterations, sf::RelaxStats *stats)
{
  PetscFunctionBeginUser;
  sf::RelaxSpec relax;
  relax.criterion = sf::Criterion::Gradient;
  sf::Relaxer relaxer(energy, relax);
  PetscCall(relaxer.setup());
  PetscCall(TaoSetType(relaxer.tao(), "fire"));
  PetscCall(TaoSetMaximumIterations(relaxer.tao(), iterations));
  PetscCall(TaoSetTolerances(relaxer.tao(), 0, 0, 0));
  PetscCall(relaxer.relax(stats));
  PetscFunctionReturn(0);
}
