#include "execution/mpi_job.h"

#include <cstdio>
#include <cstdlib>

#ifdef SHELTER_HAVE_MPI
#include <mpi.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <list>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "execution/trial_wire.h"
#include "execution/trial_worker.h"
#include "store/lease_keeper.h"
#include "store/lease_terms.h"
#endif

namespace shelter {

namespace {

/// True when an MPI launcher (mpirun, mpiexec, srun) started this process.
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

}  // namespace

#ifdef SHELTER_HAVE_MPI

namespace {

enum Tag : int { kTagTrial = 1, kTagCancel = 2, kTagStop = 3, kTagHeartbeat = 10, kTagResult = 11 };

// A rank silent for the silence of the lease terms is lost, with its trial; rank 0 silent this
// long to a rank is gone: the rank stops.
const double kRankSilenceS = LeaseTerms{}.rank_silence_s;
const double kHeartbeatS = LeaseTerms{}.rank_beat_s();  // how often both sides signal
constexpr auto kCommsTick = std::chrono::milliseconds(5);
const char* const kStopAndExit = "exit";  // a stop's payload: leave without MPI_Finalize
constexpr int kExitOnError = 1;           // rank 0 unwound by an exception
constexpr int kExitCoordinatorLost = 1;   // a rank whose rank 0 went silent

double now_s() {
  return lease_clock_now();
}

/// Receives one message already probed (bytes) from `status`.
std::string receive_bytes(const MPI_Status& status) {
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  std::string bytes(static_cast<std::size_t>(count), '\0');
  MPI_Recv(bytes.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return bytes;
}

/// Rank 0's view of the other ranks. One thread (comms) makes every MPI call after
/// initialisation; sweep threads reserve ranks and wait for their outcomes under the mutex.
class MpiRanks : public RemoteRunners {
 public:
  MpiRanks(int size, const std::atomic<int>& threads) : threads_(threads), ranks_(size) {
    for (auto& r : ranks_) r.last_seen = now_s();
    ranks_[0].alive = false;  // the coordinator runs no trial
    comms_ = std::thread([this] { comms(); });
  }
  ~MpiRanks() override {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    comms_.join();
  }

  int reserve(const std::function<bool()>& give_up) override {
    std::unique_lock lock(mutex_);
    for (;;) {
      bool any_alive = false;
      for (std::size_t r = 1; r < ranks_.size(); ++r) {
        Rank& k = ranks_[r];
        any_alive = any_alive || k.alive;
        if (k.alive && !k.reserved && !k.busy) {
          k.reserved = true;
          return static_cast<int>(r);
        }
      }
      if (!any_alive || give_up()) return -1;
      wake_.wait_for(lock, std::chrono::milliseconds(100));
    }
  }

  void unreserve(int runner) override {
    std::lock_guard lock(mutex_);
    ranks_[static_cast<std::size_t>(runner)].reserved = false;
    wake_.notify_all();
  }

  /// True once a rank has been declared silent.
  bool lost_any() const { return lost_any_.load(); }

  RemoteEnd run(int runner, const ClaimedTrial& trial, const std::atomic<bool>* cancel,
                TrialOutcome& outcome, std::string& why) override {
    std::unique_lock lock(mutex_);
    Rank& k = ranks_[static_cast<std::size_t>(runner)];
    k.reserved = false;
    k.busy = true;
    k.result.reset();
    nlohmann::json wire = trial_to_wire(trial);
    wire["threads"] = threads_.load();
    outbox_.push_back({runner, kTagTrial, wire.dump()});
    for (;;) {
      if (k.result) {
        const std::string bytes = std::move(*k.result);
        k.result.reset();
        lock.unlock();  // parsing a long series takes a while: not under the ranks' mutex
        const bool ours = read_result(runner, trial.id, bytes, outcome);
        lock.lock();
        if (!ours) continue;  // a stale result of a trial this rank was told to drop
        k.busy = false;
        wake_.notify_all();
        return RemoteEnd::Done;
      }
      if (!k.alive) {
        why = "rank " + std::to_string(runner) + " silent for " +
              std::to_string(static_cast<int>(kRankSilenceS)) + " s (died or hung)";
        return RemoteEnd::Lost;
      }
      if (cancel && cancel->load()) {
        outbox_.push_back({runner, kTagCancel, ""});
        k.alive = false;  // it winds its run down; this coordinator is stopping anyway
        return RemoteEnd::Cancelled;
      }
      wake_.wait_for(lock, std::chrono::milliseconds(100));
    }
  }

 private:
  struct Rank {
    bool alive = true, reserved = false, busy = false;
    bool silent = false;  // declared dead: nothing is ever sent to it again
    double last_seen = 0;
    std::optional<std::string> result;  // the rank's last result message, not yet read
  };
  struct Message {
    int rank;
    int tag;
    std::string bytes;
  };
  struct Sending {
    Message message;
    MPI_Request request = MPI_REQUEST_NULL;
  };
  struct Receiving {
    int rank;
    int tag;
    std::string bytes;
    MPI_Request request;
  };

  /// Reads a rank's result message; false when it is for another trial than `trial_id`. A
  /// malformed one is the trial's outcome as `failed`, with why.
  static bool read_result(int runner, std::int64_t trial_id, const std::string& bytes,
                          TrialOutcome& outcome) {
    const nlohmann::json doc = nlohmann::json::parse(bytes, nullptr, false);
    if (doc.is_object() && doc.value("trial", std::int64_t{-1}) != trial_id) return false;
    try {
      outcome = outcome_from_wire(doc.at("outcome"));
    } catch (const std::exception& e) {
      outcome = TrialOutcome{};
      outcome.status = TrialState::Failed;
      outcome.reason = "rank " + std::to_string(runner) + " sent a malformed result: " + e.what();
    }
    return true;
  }

  void start_sends(std::list<Sending>& sending) {
    std::deque<Message> out;
    {
      std::lock_guard lock(mutex_);
      out.swap(outbox_);
      // A send to a dead rank never completes, and a pending one can hold up MPI_Finalize.
      std::erase_if(
          out, [&](const Message& m) { return ranks_[static_cast<std::size_t>(m.rank)].silent; });
    }
    for (auto& m : out) {
      sending.push_back({std::move(m), MPI_REQUEST_NULL});
      Sending& s = sending.back();
      MPI_Isend(s.message.bytes.data(), static_cast<int>(s.message.bytes.size()), MPI_CHAR,
                s.message.rank, s.message.tag, MPI_COMM_WORLD, &s.request);
    }
  }

  void test_sends(std::list<Sending>& sending) {
    for (auto it = sending.begin(); it != sending.end();) {
      int done = 0;
      MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
      it = done ? sending.erase(it) : std::next(it);
    }
  }

  /// Posts a non-blocking receive for each message that has arrived, and hands on those that
  /// are complete. A receive never blocks: a rank killed halfway through sending a long result
  /// leaves its receive pending, and it is dropped when the rank is declared silent.
  void receive_all(std::list<Receiving>& receiving) {
    for (;;) {
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
      if (!flag) break;
      int count = 0;
      MPI_Get_count(&status, MPI_CHAR, &count);
      receiving.push_back({status.MPI_SOURCE, status.MPI_TAG,
                           std::string(static_cast<std::size_t>(count), '\0'), MPI_REQUEST_NULL});
      Receiving& m = receiving.back();
      MPI_Irecv(m.bytes.data(), count, MPI_CHAR, m.rank, m.tag, MPI_COMM_WORLD, &m.request);
    }
    for (auto it = receiving.begin(); it != receiving.end();) {
      int done = 0;
      MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
      const auto r = static_cast<std::size_t>(it->rank);
      std::lock_guard lock(mutex_);
      if (!done) {
        if (r < ranks_.size() && ranks_[r].silent) {  // its sender is gone: give it up
          MPI_Cancel(&it->request);
          MPI_Request_free(&it->request);
          it = receiving.erase(it);
        } else {
          ++it;
        }
        continue;
      }
      if (r < ranks_.size()) {
        ranks_[r].last_seen = now_s();
        if (it->tag == kTagResult && ranks_[r].busy) {  // read on the waiting sweep thread
          ranks_[r].result = std::move(it->bytes);
          wake_.notify_all();
        }
      }
      it = receiving.erase(it);
    }
  }

  void find_silent() {
    std::lock_guard lock(mutex_);
    const double t = now_s();
    for (std::size_t r = 1; r < ranks_.size(); ++r)
      if (ranks_[r].alive && t - ranks_[r].last_seen > kRankSilenceS) {
        ranks_[r].alive = false;
        ranks_[r].silent = true;
        lost_any_ = true;
        std::fprintf(stderr, "shelter: rank %zu silent for %.0f s: taken out of the job\n", r,
                     kRankSilenceS);
        wake_.notify_all();
      }
  }

  /// Rank 0's heartbeat to every live rank, so that a rank whose coordinator died stops.
  void beat(double& last_beat) {
    if (now_s() - last_beat < kHeartbeatS) return;
    last_beat = now_s();
    std::lock_guard lock(mutex_);
    for (std::size_t r = 1; r < ranks_.size(); ++r)
      if (!ranks_[r].silent) outbox_.push_back({static_cast<int>(r), kTagHeartbeat, ""});
  }

  /// The only thread that calls MPI: sends, receives, and at the end tells live ranks to stop.
  void comms() {
    std::list<Sending> sending;
    std::list<Receiving> receiving;
    double last_beat = 0;
    for (;;) {
      beat(last_beat);
      start_sends(sending);
      test_sends(sending);
      receive_all(receiving);
      find_silent();
      {
        std::lock_guard lock(mutex_);
        if (stop_) break;
      }
      std::this_thread::sleep_for(kCommsTick);
    }
    {
      std::lock_guard lock(mutex_);
      // After a rank died, Open MPI's MPI_Finalize can wait for it (seen about one time in
      // four): then every process leaves without it (kStopAndExit), its work already stored.
      for (std::size_t r = 1; r < ranks_.size(); ++r)
        if (!ranks_[r].silent)
          outbox_.push_back({static_cast<int>(r), kTagStop, lost_any_ ? kStopAndExit : ""});
    }
    start_sends(sending);
    const double until = now_s() + 5;
    while (!sending.empty() && now_s() < until) {  // a dead rank's send is left behind
      test_sends(sending);
      receive_all(receiving);
      std::this_thread::sleep_for(kCommsTick);
    }
    for (auto& m : receiving) {  // none may be left pending at MPI_Finalize
      MPI_Cancel(&m.request);
      MPI_Request_free(&m.request);
    }
  }

  const std::atomic<int>& threads_;
  std::atomic<bool> lost_any_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<Rank> ranks_;
  std::deque<Message> outbox_;
  bool stop_ = false;
  std::thread comms_;
};

}  // namespace

MpiJob::MpiJob(int& argc, char**& argv) {
  if (!launched_by_mpi()) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
  started_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  if (provided < MPI_THREAD_SERIALIZED && rank_ == 0)
    std::fprintf(stderr, "shelter: warning: this MPI gives thread level %d below SERIALIZED\n",
                 provided);
  if (rank_ == 0 && size_ > 1) runners_ = std::make_unique<MpiRanks>(size_, threads_);
}

MpiJob::~MpiJob() {
  finish(kExitOnError);
}

int MpiJob::finish(int code) {
  if (!started_) return code;
  started_ = false;
  const bool lost = runners_ && static_cast<MpiRanks&>(*runners_).lost_any();
  runners_.reset();  // rank 0: stops the live ranks
  if (lost) {        // leave without MPI_Finalize (see kStopAndExit)
    std::fflush(nullptr);
    std::_Exit(code);
  }
  MPI_Finalize();
  return code;
}

namespace {

/// Rank 0 as the coordinator of a rank's trials: a trial arrives as a message, both sides beat
/// every LeaseTerms::rank_beat_s(), and a result goes back without blocking (rank 0 may be
/// gone). A cancel takes the trial back; a stop ends the rank.
class RankTrialLink : public TrialLink {
 public:
  explicit RankTrialLink(int rank) : rank_(rank) {}
  RankTrialLink(const RankTrialLink&) = delete;
  RankTrialLink& operator=(const RankTrialLink&) = delete;

