#include "optimize/mpi_evaluator.h"

#include <cstdlib>
#include <stdexcept>

#ifdef KW_HAVE_MPI
#include <mpi.h>
#endif

namespace kw {

bool mpi_built() {
#ifdef KW_HAVE_MPI
  return true;
#else
  return false;
#endif
}

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

#ifdef KW_HAVE_MPI

namespace {

// the message rank 0 broadcasts before each generation
enum Command : int { kStop = 0, kEvaluate = 1 };

}  // namespace

MpiSession::MpiSession() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  MPI_Finalize();
}

void MpiSession::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

MpiEvaluator::MpiEvaluator(const MpiSession& session, ThreadedEvaluator& local)
    : session_(session), local_(local) {}

MpiEvaluator::~MpiEvaluator() {
  stop_workers();
}

void MpiEvaluator::stop_workers() {
  if (stopped_) return;
  stopped_ = true;
  int header[2] = {kStop, 0};
  MPI_Bcast(header, 2, MPI_INT, 0, MPI_COMM_WORLD);
}

std::vector<double> MpiEvaluator::evaluate(const ModulationParams& p,
                                           const std::vector<Theta>& candidates) {
  // header, then P and the candidates as one array of doubles
  int header[2] = {kEvaluate, static_cast<int>(candidates.size())};
  MPI_Bcast(header, 2, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<double> data = {p.x, p.y, p.z};
  for (const Theta& t : candidates)
    for (double v : t.to_array()) data.push_back(v);
  MPI_Bcast(data.data(), static_cast<int>(data.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  const std::vector<double> mine =
      local_.evaluate_share(p, candidates, session_.rank(), session_.size());
  std::vector<double> all(candidates.size(), 0.0);
  MPI_Reduce(mine.data(), all.data(), static_cast<int>(mine.size()), MPI_DOUBLE, MPI_SUM, 0,
             MPI_COMM_WORLD);
  return all;
}

void serve_mpi_worker(const MpiSession& session, ThreadedEvaluator& local) {
  for (;;) {
    int header[2] = {kStop, 0};
    MPI_Bcast(header, 2, MPI_INT, 0, MPI_COMM_WORLD);
    if (header[0] != kEvaluate) return;
    std::vector<double> data(3 + static_cast<size_t>(header[1]) * Theta::kSize);
    MPI_Bcast(data.data(), static_cast<int>(data.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
    const ModulationParams p{data[0], data[1], data[2]};
    std::vector<Theta> candidates;
    for (int i = 0; i < header[1]; ++i) {
      std::array<double, Theta::kSize> v;
      for (int j = 0; j < Theta::kSize; ++j) v[j] = data[3 + i * Theta::kSize + j];
      candidates.push_back(Theta::from_array(v));
    }
    const std::vector<double> mine =
        local.evaluate_share(p, candidates, session.rank(), session.size());
    MPI_Reduce(mine.data(), nullptr, static_cast<int>(mine.size()), MPI_DOUBLE, MPI_SUM, 0,
               MPI_COMM_WORLD);
  }
}

#else  // built without MPI: the same interface, refusing at construction

namespace {
[[noreturn]] void no_mpi() {
  throw std::runtime_error(
      "this kinectwalker was built without MPI (cmake -DKW_WITH_MPI=ON "
      "with libopenmpi-dev installed)");
}
}  // namespace

MpiSession::MpiSession() {
  no_mpi();
}
MpiSession::~MpiSession() = default;
void MpiSession::abort(int code) const {
  std::exit(code);
}
MpiEvaluator::MpiEvaluator(const MpiSession& session, ThreadedEvaluator& local)
    : session_(session), local_(local) {
  no_mpi();
}
MpiEvaluator::~MpiEvaluator() = default;
void MpiEvaluator::stop_workers() {}
std::vector<double> MpiEvaluator::evaluate(const ModulationParams&, const std::vector<Theta>&) {
  no_mpi();
}
void serve_mpi_worker(const MpiSession&, ThreadedEvaluator&) {
  no_mpi();
}

#endif

}  // namespace kw
