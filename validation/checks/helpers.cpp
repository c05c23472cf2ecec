#include "validation/checks/helpers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "md/stats/summary.hpp"

namespace haff::validation::checks {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

bool equally_spaced(const std::vector<double>& grid, const std::vector<std::size_t>& idx) {
  if (idx.size() < 3) return false;
  const double step = grid[idx[1]] - grid[idx[0]];
  for (std::size_t k = 1; k < idx.size(); ++k)
    if (idx[k] != idx[k - 1] + 1 || std::abs(grid[idx[k]] - grid[idx[k - 1]] - step) > 1e-9 * std::abs(step))
      return false;
  return true;
}
}  // namespace

double tau_end(const md::config::RunConfig& config) {
  if (!config.production.tau_max)
    throw std::invalid_argument(
        "this check needs production.tau_max (the run must end at a collision count per particle)");
  return *config.production.tau_max;
}

Window window(Params& p, const std::string& prefix, double from, double to) {
  Window w;
  w.from = p.number(prefix + "_from", from);
  w.to = p.number(prefix + "_to", to);
  if (!(w.to > w.from))
    throw std::invalid_argument(
        fmt::format("{}: {}_to = {} must exceed {}_from = {}", p.where(), prefix, w.to, prefix, w.from));
  return w;
}

std::vector<double> per_realisation_mean(const std::vector<std::vector<double>>& rows,
                                         const std::vector<std::size_t>& idx) {
  std::vector<double> out;
  for (const auto& row : rows) {
    double sum = 0;
    std::size_t n = 0;
    for (auto i : idx)
      if (std::isfinite(row[i])) {
        sum += row[i];
        ++n;
      }
    out.push_back(n ? sum / static_cast<double>(n) : nan);
  }
  return out;
}

Estimate time_average(const Curves& c, const std::vector<std::size_t>& idx) {
  if (idx.empty()) throw MissingData(fmt::format("no samples of {} in the window", c.name));
  if (c.count() >= 2) {
    Estimate e = mean_over_realisations(per_realisation_mean(c.value, idx));
    e.method = fmt::format("average over {} samples in each realisation, {}", idx.size(), e.method);
    return e;
  }
  if (c.count() == 1) {
    if (!equally_spaced(c.grid, idx))
      throw std::invalid_argument(fmt::format(
          "one realisation of {}: blocking needs an equally spaced (linear) sampling grid over the window", c.name));
    std::vector<double> series;
    for (auto i : idx) series.push_back(c.value[0][i]);
    return blocking_mean(series, 8);
  }
  throw MissingData(fmt::format("series {} has no realisations", c.name));
}

std::vector<double> uniform_weights(std::size_t n) {
  return std::vector<double>(n, 1.0);
}

std::vector<double> relative_weights(const std::vector<double>& mean, const std::vector<std::size_t>& idx) {
  std::vector<double> w;
  for (auto i : idx) w.push_back(std::isfinite(mean[i]) && mean[i] != 0 ? 1.0 / (mean[i] * mean[i]) : 0.0);
  return w;
}

std::vector<double> vacf_weights(const std::vector<double>& mean_cbar, const std::vector<std::size_t>& idx) {
  std::vector<double> w;
  for (auto i : idx) {
    const double c = mean_cbar[i];
    w.push_back(std::isfinite(c) && c > 0 ? c * c / std::max(1.0 - c * c, 1e-12) : 0.0);
  }
  double lo = INFINITY;
  for (double x : w)
    if (x > 0) lo = std::min(lo, x);
  for (auto& x : w) x = std::min(x, 1e6 * lo);
  return w;
}

std::vector<double> per_realisation_slopes(const std::vector<std::vector<double>>& x,
                                           const std::vector<std::vector<double>>& y,
                                           const std::vector<std::size_t>& idx, const std::vector<double>& w) {
  std::vector<double> out;
  for (std::size_t r = 0; r < y.size(); ++r) {
    std::vector<double> xs, ys;
    for (auto i : idx) {
      xs.push_back(x[r][i]);
      ys.push_back(y[r][i]);
    }
    out.push_back(fit_line(xs, ys, w).slope);
  }
  return out;
}