  std::optional<HandedTrial> next() override {
    listen();
    if (!handed_) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    return std::exchange(handed_, std::nullopt);
  }

  bool keep(const HandedTrial&) override {
    listen();
    return !taken_back_;
  }

  void report(const HandedTrial& h, const TrialOutcome& outcome) override {
    if (stop_) return;  // rank 0 said stop: it takes no more results
    // Rank 0 sent this trial after it had the last result: that send has completed.
    if (result_send_ != MPI_REQUEST_NULL) MPI_Wait(&result_send_, MPI_STATUS_IGNORE);
    result_bytes_ =
        nlohmann::json{{"trial", h.trial.id}, {"outcome", outcome_to_wire(outcome)}}.dump();
    MPI_Isend(result_bytes_.data(), static_cast<int>(result_bytes_.size()), MPI_CHAR, 0,
              kTagResult, MPI_COMM_WORLD, &result_send_);
  }

  void hand_back(const HandedTrial&) override {}  // only a stop or a lost rank 0 stops a run

  bool stopping() const override { return stop_ || coordinator_lost_; }

  /// Rank 0 went silent: nobody will take this rank's result.
  bool coordinator_lost() const { return coordinator_lost_; }
  /// Rank 0's stop asked to leave without MPI_Finalize (a rank of the job died).
  bool exit_at_once() const { return exit_at_once_; }

