#pragma once
/// An MPI job of `mpirun -n N shelter sweep|optimize ...`: rank 0 runs the command as usual and
/// alone owns the store; ranks 1..N-1 run the trials it sends them (the one worker loop,
/// trial_worker.h) and send back their outcomes. Rank 0 sees the other ranks as RemoteRunners.
/// The MPI code is compiled only when CMake finds MPI (SHELTER_HAVE_MPI); without it, or when
/// the program was not started by an MPI launcher, there is no job and every command runs as
/// it always did.
#include <atomic>
#include <memory>

#include "execution/remote_runners.h"

namespace shelter {

/// This process's place in an MPI job; MPI is initialised by the constructor when the process
/// was started by a launcher (mpirun, srun) and finalised by the destructor.
class MpiJob {
 public:
  /// Starts MPI when a launcher started this process (and the build has MPI).
  MpiJob(int& argc, char**& argv);
  /// finish(1) unless finish() was called.
  ~MpiJob();
  MpiJob(const MpiJob&) = delete;
  MpiJob& operator=(const MpiJob&) = delete;

  /// True on ranks 1..N-1 of a job of N >= 2: they run rank_worker_main() and nothing else.
  bool is_rank_worker() const { return rank_ > 0; }
  /// Runs trials sent by rank 0 until it says stop; the process's exit code.
  int rank_worker_main();
  /// Rank 0 at the end of its command: stops the live ranks and finalises MPI; returns `code`.
  /// After a rank died it exits with `code` at once instead: Open MPI's MPI_Finalize can wait
  /// for the dead rank.
  int finish(int code);
  /// Rank 0 of a job of N >= 2: the other ranks as remote runners, each trial on
  /// `threads_per_trial` OpenMP threads (nullptr when there is no job).
  RemoteRunners* runners(int threads_per_trial) {
    threads_ = threads_per_trial;
    return runners_.get();
  }
  /// Ranks that run trials (N - 1; 0 when there is no job).
  int worker_ranks() const { return size_ > 1 ? size_ - 1 : 0; }

 private:
  bool started_ = false;
  int rank_ = 0;
  int size_ = 1;
  std::atomic<int> threads_{1};
  std::unique_ptr<RemoteRunners> runners_;
};

}  // namespace shelter