TwoTimeCurves normalised_vacf(const md::io::EnsembleResults& results) {
  if (has_two_time(results, series::vacf_normalised)) return two_time(results, series::vacf_normalised);
  TwoTimeCurves c = two_time(results, series::vacf);
  if (c.lag.empty() || c.lag.front() != 0.0)
    throw MissingData("the autocorrelation has no lag 0 and no normalised series: cannot form C/C(w, w)");
  for (auto& rec : c.value)
    for (auto& row : rec) {
      const double c0 = row[0];
      for (auto& x : row) x /= c0;
    }
  c.name = std::string(series::vacf_normalised);
  return c;
}

std::vector<std::size_t> waiting_indices(const TwoTimeCurves& c, double from, double to) {
  auto idx = window_indices(c.waiting, from, to);
  if (idx.empty()) throw MissingData(fmt::format("no waiting time of {} in [{}, {}]", c.name, from, to));
  return idx;
}

std::vector<std::vector<double>> vacf_rates(const TwoTimeCurves& c, RateFit fit, double lag_from, double lag_to,
                                            double min_cbar) {
  const std::size_t R = c.count(), W = c.waiting.size();
  std::vector<std::vector<double>> rates(R, std::vector<double>(W, nan));
  const auto lags = window_indices(c.lag, fit == RateFit::initial ? 0.0 : lag_from, lag_to);
  for (std::size_t w = 0; w < W; ++w) {
    const auto mean = c.mean(w);
    std::vector<std::size_t> use;
    for (auto l : lags)
      if (std::isfinite(mean[l]) && mean[l] >= min_cbar && (fit == RateFit::mean || c.lag[l] > 0.0)) use.push_back(l);
    if (use.size() < (fit == RateFit::initial ? 2u : 2u)) continue;
    // ln Cbar per realisation at the usable lags.
    std::vector<std::vector<double>> logs(R, std::vector<double>(c.lag.size(), nan));
    for (std::size_t r = 0; r < R; ++r)
      for (auto l : use) {
        const double v = c.value[r][w][l];
        logs[r][l] = v > 0 ? std::log(v) : nan;
      }
    const auto weights = vacf_weights(mean, use);
    std::vector<double> x;
    for (auto l : use) x.push_back(c.lag[l]);
    for (std::size_t r = 0; r < R; ++r) {
      std::vector<double> y;
      for (auto l : use) y.push_back(logs[r][l]);
      if (fit == RateFit::initial)
        rates[r][w] = -fit_quadratic_through_origin(x, y, weights)[0];
      else
        rates[r][w] = -fit_line(x, y, weights).slope;
    }
  }
  return rates;
}

std::vector<double> collision_rate_at(const Curves& c, double tau_w, long long N) {
  if (c.clock != md::io::Clock::tau) throw std::invalid_argument("collision_rate_at needs a series on the tau grid");
  // The three grid points nearest tau_w.
  std::vector<std::size_t> order(c.grid.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return std::abs(c.grid[a] - tau_w) < std::abs(c.grid[b] - tau_w); });
  if (order.size() < 3) throw MissingData("collision rate: the tau grid has fewer than 3 points");
  std::array<std::size_t, 3> p{order[0], order[1], order[2]};
  std::sort(p.begin(), p.end());
  auto exact_tau = [&](std::size_t i) {
    return c.step.size() == c.grid.size() && N > 0 ? 2.0 * static_cast<double>(c.step[i]) / static_cast<double>(N)
                                                   : c.grid[i];
  };
  const double x0 = exact_tau(p[0]), x1 = exact_tau(p[1]), x2 = exact_tau(p[2]);
  std::vector<double> out;
  for (std::size_t r = 0; r < c.count(); ++r) {
    const double y0 = c.other[r][p[0]], y1 = c.other[r][p[1]], y2 = c.other[r][p[2]];
    // Derivative of the Lagrange interpolant of t(tau) at tau_w.
    const double x = tau_w;
    const double dt = y0 * ((x - x1) + (x - x2)) / ((x0 - x1) * (x0 - x2)) +
                      y1 * ((x - x0) + (x - x2)) / ((x1 - x0) * (x1 - x2)) +
                      y2 * ((x - x0) + (x - x1)) / ((x2 - x0) * (x2 - x1));
    out.push_back(1.0 / dt);
  }
  return out;
}

