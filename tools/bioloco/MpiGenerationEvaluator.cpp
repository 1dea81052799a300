#include "MpiGenerationEvaluator.h"

#include <cstdio>
#include <cstdlib>

#ifdef BIOLOCO_WITH_MPI
#include <mpi.h>
#endif

namespace bioloco::cli {

namespace {
constexpr int kTermFields = 18;

void pack(const GaitObjectiveTerms& t, double* f) {
  const double status = t.status == "ok" ? 0 : t.status == "fell" ? 1 : t.status == "unstable" ? 2
                      : t.status == "interrupted" ? 4 : t.status == "over_budget" ? 5 : 3;
  const double v[kTermFields] = {t.speed, t.fall, t.effort, t.cot, t.cost, t.failed ? 1.0 : 0.0, status,
                                 t.mean_speed_mps, t.simulated_time_s, t.J_M_W, t.J_L_N2m2, t.cost_of_transport,
                                 t.upright, t.head, t.heading, t.lateral, t.J_R_N2m2, 1.0 /* filled */};
  std::copy(v, v + kTermFields, f);
}

GaitObjectiveTerms unpack(const double* f) {
  GaitObjectiveTerms t;
  t.speed = f[0], t.fall = f[1], t.effort = f[2], t.cot = f[3], t.cost = f[4];
  t.failed = f[5] != 0;
  const int status = static_cast<int>(f[6]);
  t.status = status == 0 ? "ok" : status == 1 ? "fell" : status == 2 ? "unstable" : status == 4 ? "interrupted"
                                                                        : status == 5 ? "over_budget" : "exception";
  if (t.failed) t.message = "failed on another MPI rank (see that rank's log)";
  t.mean_speed_mps = f[7], t.simulated_time_s = f[8], t.J_M_W = f[9], t.J_L_N2m2 = f[10];
  t.cost_of_transport = f[11];
  t.upright = f[12], t.head = f[13], t.heading = f[14], t.lateral = f[15], t.J_R_N2m2 = f[16];
  return t;
}

#ifdef BIOLOCO_WITH_MPI
/** Evaluates this rank's share of a generation into a λ × kTermFields array (zeros elsewhere). */
std::vector<double> evaluateShare(const ControllerOptimizer& opt, const std::vector<Eigen::VectorXd>& xs, int threads,
                                  std::vector<GaitObjectiveTerms>* local = nullptr) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const int lambda = static_cast<int>(xs.size());
  std::vector<int> mine;
  for (int k = rank; k < lambda; k += size) mine.push_back(k);
  std::vector<GaitObjectiveTerms> terms(lambda);
  opt.evaluateSamples(xs, mine, threads, terms);
  std::vector<double> out(static_cast<std::size_t>(lambda) * kTermFields, 0.0);
  for (int k : mine) {
    pack(terms[k], &out[static_cast<std::size_t>(k) * kTermFields]);
    // An interrupted sample is no failure: rank 0 discards the whole generation (docs/reliability.md).
    if (terms[k].failed && rank != 0 && terms[k].status != "interrupted")
      std::fprintf(stderr, "[optimize rank %d] sample %d failed (%s): %s\n", rank, k, terms[k].status.c_str(),
                   terms[k].message.c_str());
  }
  if (local) *local = std::move(terms);
  return out;
}

void broadcastGeneration(std::vector<Eigen::VectorXd>& xs, int* lambda, int* n) {
  int header[2] = {*lambda, *n};
  MPI_Bcast(header, 2, MPI_INT, 0, MPI_COMM_WORLD);
  *lambda = header[0];
  *n = header[1];
  std::vector<double> flat(static_cast<std::size_t>(*lambda) * *n);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    for (int k = 0; k < *lambda; ++k)
      for (int i = 0; i < *n; ++i) flat[static_cast<std::size_t>(k) * *n + i] = xs[k](i);
  if (!flat.empty()) MPI_Bcast(flat.data(), static_cast<int>(flat.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  if (rank != 0) {
    xs.assign(*lambda, Eigen::VectorXd(*n));
    for (int k = 0; k < *lambda; ++k)
      for (int i = 0; i < *n; ++i) xs[k](i) = flat[static_cast<std::size_t>(k) * *n + i];
  }
}
#endif
}  // namespace

bool launchedUnderMpi() {
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  return size && std::atoi(size) > 1;
}

#ifdef BIOLOCO_WITH_MPI
std::pair<int, int> mpiInit(int* argc, char*** argv) {
  MPI_Init(argc, argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return {rank, size};
}
void mpiFinalize() { MPI_Finalize(); }

std::function<void(const std::vector<Eigen::VectorXd>&, std::vector<GaitObjectiveTerms>&)> mpiDistributor(
    const ControllerOptimizer& opt, int threads) {
  return [&opt, threads](const std::vector<Eigen::VectorXd>& xs, std::vector<GaitObjectiveTerms>& terms) {
    std::vector<Eigen::VectorXd> copy = xs;
    int lambda = static_cast<int>(xs.size()), n = lambda ? static_cast<int>(xs[0].size()) : 0;
    broadcastGeneration(copy, &lambda, &n);
    std::vector<GaitObjectiveTerms> local;
    const std::vector<double> mine = evaluateShare(opt, copy, threads, &local);
    std::vector<double> all(mine.size(), 0.0);
    MPI_Reduce(mine.data(), all.data(), static_cast<int>(mine.size()), MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
    int size = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    for (int k = 0; k < lambda; ++k) {
      const double* f = &all[static_cast<std::size_t>(k) * kTermFields];
      if (f[kTermFields - 1] != 1.0) throw std::runtime_error("MPI: sample " + std::to_string(k) + " came back empty");
      terms[k] = (k % size == 0) ? local[k] : unpack(f);  // rank 0's own samples keep their messages
    }
  };
}

void mpiWorkerLoop(const ControllerOptimizer& opt, int threads) {
  for (;;) {
    std::vector<Eigen::VectorXd> xs;
    int lambda = 0, n = 0;
    broadcastGeneration(xs, &lambda, &n);
    if (lambda == 0) return;
    const std::vector<double> mine = evaluateShare(opt, xs, threads);
    MPI_Reduce(mine.data(), nullptr, static_cast<int>(mine.size()), MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  }
}

void mpiStopWorkers() {
  int header[2] = {0, 0};
  MPI_Bcast(header, 2, MPI_INT, 0, MPI_COMM_WORLD);
}
#else
std::pair<int, int> mpiInit(int*, char***) { return {0, 1}; }
void mpiFinalize() {}
std::function<void(const std::vector<Eigen::VectorXd>&, std::vector<GaitObjectiveTerms>&)> mpiDistributor(
    const ControllerOptimizer&, int) {
  throw std::runtime_error("bioloco was built without MPI (Open MPI not found at configure time)");
}
void mpiWorkerLoop(const ControllerOptimizer&, int) {}
void mpiStopWorkers() {}
#endif

}  // namespace bioloco::cli
