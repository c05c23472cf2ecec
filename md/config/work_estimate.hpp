#pragma once
// How much work a run is, estimated from its configuration alone with the closed forms of kinetic
// theory (nothing is simulated), so that a run that can never finish is refused by the check
// (`haff run --check` and the run itself), naming the keys that make it so, and a very long one is
// warned of.
//
// Per realisation, in events (or the equivalent work):
//  - collisions: N tau / 2 in each phase, tau from equilibration.tau and the production end
//    (production.tau_max, production.collisions_max, or production.t_max times the collision
//    frequency at max(T0, Ts), an upper bound);
//  - on the event-driven engine, the cell crossings of the free flights: a particle crosses
//    c_d / a cell walls per unit length (c_d = d <|v_x|>/<|v|>, 3/2 in 3D and 4/pi in 2D; a the
//    cell edge), and flies one mean free path l per collision, which does not depend on T: N tau l
//    c_d / a crossings for a phase of tau collisions per particle;
//  - N per thermostat kick (every velocity changes, every prediction is redone), production time
//    over thermostat.dt kicks, with the production time from t_max or from tau_max at the collision
//    frequency at max(T0, Ts) (a lower bound).
// It is an order of magnitude, meant to tell a run of 10^10 events from one of 10^300: at n = 0.02
// in 3D docs/engine.md measures 14.4 events per collision (13.3 of them cell crossings), and the
// estimate gives 14.4 (13.4 crossings); tests/md/config/test_work_estimate.cpp holds it to 20%.

#include <string>
#include <vector>

#include "md/config/config.hpp"

namespace haff::md::config {

struct WorkPart {
  std::string what;  // "cell crossings between collisions"
  std::string why;   // the keys that set it, with the values that make it large
  double events = 0.0;
};

struct WorkEstimate {
  double events = 0.0;          // all realisations
  std::vector<WorkPart> parts;  // largest first
};

// The estimate of a resolved configuration whose system keys passed the check.
WorkEstimate estimate_work(const RunConfig& config);

// More than this is refused: 10^18 events would take 30 years at 10^9 per second, and a 64-bit
// event counter holds 1.8 10^19.
inline constexpr double unfinishable_events = 1e18;
// More than this is warned of: the paper-scale ensemble (paper/README.md: 1.8 10^10 collisions at
// 14.4 events per collision) is about 2 10^11 events.
inline constexpr double long_run_events = 1e14;

// The refusal of a run beyond unfinishable_events, or empty.
std::string unfinishable_run_error(const RunConfig& config);
// The warning for a run beyond long_run_events (and within unfinishable_events), or empty.
std::string long_run_warning(const RunConfig& config);

}  // namespace haff::md::config
