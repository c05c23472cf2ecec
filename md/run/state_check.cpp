#include "md/run/state_check.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace haff::md::run {

namespace {

// Round-off allowances: a position may sit on the box edge, and two spheres in contact may come
// out closer than sigma by a few ulps after many collisions. Real damage is far larger.
constexpr double edge_slack = 1e-9;
constexpr double overlap_slack = 1e-8;

[[noreturn]] void damaged(std::int64_t r, const std::string& what) {
  throw std::runtime_error(fmt::format(
      "the checkpoint's state of realisation {} is damaged: {}; the checkpoint is left as it is (start afresh "
      "with --force, or resume an intact copy)",
      r, what));
}

void check_finite(std::int64_t r, const std::string& name, const std::vector<double>& values, std::size_t columns) {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      damaged(r, fmt::format("{} of particle {} is {}", name, i / std::max<std::size_t>(columns, 1), values[i]));
}

void check_in_box(std::int64_t r, const std::string& name, const std::vector<double>& x,
                  const std::vector<double>& edges) {
  const std::size_t d = edges.size();
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double L = edges[i % d];
    if (x[i] < -edge_slack * L || x[i] > L * (1.0 + edge_slack))
      damaged(r, fmt::format("{} of particle {} has component {} = {}, outside the box [0, {}]", name, i / d, i % d,
                             x[i], L));
  }
}

// No two particles closer than sigma at time `now`, each moved from its local time.
void check_no_overlap(std::int64_t r, const std::vector<double>& x, const std::vector<double>& v,
                      const std::vector<double>& local_time, double now, const std::vector<double>& edges,
                      double sigma) {
  const std::size_t d = edges.size(), n = local_time.size();
  std::vector<double> p(n * d);
  double volume = 1.0;
  for (double e : edges) volume *= e;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < d; ++k) {
      double y = x[d * i + k] + v[d * i + k] * (now - local_time[i]);
      y -= edges[k] * std::floor(y / edges[k]);
      p[d * i + k] = std::min(std::max(y, 0.0), std::nextafter(edges[k], 0.0));
    }
  // Cells at least sigma wide and no more cells than particles; fewer than 3 along an edge means
  // one cell there (every pair along it is compared, with the minimum image).
  const double spacing = std::max(
      sigma, std::pow(volume / static_cast<double>(std::max<std::size_t>(n, 1)), 1.0 / static_cast<double>(d)));
  std::vector<std::int64_t> count(d);
  std::int64_t cells = 1;
  for (std::size_t k = 0; k < d; ++k) {
    count[k] = static_cast<std::int64_t>(std::floor(edges[k] / spacing));
    if (count[k] < 3) count[k] = 1;
    cells *= count[k];
  }
  auto cell_of = [&](std::size_t i, std::size_t k) {
    return std::min<std::int64_t>(count[k] - 1,
                                  static_cast<std::int64_t>(p[d * i + k] / edges[k] * static_cast<double>(count[k])));
  };
  std::vector<std::int64_t> head(static_cast<std::size_t>(cells), -1), next(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    std::int64_t c = 0;
    for (std::size_t k = d; k-- > 0;) c = c * count[k] + cell_of(i, k);
    next[i] = head[static_cast<std::size_t>(c)];
    head[static_cast<std::size_t>(c)] = static_cast<std::int64_t>(i);
  }
  const double limit2 = sigma * sigma * (1.0 - overlap_slack) * (1.0 - overlap_slack);
  const int neighbours = d == 3 ? 27 : 9;
  for (std::size_t i = 0; i < n; ++i) {
    for (int m = 0; m < neighbours; ++m) {
      std::int64_t c = 0;
      bool repeated = false;
      int rest = m;
      std::vector<std::int64_t> at(d);
      for (std::size_t k = 0; k < d; ++k) {
        const int offset = rest % 3 - 1;
        rest /= 3;
        if (count[k] == 1 && offset != 0) repeated = true;
        at[k] = (cell_of(i, k) + offset + count[k]) % count[k];
      }
      if (repeated) continue;
      for (std::size_t k = d; k-- > 0;) c = c * count[k] + at[k];
      for (std::int64_t j = head[static_cast<std::size_t>(c)]; j >= 0; j = next[static_cast<std::size_t>(j)]) {
        if (static_cast<std::size_t>(j) <= i) continue;
        double r2 = 0.0;
        for (std::size_t k = 0; k < d; ++k) {
          double dx = p[d * static_cast<std::size_t>(j) + k] - p[d * i + k];
          dx -= edges[k] * std::round(dx / edges[k]);
          r2 += dx * dx;
        }
        if (r2 < limit2)
          damaged(r, fmt::format("particles {} and {} overlap at t = {}: distance {} < sigma = {}", i, j, now,
                                 std::sqrt(r2), sigma));
      }
    }
  }
}

}  // namespace