  /// Waits a few seconds for the last result to go out; none may be left pending at
  /// MPI_Finalize.
  void flush() {
    for (const double until = now_s() + 5; result_send_ != MPI_REQUEST_NULL && now_s() < until;) {
      int sent = 0;
      MPI_Test(&result_send_, &sent, MPI_STATUS_IGNORE);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (result_send_ != MPI_REQUEST_NULL) {
      MPI_Cancel(&result_send_);
      MPI_Request_free(&result_send_);
    }
  }

 private:
  /// Beats, watches rank 0's silence, and takes in what rank 0 sent.
  void listen() {
    if (now_s() - last_beat_ >= kHeartbeatS) {
      int me = rank_;
      MPI_Send(&me, 1, MPI_INT, 0, kTagHeartbeat, MPI_COMM_WORLD);
      last_beat_ = now_s();
    }
    if (result_send_ != MPI_REQUEST_NULL) {
      int sent = 0;
      MPI_Test(&result_send_, &sent, MPI_STATUS_IGNORE);
    }
    if (!coordinator_lost_ && now_s() - last_from_coordinator_ > kRankSilenceS) {
      // Rank 0 died or hung (Open MPI under --enable-recovery keeps the other ranks running).
      std::fprintf(stderr,
                   "shelter rank %d: rank 0 silent for %.0f s (the coordinator died or hung): "
                   "stopping; run the same command again to resume the study\n",
                   rank_, kRankSilenceS);
      coordinator_lost_ = true;
    }
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (!flag) return;
    const std::string bytes = receive_bytes(status);
    last_from_coordinator_ = now_s();
    if (status.MPI_TAG == kTagTrial) {
      const nlohmann::json doc = nlohmann::json::parse(bytes, nullptr, false);
      try {
        handed_ = HandedTrial{trial_from_wire(doc), doc.value("threads", 1)};
        taken_back_ = false;
      } catch (const std::exception& e) {
        std::fprintf(stderr, "shelter rank %d: a malformed trial: %s\n", rank_, e.what());
      }
    } else if (status.MPI_TAG == kTagCancel) {
      taken_back_ = true;
    } else if (status.MPI_TAG == kTagStop) {
      stop_ = true;
      exit_at_once_ = bytes == kStopAndExit;
    }
  }

  int rank_;
  std::optional<HandedTrial> handed_;  // a trial received, not yet taken by the loop
  bool taken_back_ = false, stop_ = false, exit_at_once_ = false, coordinator_lost_ = false;
  double last_beat_ = 0, last_from_coordinator_ = now_s();
  std::string result_bytes_;  // a result being sent
  MPI_Request result_send_ = MPI_REQUEST_NULL;
};

}  // namespace

int MpiJob::rank_worker_main() {
  RankTrialLink link(rank_);
  run_handed_trials(link);
  if (link.coordinator_lost()) {  // MPI_Finalize would wait for the dead rank 0
    std::fflush(nullptr);
    std::_Exit(kExitCoordinatorLost);
  }
  link.flush();
  if (link.exit_at_once()) {
    std::fflush(nullptr);
    std::_Exit(0);
  }
  return 0;
}

#else  // no MPI in this build

MpiJob::MpiJob(int&, char**&) {
  if (launched_by_mpi())
    std::fprintf(stderr,
                 "shelter: warning: started by an MPI launcher, but this build has no MPI "
                 "(install libopenmpi-dev and rebuild): every rank runs the whole command\n");
}

MpiJob::~MpiJob() = default;

int MpiJob::finish(int code) {
  return code;
}

int MpiJob::rank_worker_main() {
  return 1;
}

#endif

}  // namespace shelter
