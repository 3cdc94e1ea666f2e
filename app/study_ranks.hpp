#pragma once
// The processes of one study. Under `mpirun -np K uavca study ...` (a build with
// UAVCA_WITH_MPI=ON) there are K ranks: rank 0 owns the results store, works out what is left
// to run, deals it out (run i to rank i % K), runs its own share and stores everything the
// others send back. Otherwise there is one rank and nothing is sent anywhere.
#include <cstdint>
#include <functional>
#include <vector>

#include "study/study_runner.hpp"

namespace uavca::app {

class StudyRanks {
 public:
  StudyRanks();  // joins the MPI world when launched by mpirun
  ~StudyRanks();
  StudyRanks(const StudyRanks&) = delete;
  StudyRanks& operator=(const StudyRanks&) = delete;

  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  [[nodiscard]] bool coordinator() const { return rank_ == 0; }

  // Rank 0 passes the indices left to run and whether it could open the store; every rank gets
  // back its own share, or nothing (ok false everywhere) when rank 0 could not go on.
  [[nodiscard]] std::vector<std::uint32_t> deal(const std::vector<std::uint32_t>& pending,
                                                bool& ok);
  // The total to run, as rank 0 knows it.
  [[nodiscard]] std::size_t total() const { return total_; }

  // Ranks other than 0: ship finished runs to rank 0, then say that this rank is done.
  void send(const std::vector<RunRecord>& batch);
  void send_done();
  // A rank that fails after the deal stops them all (the others would wait for it forever).
  void abort_all(int status);
  // Rank 0: hands to `sink` what the others have sent; with `until_all_done`, waits for all.
  void receive(const std::function<void(std::vector<RunRecord>&&)>& sink, bool until_all_done);

 private:
  int rank_ = 0;
  int size_ = 1;
#ifdef UAVCA_WITH_MPI  // only a build with MPI reads them
  bool mpi_ = false;
  int ranks_done_ = 0;
#endif
  std::size_t total_ = 0;
};

}  // namespace uavca::app