void add_computed_terms(Check& c, const std::vector<std::string>& requested, const Prediction& predict,
                        theory::SonineApproximation approximation, theory::VacfSonineClosure closure) {
  using theory::SonineApproximation;
  using theory::VacfSonineClosure;
  for (const auto& name : requested) {
    ModelTerm t;
    if (name == "sonine") {
      t.value =
          std::abs(predict(SonineApproximation::linear, closure) - predict(SonineApproximation::maxwellian, closure));
      t.source =
          "next Sonine order, bounded by the size of the first Sonine correction (a3 is of the order of a2: "
          "Brilliantov "
          "& Poeschel, EPL 74, 424 (2006))";
    } else if (name == "nonlinear") {
      t.value =
          std::abs(predict(SonineApproximation::nonlinear, closure) - predict(SonineApproximation::linear, closure));
      t.source = "a2^2 terms of the moment equations (Brilliantov & Poeschel, PRE 61, 2809 (2000))";
    } else if (name == "closure") {
      t.value = std::abs(predict(approximation, VacfSonineClosure::standard) -
                         predict(approximation, VacfSonineClosure::modified));
      t.source =
          "spread of the first-Sonine closures of the tagged-particle problem (standard vs modified: Garzo, Santos & "
          "Montanero, Physica A 376, 94 (2007))";
    } else {
      throw std::invalid_argument("unknown computed model term " + name);
    }
    c.model.push_back(std::move(t));
  }
}

std::vector<std::string> requested_terms(Params& p, const std::set<std::string>& supported) {
  auto names = p.texts("model", std::vector<std::string>{});
  for (const auto& n : names)
    if (!supported.count(n)) {
      std::string list;
      for (const auto& s : supported) list += (list.empty() ? "" : ", ") + s;
      throw std::invalid_argument(
          fmt::format("{}: computed model term \"{}\" is not offered by this kind (offered: {})", p.where(), n,
                      list.empty() ? "none" : list));
    }
  return names;
}

ModelTerm finite_n_temperature_term(double Ts, int d, long long N) {
  return ModelTerm{2.0 * Ts / (d * static_cast<double>(N)),
                   "finite N: T fluctuates by O(N^-1/2) and the tau-clock average weights it by omega ~ sqrt(T), a "
                   "bias of about Var(T)/(2T) = T/(dN); twice that bound"};
}

Figure steady_temperature_figure(std::string title, const Curves& T, double window_from) {
  Figure f;
  f.title = std::move(title);
  f.xlabel = "tau (collisions per particle)";
  f.ylabel = "T";
  f.xscale = "symlog";
  f.yscale = "log";
  f.series.push_back(points("simulation", T.grid, T.mean(), T.error()));
  f.vlines = {window_from};
  f.caption = "Ensemble mean temperature approaching the steady state; the marker starts the averaging window.";
  return f;
}

void fill(Check& c, const Estimate& e) {
  c.measured = e.value;
  c.stderr_ = e.stderr_;
  c.distribution = e.distribution;
  c.dof = e.dof;
  if (c.estimator.empty())
    c.estimator = e.method;
  else
    c.estimator += "; " + e.method;
}

Check predicted_check(const CheckContext& ctx, std::string observable, std::string estimator, const Estimate& e,
                      const Prediction& predict, theory::SonineApproximation approximation,
                      const std::vector<std::string>& terms) {
  Check c;
  c.name = ctx.name();
  c.observable = std::move(observable);
  c.estimator = std::move(estimator);
  fill(c, e);
  c.predicted = predict(approximation, theory::VacfSonineClosure::standard);
  add_computed_terms(c, terms, predict, approximation, theory::VacfSonineClosure::standard);
  return c;
}

PlotSeries points(std::string label, std::vector<double> x, std::vector<double> y, std::vector<double> yerr) {
  return PlotSeries{std::move(label), PlotStyle::points, std::move(x), std::move(y), std::move(yerr)};
}

PlotSeries line(std::string label, std::vector<double> x, std::vector<double> y, PlotStyle style) {
  return PlotSeries{std::move(label), style, std::move(x), std::move(y), {}};
}

std::vector<double> pick(const std::vector<double>& v, const std::vector<std::size_t>& idx) {
  std::vector<double> out;
  for (auto i : idx) out.push_back(v[i]);
  return out;
}

}  // namespace haff::validation::checks
