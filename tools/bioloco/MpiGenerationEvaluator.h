#pragma once
/** @file
 * Spreads each CMA-ES generation over MPI ranks (Open MPI): rank 0 owns the CMA-ES state and the output files;
 * every rank (rank 0 included) evaluates the samples k with k mod size == rank, on its own threads, and the
 * costs come back to rank 0 by sample index. Each sample's result does not depend on where it ran, so a run
 * gives the same result with any number of ranks and threads. Built only when Open MPI is found.
 *
 * Protocol per generation: broadcast {λ, n}, then the λ·n normalized points; each rank fills its samples'
 * terms into a λ × kTermFields array; MPI_Reduce(SUM) to rank 0 (the rows are disjoint). {0, 0} ends the
 * workers' loop. Failure messages stay on the rank that saw them (logged there with the rank number).
 */
#include "bioloco/optimization/ControllerOptimizer.h"

namespace bioloco::cli {

/** True when started by mpirun with more than one rank (OMPI_COMM_WORLD_SIZE > 1). */
bool launchedUnderMpi();

/** Initializes MPI; returns {rank, size}. */
std::pair<int, int> mpiInit(int* argc, char*** argv);
void mpiFinalize();

/** The `distribute` hook for rank 0. */
std::function<void(const std::vector<Eigen::VectorXd>&, std::vector<GaitObjectiveTerms>&)> mpiDistributor(
    const ControllerOptimizer& optimizer, int threads);
/** The loop of ranks > 0: evaluates their share of each generation until rank 0 says stop. */
void mpiWorkerLoop(const ControllerOptimizer& optimizer, int threads);
/** Rank 0: tells the workers to stop (always call it, also after an exception). */
void mpiStopWorkers();

}  // namespace bioloco::cli
