#!/usr/bin/env bash
# Paper Fig. S3: the fixed-topology spring-network control: floppy and rigid inclusions with
# noncontractile and active permanent linkers, G(gamma) with sigma(0) in the legend.
# Usage: jobs/figS3-toy-model.sh [--quick] [-m M] [-n N] [--runs DIR] [--out DIR] [--gamma-max G]; see jobs/lib/ensemble.sh.
. "$(dirname "$0")/lib/ensemble.sh"
for inclusion in floppy rigid; do
  for linkers in noncontractile active; do toy "$inclusion" "$linkers"; done
done
analyse
