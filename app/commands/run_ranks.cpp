#include "app/commands/run_ranks.hpp"

#include <cstdlib>
#include <stdexcept>

#ifdef HAFF_HAVE_MPI
#include <mpi.h>
#endif

namespace haff::app {

bool Ranks::launched_as_rank() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

bool Ranks::built_with_mpi() {
#ifdef HAFF_HAVE_MPI
  return true;
#else
  return false;
#endif
}

std::vector<std::int64_t> Ranks::share(const std::vector<std::int64_t>& all) const {
  std::vector<std::int64_t> out;
  for (std::size_t k = static_cast<std::size_t>(rank_); k < all.size(); k += static_cast<std::size_t>(size_))
    out.push_back(all[k]);
  return out;
}

#ifdef HAFF_HAVE_MPI

Ranks::Ranks() {
  if (!launched_as_rank()) return;
  int provided = 0;
  // Only the supervising (main) thread calls MPI.
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Ranks::~Ranks() {
  if (initialised_) MPI_Finalize();
}

bool Ranks::any(bool value) const {
  if (size_ == 1) return value;
  int in = value ? 1 : 0, out = 0;
  MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
  return out != 0;
}

double Ranks::max(double value) const {
  if (size_ == 1) return value;
  double out = 0.0;
  MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return out;
}

std::uint64_t Ranks::sum(std::uint64_t value) const {
  if (size_ == 1) return value;
  std::uint64_t out = 0;
  MPI_Allreduce(&value, &out, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
  return out;
}

void Ranks::barrier() const {
  if (size_ > 1) MPI_Barrier(MPI_COMM_WORLD);
}

void Ranks::abort(int status) const {
  if (initialised_) MPI_Abort(MPI_COMM_WORLD, status);
  std::exit(status);
}

namespace {
constexpr int tag_integers = 1, tag_reals = 2;

template <class T>
std::vector<T> receive(int from, MPI_Datatype type, int tag) {
  MPI_Status status;
  MPI_Probe(from, tag, MPI_COMM_WORLD, &status);
  int count = 0;
  MPI_Get_count(&status, type, &count);
  std::vector<T> v(static_cast<std::size_t>(count));
  MPI_Recv(v.data(), count, type, from, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return v;
}
}  // namespace

void Ranks::gather(md::run::EnsembleRun& run, const md::run::RunPlan& plan) const {
  if (size_ == 1) return;
  // Layout of a message: integers = [R, realisation..., (collisions, events, production collisions,
  // production events) per realisation]; reals = per realisation, every one-time series' record
  // and other-clock record, every two-time record, then (tau, time, T, wall_s).
  if (rank_ != 0) {
    std::vector<std::int64_t> ints{static_cast<std::int64_t>(run.totals.size())};
    std::vector<double> reals;
    for (const auto& [r, t] : run.totals) ints.push_back(r);
    for (const auto& [r, t] : run.totals) {
      for (auto u : {t.collisions, t.events, t.production_collisions, t.production_events})
        ints.push_back(static_cast<std::int64_t>(u));
      for (const auto& s : run.results.observables) {
        const auto v = s.values.record(r), o = s.other_clock.record(r);
        reals.insert(reals.end(), v.begin(), v.end());
        reals.insert(reals.end(), o.begin(), o.end());
      }
      for (const auto& s : run.results.dynamics) {
        const auto v = s.values.record(r);
        reals.insert(reals.end(), v.begin(), v.end());
      }
      reals.insert(reals.end(), {t.tau, t.time, t.temperature, t.wall_s});
    }
    MPI_Send(ints.data(), static_cast<int>(ints.size()), MPI_INT64_T, 0, tag_integers, MPI_COMM_WORLD);
    MPI_Send(reals.data(), static_cast<int>(reals.size()), MPI_DOUBLE, 0, tag_reals, MPI_COMM_WORLD);
    return;
  }
  for (int from = 1; from < size_; ++from) {
    const auto ints = receive<std::int64_t>(from, MPI_INT64_T, tag_integers);
    const auto reals = receive<double>(from, MPI_DOUBLE, tag_reals);
    const auto R = static_cast<std::size_t>(ints.at(0));
    std::size_t at = 0;
    auto take = [&](std::size_t n) {
      if (at + n > reals.size()) throw std::runtime_error("MPI: a rank sent fewer values than its records need");
      std::vector<double> v(reals.begin() + static_cast<std::ptrdiff_t>(at),
                            reals.begin() + static_cast<std::ptrdiff_t>(at + n));
      at += n;
      return v;
    };
    for (std::size_t i = 0; i < R; ++i) {
      const std::int64_t r = ints.at(1 + i);
      const std::size_t c = 1 + R + 4 * i;
      md::run::RealisationResult res;
      res.realisation = r;
      for (std::size_t k = 0; k < plan.layout.observables.size(); ++k) {
        auto values = take(plan.layout.observables[k].values.record_size());
        auto other = take(plan.layout.observables[k].other_clock.record_size());
        res.observables.push_back(md::SeriesRecord{std::move(values), std::move(other)});
      }
      for (const auto& s : plan.layout.dynamics)
        res.dynamics.push_back(md::SeriesRecord{take(s.values.record_size()), {}});
      const auto f = take(4);
      res.totals = md::run::RealisationTotals{static_cast<std::uint64_t>(ints.at(c)),
                                              static_cast<std::uint64_t>(ints.at(c + 1)),
                                              static_cast<std::uint64_t>(ints.at(c + 2)),
                                              static_cast<std::uint64_t>(ints.at(c + 3)),
                                              f[0],
                                              f[1],
                                              f[2],
                                              f[3]};
      md::run::insert(run.results, res);
      run.totals[r] = res.totals;
    }
  }
}

#else  // a single process

Ranks::Ranks() = default;
Ranks::~Ranks() = default;
bool Ranks::any(bool value) const {
  return value;
}
double Ranks::max(double value) const {
  return value;
}
std::uint64_t Ranks::sum(std::uint64_t value) const {
  return value;
}
void Ranks::barrier() const {}
void Ranks::abort(int status) const {
  std::exit(status);
}
void Ranks::gather(md::run::EnsembleRun&, const md::run::RunPlan&) const {}

#endif

}  // namespace haff::app
