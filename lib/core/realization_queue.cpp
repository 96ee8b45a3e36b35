#include "core/realization_queue.hpp"

#include <stdexcept>
#include <string>

namespace sf {

namespace {

void check(int status, const char *call)
{
  if (status != MPI_SUCCESS) throw std::runtime_error(std::string("realisation queue: ") + call + " failed");
}

} // namespace

RealizationQueue::RealizationQueue(MPI_Comm comm, int first, int count) : first_(first), count_(count)
{
  int rank;
  check(MPI_Comm_rank(comm, &rank), "MPI_Comm_rank");
  const MPI_Aint bytes = rank == 0 ? sizeof(long) : 0;
  check(MPI_Win_allocate(bytes, sizeof(long), MPI_INFO_NULL, comm, &counter_, &window_), "MPI_Win_allocate");
  if (rank == 0) *counter_ = 0;
  check(MPI_Barrier(comm), "MPI_Barrier"); // the counter is zero before anyone takes an index
  check(MPI_Win_lock_all(0, window_), "MPI_Win_lock_all");
}

RealizationQueue::~RealizationQueue()
{
  MPI_Win_unlock_all(window_);
  MPI_Win_free(&window_);
}

bool RealizationQueue::next(int *index)
{
  const long one = 1;
  long taken = 0;
  check(MPI_Fetch_and_op(&one, &taken, MPI_LONG, 0, 0, MPI_SUM, window_), "MPI_Fetch_and_op");
  check(MPI_Win_flush(0, window_), "MPI_Win_flush");
  if (taken >= count_) return false;
  *index = first_ + static_cast<int>(taken);
  return true;
}

} // namespace sf
