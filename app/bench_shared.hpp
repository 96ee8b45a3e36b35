#pragma once
// Shared by the benchmark programs: FIRE on an energy for exactly `iterations` iterations (no
// stopping test), the cost per iteration being stats->seconds / stats->iterations.
#include <petsctao.h>

#include "solve/relaxer.hpp"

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
