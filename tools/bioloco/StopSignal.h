#pragma once
/** @file The `bioloco` command's clean stop: SIGINT (Ctrl-C) and SIGTERM set one process-wide flag that
 *  `simulate` and `optimize` hand to the library (SimulationOptions::stop_requested,
 *  ControllerOptimizerOptions::stop_requested). The run then ends at its next check interval with a complete
 *  partial result (simulate) or a valid checkpoint (optimize), and the command exits with kExitInterrupted.
 *  The handler only stores to a lock-free atomic (async-signal-safe) and is installed with SA_RESETHAND, so a
 *  second Ctrl-C kills the process at once (the usual default action: nothing more is written). */
#include <atomic>

namespace bioloco::cli {

/** Exit status of a run stopped by SIGINT or SIGTERM (128 + SIGINT, the shell's convention for Ctrl-C). */
constexpr int kExitInterrupted = 130;

/** Installs the SIGINT and SIGTERM handlers (idempotent) and returns the flag they set. */
const std::atomic<bool>* installStopSignalHandlers();

}  // namespace bioloco::cli
