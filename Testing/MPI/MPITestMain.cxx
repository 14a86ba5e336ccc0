// GoogleTest under MPI: every rank runs every test, rank 0 prints the progress, every other rank
// only its failures, and the process fails when any rank saw a failure.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdio>

namespace
{
// A failed assertion on a rank besides 0, which would otherwise go unseen.
class FailurePrinter : public ::testing::EmptyTestEventListener
{
public:
  explicit FailurePrinter(int rank) : rank_(rank) {}
  void OnTestPartResult(const ::testing::TestPartResult& result) override
  {
    if (result.failed())
    {
      std::fprintf(stderr, "rank %d: %s:%d: Failure\n%s\n", rank_, result.file_name() ? result.file_name() : "?",
        result.line_number(), result.summary());
    }
  }

private:
  int rank_;
};
} // namespace

int main(int argc, char** argv)
{
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank != 0)
  {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
    listeners.Append(new FailurePrinter(rank));
  }
  int failed = RUN_ALL_TESTS() != 0;
  int anyFailed = 0;
  MPI_Allreduce(&failed, &anyFailed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (rank == 0 && anyFailed && !failed)
  {
    std::fprintf(stderr, "A test failed on another rank (run with --gtest_filter to narrow it down).\n");
  }
  MPI_Finalize();
  return anyFailed;
}
