#include "study_ranks.hpp"

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/result_json.hpp"

#ifdef UAVCA_WITH_MPI
#include <mpi.h>
#endif

namespace uavca::app {
namespace {

[[maybe_unused]] constexpr int kTagBatch = 1;
[[maybe_unused]] constexpr int kTagDone = 2;

[[maybe_unused]] std::string encode(const std::vector<RunRecord>& batch) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& r : batch) {
    list.push_back({{"field_m", r.key.field_m},
                    {"uavs", r.key.uavs},
                    {"scenario", r.key.scenario},
                    {"planner", r.key.planner},
                    {"course", r.key.course},
                    {"scenario_seed", std::to_string(r.scenario_seed)},
                    {"metrics", metrics_to_json(r.metrics)}});
  }
  return list.dump();
}

[[maybe_unused]] std::vector<RunRecord> decode(const std::string& text) {
  std::vector<RunRecord> batch;
  for (const auto& j : nlohmann::json::parse(text)) {
    RunRecord r;
    r.key = {j.at("field_m").get<double>(), j.at("uavs").get<int>(), j.at("scenario").get<int>(),
             j.at("planner").get<std::string>(), j.at("course").get<std::string>()};
    r.scenario_seed = std::stoull(j.at("scenario_seed").get<std::string>());
    r.metrics = metrics_from_json(j.at("metrics"));
    batch.push_back(std::move(r));
  }
  return batch;
}

// mpirun (Open MPI, or any PMIx launcher) marks the processes it starts.
bool launched_by_mpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr;
}

}  // namespace

StudyRanks::StudyRanks() {
#ifdef UAVCA_WITH_MPI
  if (!launched_by_mpirun()) return;
  int provided = 0;
  // Only the main thread talks MPI; the workers only simulate.
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  mpi_ = true;
#else
  if (launched_by_mpirun()) {
    throw InputError("this uavca was built without MPI (configure with -DUAVCA_WITH_MPI=ON)");
  }
#endif
}

StudyRanks::~StudyRanks() {
#ifdef UAVCA_WITH_MPI
  if (mpi_) MPI_Finalize();
#endif
}

std::vector<std::uint32_t> StudyRanks::deal(const std::vector<std::uint32_t>& pending, bool& ok) {
  std::vector<std::uint32_t> all = pending;
#ifdef UAVCA_WITH_MPI
  if (mpi_) {
    long long count = ok ? (long long)(pending.size()) : -1;
    MPI_Bcast(&count, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
    ok = count >= 0;
    if (!ok) return {};
    all.resize(std::size_t(count));
    if (count > 0) MPI_Bcast(all.data(), int(count), MPI_UINT32_T, 0, MPI_COMM_WORLD);
  }
#endif
  if (!ok) return {};
  total_ = all.size();
  std::vector<std::uint32_t> mine;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (int(i % std::size_t(size_)) == rank_) mine.push_back(all[i]);
  }
  return mine;
}

void StudyRanks::send([[maybe_unused]] const std::vector<RunRecord>& batch) {
#ifdef UAVCA_WITH_MPI
  const std::string text = encode(batch);
  MPI_Send(text.data(), int(text.size()), MPI_CHAR, 0, kTagBatch, MPI_COMM_WORLD);
#endif
}

void StudyRanks::abort_all([[maybe_unused]] int status) {
#ifdef UAVCA_WITH_MPI
  if (mpi_ && size_ > 1) MPI_Abort(MPI_COMM_WORLD, status);
#endif
}

void StudyRanks::send_done() {
#ifdef UAVCA_WITH_MPI
  MPI_Send(nullptr, 0, MPI_CHAR, 0, kTagDone, MPI_COMM_WORLD);
#endif
}

void StudyRanks::receive([[maybe_unused]] const std::function<void(std::vector<RunRecord>&&)>& sink,
                         [[maybe_unused]] bool until_all_done) {
#ifdef UAVCA_WITH_MPI
  if (!mpi_) return;
  while (ranks_done_ < size_ - 1) {
    MPI_Status status;
    int waiting = 0;
    if (until_all_done) {
      MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    } else {
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &waiting, &status);
      if (!waiting) return;
    }
    int length = 0;
    MPI_Get_count(&status, MPI_CHAR, &length);
    std::string text(std::size_t(length), '\0');
    MPI_Recv(text.data(), length, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    if (status.MPI_TAG == kTagDone) {
      ++ranks_done_;
    } else {
      sink(decode(text));
    }
  }
#endif
}

}  // namespace uavca::app
