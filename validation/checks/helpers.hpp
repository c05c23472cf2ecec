#pragma once
// Building blocks shared by the check kinds: windows, per-realisation reductions, fits of the
// autocorrelation, computed model terms, figure series.

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "validation/check.hpp"
#include "validation/checks/check_kind.hpp"
#include "validation/estimators.hpp"
#include "validation/figure.hpp"
#include "validation/series.hpp"
#include "validation/theory_inputs.hpp"

namespace haff::validation::checks {

// production.tau_max; throws std::invalid_argument when the run ends on t or collisions only.
double tau_end(const md::config::RunConfig& config);

struct Window {
  double from = 0.0, to = 0.0;
};
// Parameters `<prefix>_from` and `<prefix>_to` (defaults: `from`, `to`).
Window window(Params& p, const std::string& prefix, double from, double to);

// Per realisation: the mean of its values at the indices (NaN skipped).
std::vector<double> per_realisation_mean(const std::vector<std::vector<double>>& rows,
                                         const std::vector<std::size_t>& idx);

// Time average over a window: mean over realisations of each realisation's average when there are
// at least 2 realisations, else blocking of the single run's samples (equally spaced grid only).
Estimate time_average(const Curves& c, const std::vector<std::size_t>& idx);

// Weights of the per-realisation fits. They must not be estimated from the scatter of the same
// realisations point by point: with few realisations such weights are noisy and correlated with
// the data, and the spread of the fitted slopes then underestimates their error (the calibration
// test shows it: 11% instead of 5% beyond the 95% quantile at R = 8). The weights are fixed by
// the noise model instead, evaluated on the smooth ensemble mean where they depend on the data:
//  uniform      for ln T (relative fluctuations of T are O(N^-1/2) at every tau);
//  relative     1/mean^2 for a quantity with constant relative noise (T^(-1/2));
//  vacf         for ln Cbar: var(Cbar) ~ (1 - Cbar^2)/(d N) for independent particles, so
//               w = Cbar^2/(1 - Cbar^2) at the ensemble mean (capped at 1e6 times the smallest).
std::vector<double> uniform_weights(std::size_t n);
std::vector<double> relative_weights(const std::vector<double>& mean, const std::vector<std::size_t>& idx);
std::vector<double> vacf_weights(const std::vector<double>& mean_cbar, const std::vector<std::size_t>& idx);

// Per realisation: the WLS slope of y[r][idx] against x[r][idx] (x per realisation, e.g. its t),
// with weights w (one per index).
std::vector<double> per_realisation_slopes(const std::vector<std::vector<double>>& x,
                                           const std::vector<std::vector<double>>& y,
                                           const std::vector<std::size_t>& idx, const std::vector<double>& w);

// The normalised autocorrelation per realisation: the observers' normalised series, or C/C(w, w)
// formed per realisation from C when the lag grid has 0.
TwoTimeCurves normalised_vacf(const md::io::EnsembleResults& results);

// Decay rates of Cbar(w, w + lag) per realisation and waiting time:
//  initial: -b1 of the WLS fit ln Cbar = b1 lag + b2 lag^2 over 0 < lag <= lag_to (the slope at
//           lag 0, with the curvature fitted rather than biasing it);
//  mean:    -slope of the WLS line through ln Cbar over lag_from <= lag <= lag_to.
// Lags where the ensemble mean of Cbar is below min_cbar are left out for every realisation
// (the log of a noisy value near 0 is biased). Result [realisation][waiting index]; NaN where a
// waiting time has no usable lags.
enum class RateFit { initial, mean };
std::vector<std::vector<double>> vacf_rates(const TwoTimeCurves& c, RateFit fit, double lag_from, double lag_to,
                                            double min_cbar);

// Waiting-time indices inside [from, to].
std::vector<std::size_t> waiting_indices(const TwoTimeCurves& c, double from, double to);

// d tau/dt at tau_w for each realisation, from the derivative at tau_w of the quadratic through
// the three grid points of t(tau) nearest tau_w (second order in the spacing). The samples are
// placed at their exact tau = 2 step/N (a sample is taken at the first collision that reaches
// its grid point, up to 2/N late) when the series records its steps.
std::vector<double> collision_rate_at(const Curves& temperature_with_time, double tau_w, long long N);

// Names of computed model terms a kind offers, and their evaluation from a prediction function
// of the Sonine approximation and the tagged-particle closure:
//   "sonine"     |p(linear) - p(maxwellian)|: the next Sonine order is bounded by the size of
//                the first (a3 is of the order of a2: Brilliantov & Poeschel, EPL 74, 424 (2006))
//   "nonlinear"  |p(nonlinear) - p(linear)|: the a2^2 terms (Brilliantov & Poeschel, PRE 61, 2809 (2000))
//   "closure"    |p(standard) - p(modified)|: the spread of first-Sonine closures of the
//                tagged-particle problem (Garzo, Santos & Montanero, Physica A 376, 94 (2007))
using Prediction = std::function<double(theory::SonineApproximation, theory::VacfSonineClosure)>;
void add_computed_terms(Check& c, const std::vector<std::string>& requested, const Prediction& predict,
                        theory::SonineApproximation approximation, theory::VacfSonineClosure closure);
// Reads `model` (a list of names) and rejects names outside `supported`.
std::vector<std::string> requested_terms(Params& p, const std::set<std::string>& supported);

void fill(Check& c, const Estimate& e);

// The computed term "finite_n" of a steady temperature Ts of N particles in d dimensions: T
// fluctuates by O(N^-1/2) and the tau-clock average weights it by omega ~ sqrt(T), a bias of about
// Var(T)/(2T) = T/(dN); the term is twice that bound.
ModelTerm finite_n_temperature_term(double Ts, int d, long long N);

// The figure of a steady-temperature check: the ensemble-mean T(tau) with its errors on log axes,
// the averaging window's start marked; the caller adds the theory's lines.
Figure steady_temperature_figure(std::string title, const Curves& T, double window_from);

// The check of an estimate against a prediction with Sonine-term variants, as the rate and
// frequency kinds report it: named after the context, the estimate filled in (its method appended
// to `estimator`), the prediction at (approximation, standard closure) and the requested computed
// terms added. The caller words c.prediction.
Check predicted_check(const CheckContext& ctx, std::string observable, std::string estimator, const Estimate& e,
                      const Prediction& predict, theory::SonineApproximation approximation,
                      const std::vector<std::string>& terms);

PlotSeries points(std::string label, std::vector<double> x, std::vector<double> y, std::vector<double> yerr = {});
PlotSeries line(std::string label, std::vector<double> x, std::vector<double> y, PlotStyle style = PlotStyle::line);

// Selected values of a vector.
std::vector<double> pick(const std::vector<double>& v, const std::vector<std::size_t>& idx);

}  // namespace haff::validation::checks