void check_resumed_state(const config::RunConfig& c, std::int64_t r, const StateArrays& s) {
  const auto d = static_cast<std::size_t>(c.system.d);
  const auto N = static_cast<std::size_t>(c.system.N);
  try {
    const auto& v = s.get<double>("particles/velocity", N, d);
    check_finite(r, "the velocity", v, d);
    if (c.system.solver == config::Solver::dsmc) {
      if (s.has("particles/position")) check_finite(r, "the position", s.get<double>("particles/position", N, d), d);
      return;
    }
    const auto& x = s.get<double>("particles/position", N, d);
    const auto& t = s.get<double>("particles/local_time", N, 1);
    const double now = s.scalar<double>("engine/time");
    const auto& edges = s.get<double>("engine/box", d, 1);
    const double sigma = s.scalar<double>("engine/sigma");
    check_finite(r, "the position", x, d);
    check_finite(r, "the local time", t, 1);
    if (!std::isfinite(now)) damaged(r, fmt::format("engine/time is {}", now));
    for (std::size_t k = 0; k < d; ++k)
      if (!(edges[k] > 0.0) || edges[k] != c.system.box_edges()[k])
        damaged(r, fmt::format("engine/box[{}] = {} is not the configuration's box edge {}", k, edges[k],
                               c.system.box_edges()[k]));
    if (sigma != c.system.sigma) damaged(r, fmt::format("engine/sigma = {} is not system.sigma", sigma));
    check_in_box(r, "the position", x, edges);
    for (std::size_t i = 0; i < N; ++i)
      if (t[i] > now) damaged(r, fmt::format("the local time of particle {} is after the engine's time", i));
    check_no_overlap(r, x, v, t, now, edges, sigma);
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    if (what.rfind("the checkpoint's state", 0) == 0) throw;
    damaged(r, what);
  }
}

void check_snapshot(const config::RunConfig& c, std::size_t frame, const Snapshot& s) {
  const auto d = static_cast<std::size_t>(c.system.d);
  const auto N = static_cast<std::size_t>(c.system.N);
  const std::int64_t r = c.ensemble.first;
  const std::string name = fmt::format("the position in snapshot {}", frame);
  if (s.velocity.size() != N * d)
    damaged(r, fmt::format("snapshot {} has {} velocity values", frame, s.velocity.size()));
  check_finite(r, fmt::format("the velocity in snapshot {}", frame), s.velocity, d);
  check_finite(r, name, s.position, d);
  if (!std::isfinite(s.time) || !std::isfinite(s.tau))
    damaged(r, fmt::format("snapshot {} has a non-finite clock", frame));
  if (c.system.solver == config::Solver::edmd) {
    if (s.position.size() != N * d)
      damaged(r, fmt::format("snapshot {} has {} position values", frame, s.position.size()));
    check_in_box(r, name, s.position, c.system.box_edges());
  }
}

}  // namespace haff::md::run
