// Cell crossings: an almost ideal gas (diameter 0.05 at n = 0.02, cells of edge 2.5 as for the
// dilute benchmark) in which nearly every event is a crossing. Reports ns per event, each event
// being a calendar pop and reinsert, a cell-list move, a scan of the newly adjacent layer of
// cells and the next crossing time.
#include <benchmark/benchmark.h>

#include "md/edmd/instances.hpp"
#include "md/init/initial_state.hpp"

namespace {

void BM_CrossingEvents(benchmark::State& state) {
  using namespace haff::md;
  const auto n = static_cast<std::size_t>(state.range(0));
  InitialState<3> init =
      make_initial_state<3>(n, 0.02, Placement::random, 1.0, 1, 0, VelocityDistribution::gaussian, 0.05);
  EngineOptions opt;
  opt.cell_edge = 2.5;
  Engine<3, ConstantRestitution> e(init, ConstantRestitution(1.0), {}, opt);
  std::uint64_t events = 0;
  for (auto _ : state) {
    e.run(StopCondition{.events = e.counters().events + 10000});
    events += 10000;
  }
  state.SetItemsProcessed(static_cast<long>(events));
  state.counters["crossing_fraction"] =
      static_cast<double>(e.counters().crossings) / static_cast<double>(e.counters().events);
}
BENCHMARK(BM_CrossingEvents)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

}  // namespace
