#!/usr/bin/env bash
# Paper Table I: the pre-shear prestress sigma(0) of every single- and multiple-spheroid
# condition (prestress scan at R = 4.77, radius scan, number scan), solid- and fluid-like.
# Usage: jobs/table1-prestress.sh [--quick] [-m M] [-n N] [--runs DIR] [--out DIR] [--gamma-max G]; see jobs/lib/ensemble.sh.
. "$(dirname "$0")/lib/ensemble.sh"
for state in solid fluid; do
  spheroids "$state" passive 1xR4.77
  spheroids "$state" active 1xR4.77
  spheroids "$state" active 1xR4.77 aim0.1 -linker_aim_length 0.1
  spheroids "$state" active 1xR4.77 aim0.02 -linker_aim_length 0.02
  for geometry in 1xR3 1xR3.78 1xR6 2xR3 4xR3 8xR3; do spheroids "$state" active "$geometry"; done
done
analyse
