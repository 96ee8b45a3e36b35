#pragma once
// The main() of the executables: PETSc initialised around `run`, and any exception (bad
// input, unreadable file) reported as "<program>: error: ..." with exit status 1. The options
// files and the kernel choice (SPHEROFIBER_KERNELS) are checked before anything starts.
#include <petscsys.h>

#include <cstdio>
#include <exception>

#include "core/kernel_isa.hpp"
#include "core/yaml_check.hpp"

namespace sf {

template <class Run> int run_petsc_program(int argc, char **argv, const char *program, const char *help, Run &&run)
{
  try {
    check_yaml_options_files(argc, argv);
    kernel_isa();
  } catch (const std::exception &e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
    return 1;
  }
  PetscCall(PetscInitialize(&argc, &argv, nullptr, help));
  int status = 0;
  try {
    PetscCall(run());
  } catch (const std::exception &e) {
    PetscCall(PetscFPrintf(PETSC_COMM_SELF, stderr, "%s: error: %s\n", program, e.what()));
    status = 1;
  }
  PetscCall(PetscFinalize());
  return status;
}

} // namespace sf
