#pragma once
// Hands out the realisation indices [first, first + count) to the ranks of a communicator one at
// a time, first come first served, so that ranks whose realisations finish early (or are skipped
// as already complete) take the next one instead of idling. A realisation's numbers depend only
// on its index, so the assignment does not change any result. The counter lives on rank 0 and is
// advanced with MPI one-sided atomics (MPI_Fetch_and_op), which need no progress from rank 0.
#include <mpi.h>

namespace sf {

class RealizationQueue {
public:
  // Collective over comm.
  RealizationQueue(MPI_Comm comm, int first, int count);
  // Collective over comm: every rank must destroy its queue (after its last next()).
  ~RealizationQueue();
  RealizationQueue(const RealizationQueue &) = delete;
  RealizationQueue &operator=(const RealizationQueue &) = delete;

  // The next index not yet taken by any rank; false when all are taken.
  bool next(int *index);

private:
  MPI_Win window_ = MPI_WIN_NULL;
  long *counter_ = nullptr; // rank 0's: indices handed out so far
  int first_, count_;
};

} // namespace sf
