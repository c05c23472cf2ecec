#pragma once
// One realisation of a run, the paper's protocol: build the initial state from (seed,
// realisation), equilibrate elastically (r = 1, no thermostat) to equilibration.tau, reset the
// clock (tau = t = 0), switch to the production rule and thermostat, attach the recorders, run to
// the production end, and return the records.
//
// The engine runs in chunks of events; between chunks a RealisationControl (the ensemble driver)
// is asked whether to go on, to deposit a checkpoint of the full state and go on, or to deposit
// and stop. Chunking does not change the trajectory, and a realisation restored from a deposited
// state continues bit for bit (the same records as an uninterrupted run).

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "md/common/state_arrays.hpp"
#include "md/observers/snapshots.hpp"
#include "md/run/plan.hpp"

namespace haff::md::run {

enum class Phase { equilibration, production };
const char* name(Phase p);

struct RealisationProgress {
  std::int64_t realisation = 0;
  Phase phase = Phase::equilibration;
  double tau = 0.0, time = 0.0, temperature = 0.0;     // on the current phase's clock
  std::uint64_t collisions = 0;                        // both phases so far
  std::uint64_t events = 0;                            // both phases so far
  std::uint64_t collisions_here = 0, events_here = 0;  // since this process built or restored it
  double fraction = 0.0;                               // estimated share of the realisation's work done
};

// Work and final state of a finished realisation.
struct RealisationTotals {
  std::uint64_t collisions = 0, events = 0;                        // both phases
  std::uint64_t production_collisions = 0, production_events = 0;  // production only
  double tau = 0.0, time = 0.0, temperature = 0.0;                 // at the production end
  double wall_s = 0.0;  // wall-clock seconds spent on it (summed over interrupted runs)
  bool operator==(const RealisationTotals&) const = default;
};

struct RealisationResult {
  std::int64_t realisation = 0;
  std::vector<SeriesRecord> observables;  // aligned with plan.layout.observables
  std::vector<SeriesRecord> dynamics;     // aligned with plan.layout.dynamics
  std::vector<Snapshot> snapshots;        // only for the first realisation (ensemble.first)
  RealisationTotals totals;
  std::uint64_t collisions_here = 0, events_here = 0;  // simulated by this process
};

enum class Request { proceed, checkpoint, stop };

class RealisationControl {
 public:
  virtual ~RealisationControl() = default;
  // Between two chunks of events.
  virtual Request poll(const RealisationProgress& progress) = 0;
  // The full state, after poll() returned checkpoint or stop.
  virtual void deposit(std::int64_t realisation, StateArrays state) = 0;
};

// Thrown by run_realisation after it deposited its state on a stop request.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(std::int64_t realisation);
  std::int64_t realisation;
};

struct RealisationOptions {
  RealisationControl* control = nullptr;  // none: run to the end
  const StateArrays* resume = nullptr;    // continue from a deposited state
  std::uint64_t chunk_events = 0;         // events between polls; 0: N / 2 within [10^4, 5 10^5]
};

// Runs (or continues) realisation `realisation` of plan.config. Throws Unavailable for a
// configuration this build cannot run, Interrupted after a stop request, and the engine's errors
// (e.g. InelasticCollapse).
RealisationResult run_realisation(const RunPlan& plan, std::int64_t realisation,
                                  const RealisationOptions& options = {});

// Adds one realisation's records to tables laid out by the same plan.
void insert(io::EnsembleResults& results, const RealisationResult& r);

}  // namespace haff::md::run
