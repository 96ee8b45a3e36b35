// RealizationQueue: every index is handed out exactly once over all ranks, and a free rank takes
// the work of a busy one. ctest runs these on one rank and on two (unit.realization_queue_2ranks).
#include <gtest/gtest.h>
#include <mpi.h>

#include <vector>

#include "core/realization_queue.hpp"

namespace {

using sf::RealizationQueue;

int world_size()
{
  int size;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

int world_rank()
{
  int rank;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

TEST(RealizationQueue, EveryIndexOnceOverAllRanks)
{
  const int first = 7, count = 11;
  std::vector<int> taken(count, 0);
  {
    RealizationQueue queue(MPI_COMM_WORLD, first, count);
    for (int index; queue.next(&index);) {
      ASSERT_GE(index, first);
      ASSERT_LT(index, first + count);
      ++taken[index - first];
    }
    int index = -1;
    EXPECT_FALSE(queue.next(&index)) << "an exhausted queue stays exhausted";
    EXPECT_EQ(index, -1);
  }
  std::vector<int> total(count, 0);
  MPI_Allreduce(taken.data(), total.data(), count, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  for (int i = 0; i < count; ++i) EXPECT_EQ(total[i], 1) << "index " << first + i;
}

TEST(RealizationQueue, AFreeRankTakesTheWorkOfABusyOne)
{
  // The last rank takes indices while the others are "busy" (held at a barrier): it gets all of
  // them, where a fixed round-robin would have left it 1 / size of them.
  const int count = 5, last = world_size() - 1;
  int mine = 0;
  {
    RealizationQueue queue(MPI_COMM_WORLD, 0, count);
    if (world_rank() == last)
      for (int index; queue.next(&index);) ++mine;
    MPI_Barrier(MPI_COMM_WORLD);
    int index;
    if (world_rank() != last) EXPECT_FALSE(queue.next(&index));
  }
  if (world_rank() == last) EXPECT_EQ(mine, count);
}

TEST(RealizationQueue, EmptyRange)
{
  RealizationQueue queue(MPI_COMM_WORLD, 3, 0);
  int index;
  EXPECT_FALSE(queue.next(&index));
}

} // namespace
