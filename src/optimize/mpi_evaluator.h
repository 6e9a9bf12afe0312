// The optimisation across the processes of an MPI job (docs/design.md §8, scale-out): rank 0 runs
// the grid schedule and CMA-ES and broadcasts each generation; every rank, rank 0 included,
// evaluates its share (candidates i with i % size == rank) on its own threads; the values are
// summed back to rank 0 (each slot is set by one rank, the others add an exact 0). Determinism
// therefore holds for any number of ranks and threads.
//
// Built only with the CMake option KW_WITH_MPI (and OpenMPI found); otherwise mpi_built() is false
// and the classes below throw std::runtime_error when constructed.
#pragma once

#include "optimize/generation_evaluator.h"

namespace kw {

// true if this binary was built with MPI
bool mpi_built();
// true if this process was started by mpirun/mpiexec (OpenMPI, PMI or PMIx environment), i.e.
// whether a command should join an MPI job rather than run alone
bool launched_by_mpi();

// MPI_Init_thread (funneled: only the main thread calls MPI) / MPI_Finalize.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  // ends every rank at once (an error on rank 0 while the others wait)
  [[noreturn]] void abort(int code) const;

 private:
  int rank_ = 0, size_ = 1;
};

// Rank 0's evaluator: shares each generation with the worker ranks.
class MpiEvaluator : public GenerationEvaluator {
 public:
  MpiEvaluator(const MpiSession& session, ThreadedEvaluator& local);
  // tells the workers to return from serve_mpi_worker(); also done by the destructor
  ~MpiEvaluator() override;
  void stop_workers();

  std::vector<double> evaluate(const ModulationParams& p,
                               const std::vector<Theta>& candidates) override;

 private:
  const MpiSession& session_;
  ThreadedEvaluator& local_;
  bool stopped_ = false;
};

// A worker rank's loop: evaluate the generations rank 0 broadcasts until it says stop.
void serve_mpi_worker(const MpiSession& session, ThreadedEvaluator& local);

}  // namespace kw
