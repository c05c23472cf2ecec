#include "validation/report.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "haff/git_commit.hpp"
#include "haff/version.hpp"
#include "md/io/provenance.hpp"

namespace haff::validation {

namespace {

nlohmann::json number(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

std::string num(double x) {
  if (std::isnan(x)) return "–";
  if (std::isinf(x)) return x > 0 ? "∞" : "−∞";
  return fmt::format("{:.6g}", x);
}

std::string plus_minus(double m, double e) {
  if (!std::isfinite(e)) return num(m);
  return num(m) + " ± " + fmt::format("{:.2g}", e);
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

std::string md_cell(const std::string& s) {
  std::string out;
  for (char ch : s) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out;
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char ch : s) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  out << text;
}

std::string read_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const char* status_meaning(Status s) {
  switch (s) {
    case Status::pass:
      return "agrees with theory within k standard errors plus the model tolerance";
    case Status::fail:
      return "disagrees beyond the tolerance, or could not be evaluated";
    case Status::deviation:
      return "theory known not to hold here: the measured deviation is reported, not judged";
    case Status::skipped:
      return "this build cannot run the scenario (a capability is missing)";
  }
  return "";
}

std::string k_range(const std::vector<Check>& checks) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& c : checks)
    if (c.k_sigma > 0) {
      lo = std::min(lo, c.k_sigma);
      hi = std::max(hi, c.k_sigma);
    }
  if (!(hi >= lo)) return "–";
  return lo == hi ? fmt::format("{:.3g}", lo) : fmt::format("{:.3g} to {:.3g}", lo, hi);
}

std::string statistics_text(const SuiteResult& s) {
  const auto& t = s.tolerances;
  return fmt::format(
      "Suite false-alarm rate alpha = {} over M = {} statistical checks: each check fails by chance with probability "
      "alpha/M = {:.3g} if the theory is exact (Bonferroni), so k is the two-sided quantile of its null distribution "
      "at "
      "that rate (normal, or Student t with the estimator's degrees of freedom: k = {} here). The tolerance is k "
      "standard "
      "errors plus the stated model terms.",
      t.suite_false_alarm, t.statistical_checks, t.per_check_false_alarm, k_range(s.checks));
}

std::string model_text(const Check& c) {
  std::string out;
  for (const auto& m : c.model) out += (out.empty() ? "" : "; ") + num(m.value) + " (" + m.source + ")";
  return out.empty() ? "none" : out;
}

// Indices of the checks that were evaluated (not skipped), in report order.
std::vector<std::size_t> evaluated_checks(const SuiteResult& s) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < s.checks.size(); ++i)
    if (!s.checks[i].skipped) out.push_back(i);
  return out;
}

// Variants that ran (or failed to) first, the skipped ones after them.
std::vector<const VariantOutcome*> report_order(const SuiteResult& s) {
  std::vector<const VariantOutcome*> out;
  for (const auto& v : s.variants)
    if (v.state != VariantState::skipped) out.push_back(&v);
  for (const auto& v : s.variants)
    if (v.state == VariantState::skipped) out.push_back(&v);
  return out;
}

// ----- Markdown -----

void md_checks_table(std::ostringstream& o, const std::vector<Check>& checks, const std::vector<std::size_t>& which) {
  o << "| check | observable | measured ± stderr | predicted | tolerance | z | status |\n";
  o << "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (auto i : which) {
    const auto& c = checks[i];
    const bool evaluated = !c.skipped;
    const double tol = evaluated && c.expect_agreement ? c.tolerance() : NAN;
    o << "| " << md_cell(c.name) << " | " << md_cell(c.observable) << " | "
      << (evaluated ? plus_minus(c.measured, c.stderr_) : "–") << " | " << num(c.predicted) << " | " << num(tol)
      << " | " << (evaluated ? num(c.z()) : "–") << " | **" << to_string(c.status()) << "** |\n";
  }
}

// Theory and both solvers side by side, one row per observable and variant (Scenario::compare).
void md_comparisons(std::ostringstream& m, const SuiteResult& s) {
  if (s.comparisons.empty()) return;
  m << "\n## Theory, DSMC and EDMD side by side\n\n"
       "The same observable from two solvers at the same d, n, r and thermostat. Theory is the first-Sonine "
       "prediction at each run's N; the difference's prediction carries only the finite-N terms, so its z is what "
       "velocity correlations and clustering (absent from DSMC) do. Reported as measured deviations.\n\n";
  m << "| observable | variant | theory (a) | a | theory (b) | b | a − b | predicted a − b | z |\n"
       "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : s.comparisons) {
    const auto& d = s.checks[c.check];
    m << "| " << md_cell(c.check_id) << " | " << md_cell(c.label) << " | " << num(c.predicted_a) << " | "
      << fmt::format("{} {} (N = {})", c.solver_a, plus_minus(c.measured_a, c.stderr_a), c.N_a) << " | "
      << num(c.predicted_b) << " | "
      << fmt::format("{} {} (N = {})", c.solver_b, plus_minus(c.measured_b, c.stderr_b), c.N_b) << " | "
      << plus_minus(d.measured, d.stderr_) << " | " << num(d.predicted) << " | " << num(d.z()) << " |\n";
  }
}

void html_comparisons(std::ostringstream& h, const SuiteResult& s) {
  if (s.comparisons.empty()) return;
  h << "<h2>Theory, DSMC and EDMD side by side</h2>\n<p>The same observable from two solvers at the same d, n, r "
       "and thermostat. Theory is the first-Sonine prediction at each run's N; the difference's prediction carries "
       "only the finite-N terms, so its z is what velocity correlations and clustering (absent from DSMC) do. "
       "Reported as measured deviations.</p>\n";
  h << "<table><tr><th>observable</th><th>variant</th><th>theory (a)</th><th>a</th><th>theory (b)</th><th>b</th>"
       "<th>a − b</th><th>predicted a − b</th><th>z</th></tr>\n";
  for (const auto& c : s.comparisons) {
    const auto& d = s.checks[c.check];
    h << "<tr class=\"deviation\"><td><code>" << html_escape(c.check_id) << "</code></td><td>" << html_escape(c.label)
      << "</td><td>" << html_escape(num(c.predicted_a)) << "</td><td>"
      << html_escape(fmt::format("{} {} (N = {})", c.solver_a, plus_minus(c.measured_a, c.stderr_a), c.N_a))
      << "</td><td>" << html_escape(num(c.predicted_b)) << "</td><td>"
      << html_escape(fmt::format("{} {} (N = {})", c.solver_b, plus_minus(c.measured_b, c.stderr_b), c.N_b))
      << "</td><td>" << html_escape(plus_minus(d.measured, d.stderr_)) << "</td><td>" << html_escape(num(d.predicted))
      << "</td><td>" << html_escape(num(d.z())) << "</td></tr>\n";
  }
  h << "</table>\n";
}

std::string markdown(const SuiteResult& s, const ReportOptions& o, const ReportFiles& files) {
  std::ostringstream m;
  const auto counts = s.counts();
  m << "# haff validation report: " << to_string(s.tier) << " tier\n\n";
  if (s.synthetic)
    m << "> **SYNTHETIC DATA:** " << s.simulator_description
      << ". The numbers below test the harness, not the physics.\n\n";
  m << "- haff " << haff::version << ", commit `" << haff::git_commit << "`, " << md::io::utc_now() << "\n";
  m << "- simulator: " << s.simulator << " — " << s.simulator_description << "\n";
  m << "- command: `" << o.command_line << "`\n";
  m << fmt::format("- {} pass, {} fail, {} deviation, {} skipped; wall time {:.1f} s\n\n", counts.at(Status::pass),
                   counts.at(Status::fail), counts.at(Status::deviation), counts.at(Status::skipped), s.wall_s);
  m << statistics_text(s) << "\n\n";
  m << "Statuses: ";
  for (auto st : {Status::pass, Status::fail, Status::deviation, Status::skipped})
    m << "**" << to_string(st) << "** " << status_meaning(st) << "; ";
  m << "\n\n";
  if (!files.plot_error.empty()) m << "> Figures were not drawn: " << files.plot_error << "\n\n";
  m << "## Summary\n\n";
  md_checks_table(m, s.checks, evaluated_checks(s));
  if (counts.at(Status::skipped)) {
    m << "\n**Skipped** (not in this build):\n\n";
    for (const auto& v : s.variants)
      if (v.state == VariantState::skipped)
        m << "- `" << v.variant << "` (" << v.checks.size() << " checks): " << v.note << "\n";
  }
  if (!o.regression.empty()) {
    m << "\n## Regression against " << o.regression_reference << "\n\n";
    std::vector<std::size_t> idx(o.regression.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    md_checks_table(m, o.regression, idx);
  }
  md_comparisons(m, s);
  for (const auto& f : s.summary_figures)
    m << "\n![" << f.title << "](figures/" << f.id << ".png)\n\n*" << f.caption << "*\n";
  m << "\n## Scenarios\n";
  for (const auto* vp : report_order(s)) {
    const auto& v = *vp;
    m << "\n### " << v.variant << "\n\n**" << v.title << "** (" << to_string(v.state) << ")\n\n"
      << v.rationale << "\n\n";
    if (!v.note.empty()) m << "> " << v.note << "\n\n";
    if (v.N > 0)
      m << fmt::format(
          "d = {}, N = {}, n = {:.6g}, r = {}, {} realisations, tau_max = {}, about {:.3g} collisions{}\n\n", v.d, v.N,
          v.n, v.r, v.realisations, v.tau_max, v.estimated_collisions,
          v.state == VariantState::ran ? fmt::format(", {:.1f} s", v.wall_s) : "");
    for (const auto& n : v.notes) m << "- " << n << "\n";
    if (!v.notes.empty()) m << "\n";
    for (auto i : v.checks) {
      const auto& c = s.checks[i];
      m << "- `" << c.name << "` **" << to_string(c.status()) << "**: " << c.observable;
      if (!c.skipped) {
        m << " = " << plus_minus(c.measured, c.stderr_) << ", predicted " << num(c.predicted);
        if (c.expect_agreement) m << ", tolerance " << num(c.tolerance()) << " (k = " << num(c.k_sigma) << ")";
        m << ", z = " << num(c.z()) << ".";
        if (!c.estimator.empty()) m << " Estimator: " << c.estimator << ".";
        if (!c.prediction.empty()) m << " Prediction: " << c.prediction << ".";
        m << " Model tolerance: " << model_text(c) << ".";
      }
      if (!c.note.empty() && !c.skipped) m << " " << c.note;
      m << "\n";
    }
    for (const auto& f : v.figures)
      m << "\n![" << f.title << "](figures/" << f.id << ".png)\n\n*" << f.caption << "*\n";
    if (!v.config_toml.empty())
      m << "\n<details><summary>configuration</summary>\n\n```toml\n" << v.config_toml << "```\n</details>\n";
  }
  return m.str();
}

// ----- HTML -----

void html_checks_table(std::ostringstream& h, const std::vector<Check>& checks, const std::vector<std::size_t>& which) {
  h << "<table><tr><th>check</th><th>observable</th><th>measured ± stderr</th><th>predicted</th><th>tolerance</th>"
       "<th>z</th><th>status</th></tr>\n";
  for (auto i : which) {
    const auto& c = checks[i];
    const bool evaluated = !c.skipped;
    const double tol = evaluated && c.expect_agreement ? c.tolerance() : NAN;
    h << "<tr class=\"" << to_string(c.status()) << "\"><td><code>" << html_escape(c.name) << "</code></td><td>"
      << html_escape(c.observable) << "</td><td>" << html_escape(evaluated ? plus_minus(c.measured, c.stderr_) : "–")
      << "</td><td>" << html_escape(num(c.predicted)) << "</td><td>" << html_escape(num(tol)) << "</td><td>"
      << html_escape(evaluated ? num(c.z()) : "–") << "</td><td class=\"status\">" << to_string(c.status())
      << "</td></tr>\n";
  }
  h << "</table>\n";
}

void html_figure(std::ostringstream& h, const Figure& f, const std::filesystem::path& dir) {
  const auto png = dir / "figures" / (f.id + ".png");
  h << "<figure>";
  if (std::filesystem::exists(png))
    h << "<img alt=\"" << html_escape(f.title) << "\" data-figure=\"" << html_escape(f.id)
      << "\" src=\"data:image/png;base64," << base64(read_bytes(png)) << "\">";
  else
    h << "<p class=\"missing\">figure " << html_escape(f.id) << " was not drawn</p>";
  h << "<figcaption>" << html_escape(f.title) << ". " << html_escape(f.caption) << "</figcaption></figure>\n";
}

std::string html(const SuiteResult& s, const ReportOptions& o, const ReportFiles& files) {
  std::ostringstream h;
  const auto counts = s.counts();
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>haff validation: "
    << to_string(s.tier)
    << " tier</title>\n<style>\n"
       "body{font-family:sans-serif;max-width:1100px;margin:1em auto;padding:0 1em;color:#222}\n"
       "table{border-collapse:collapse;font-size:90%;margin:1em 0}td,th{border:1px solid #ccc;padding:2px "
       "6px;text-align:left}\n"
       "tr.pass td.status{background:#cfc}tr.fail td.status{background:#f99;font-weight:bold}"
       "tr.deviation td.status{background:#ffd27f}tr.skipped td.status{background:#ddd}\n"
       ".synthetic{background:#fdd;border:2px solid #c00;padding:.5em 1em}figure{margin:1em 0}"
       "img{max-width:100%}figcaption{font-size:90%;color:#555}\n"
       "pre{background:#f6f6f6;padding:.5em;overflow:auto;font-size:85%}.note{color:#555}\n"
       "</style></head><body>\n";
  h << "<h1>haff validation report: " << to_string(s.tier) << " tier</h1>\n";
  if (s.synthetic)
    h << "<p class=\"synthetic\"><b>SYNTHETIC DATA:</b> " << html_escape(s.simulator_description)
      << ". The numbers below test the harness, not the physics.</p>\n";
  h << "<ul><li>haff " << haff::version << ", commit <code>" << haff::git_commit << "</code>, " << md::io::utc_now()
    << "</li><li>simulator: " << html_escape(s.simulator) << " — " << html_escape(s.simulator_description)
    << "</li><li>command: <code>" << html_escape(o.command_line) << "</code></li><li>"
    << fmt::format("{} pass, {} fail, {} deviation, {} skipped; wall time {:.1f} s", counts.at(Status::pass),
                   counts.at(Status::fail), counts.at(Status::deviation), counts.at(Status::skipped), s.wall_s)
    << "</li></ul>\n<p>" << html_escape(statistics_text(s)) << "</p>\n<p>";
  for (auto st : {Status::pass, Status::fail, Status::deviation, Status::skipped})
    h << "<b>" << to_string(st) << "</b>: " << status_meaning(st) << ". ";
  h << "</p>\n";
  if (!files.plot_error.empty())
    h << "<p class=\"missing\">Figures were not drawn: " << html_escape(files.plot_error) << "</p>\n";
  h << "<h2>Summary</h2>\n";
  html_checks_table(h, s.checks, evaluated_checks(s));
  if (counts.at(Status::skipped)) {
    h << "<p><b>Skipped</b> (not in this build):</p><ul class=\"note\">";
    for (const auto& v : s.variants)
      if (v.state == VariantState::skipped)
        h << "<li><code>" << html_escape(v.variant) << "</code> (" << v.checks.size()
          << " checks): " << html_escape(v.note) << "</li>";
    h << "</ul>\n";
  }
  if (!o.regression.empty()) {
    h << "<h2>Regression against " << html_escape(o.regression_reference) << "</h2>\n";
    std::vector<std::size_t> idx(o.regression.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    html_checks_table(h, o.regression, idx);
  }
  html_comparisons(h, s);
  for (const auto& f : s.summary_figures) html_figure(h, f, o.directory);
  h << "<h2>Scenarios</h2>\n";
  for (const auto* vp : report_order(s)) {
    const auto& v = *vp;
    h << "<h3 id=\"" << html_escape(safe_name(v.variant)) << "\">" << html_escape(v.variant) << "</h3>\n<p><b>"
      << html_escape(v.title) << "</b> (" << to_string(v.state) << ")</p>\n<p>" << html_escape(v.rationale) << "</p>\n";
    if (!v.note.empty()) h << "<p class=\"note\">" << html_escape(v.note) << "</p>\n";
    if (v.N > 0)
      h << "<p>"
        << html_escape(
               fmt::format("d = {}, N = {}, n = {:.6g}, r = {}, {} realisations, tau_max = {}, about {:.3g} collisions",
                           v.d, v.N, v.n, v.r, v.realisations, v.tau_max, v.estimated_collisions))
        << "</p>\n";
    if (!v.notes.empty()) {
      h << "<ul class=\"note\">";
      for (const auto& n : v.notes) h << "<li>" << html_escape(n) << "</li>";
      h << "</ul>\n";
    }
    h << "<ul>";
    for (auto i : v.checks) {
      const auto& c = s.checks[i];
      h << "<li><code>" << html_escape(c.name) << "</code> <b>" << to_string(c.status())
        << "</b>: " << html_escape(c.observable);
      if (!c.skipped) {
        h << " = " << html_escape(plus_minus(c.measured, c.stderr_)) << ", predicted " << html_escape(num(c.predicted));
        if (c.expect_agreement)
          h << ", tolerance " << html_escape(num(c.tolerance())) << " (k = " << html_escape(num(c.k_sigma)) << ")";
        h << ", z = " << html_escape(num(c.z())) << ". <span class=\"note\">Estimator: " << html_escape(c.estimator)
          << ". Prediction: " << html_escape(c.prediction) << ". Model tolerance: " << html_escape(model_text(c))
          << ".</span>";
      }
      if (!c.note.empty() && !c.skipped) h << " <span class=\"note\">" << html_escape(c.note) << "</span>";
      h << "</li>\n";
    }
    h << "</ul>\n";
    for (const auto& f : v.figures) html_figure(h, f, o.directory);
    if (!v.config_toml.empty())
      h << "<details><summary>configuration</summary><pre>" << html_escape(v.config_toml) << "</pre></details>\n";
  }
  // Records, for a headless browser's --dump-dom, how many embedded figures decoded.
  h << "<script>\nwindow.addEventListener('load', function () {\n  var images = document.images, decoded = 0;\n"
       "  for (var i = 0; i < images.length; ++i) if (images[i].complete && images[i].naturalWidth > 0) ++decoded;\n"
       "  document.body.setAttribute('data-images-total', String(images.length));\n"
       "  document.body.setAttribute('data-images-decoded', String(decoded));\n});\n</script>\n";
  h << "</body></html>\n";
  return h.str();
}

// summary.json's lists: `checks` holds the evaluated checks (status pass, fail or deviation)
// with exactly the eight summary keys, `details` the rest of each, in the same order, and
// `skipped` the checks this build could not run, with the reason.
struct CheckLists {
  nlohmann::json checks = nlohmann::json::array();
  nlohmann::json details = nlohmann::json::array();
  nlohmann::json skipped = nlohmann::json::array();
};
CheckLists check_lists(const std::vector<Check>& checks) {
  CheckLists l;
  for (const auto& c : checks) {
    if (c.status() == Status::skipped) {
      l.skipped.push_back({{"name", c.name}, {"scenario", c.scenario}, {"observable", c.observable}, {"note", c.note}});
      continue;
    }
    l.checks.push_back(summary_entry(c));
    l.details.push_back(details_entry(c));
  }
  return l;
}

}  // namespace

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += table[(v >> 6) & 63];
    out += table[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += table[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

nlohmann::json summary_json(const SuiteResult& s, const ReportOptions& o) {
  nlohmann::json scenarios = nlohmann::json::array();
  for (const auto& v : s.variants) {
    nlohmann::json figures = nlohmann::json::array();
    for (const auto& f : v.figures) figures.push_back(f.id);
    scenarios.push_back({{"name", v.variant},
                         {"scenario", v.scenario},
                         {"label", v.label},
                         {"title", v.title},
                         {"requires", v.requires_},
                         {"state", to_string(v.state)},
                         {"note", v.note},
                         {"notes", v.notes},
                         {"d", v.d},
                         {"N", v.N},
                         {"n", number(v.n)},
                         {"r", number(v.r)},
                         {"realisations", v.realisations},
                         {"tau_max", number(v.tau_max)},
                         {"estimated_collisions", number(v.estimated_collisions)},
                         {"wall_s", v.wall_s},
                         {"figures", figures}});
  }
  const auto counts = s.counts();
  bool regression_failed = false;
  for (const auto& c : o.regression) regression_failed = regression_failed || c.status() == Status::fail;
  nlohmann::json j{{"format", "haff validation summary"},
                   {"format_version", 1},
                   {"haff_version", haff::version},
                   {"git_commit", haff::git_commit},
                   {"created", md::io::utc_now()},
                   {"command", o.command_line},
                   {"tier", to_string(s.tier)},
                   {"simulator", s.simulator},
                   {"simulator_description", s.simulator_description},
                   {"synthetic", s.synthetic},
                   {"suite_false_alarm", s.tolerances.suite_false_alarm},
                   {"statistical_checks", s.tolerances.statistical_checks},
                   {"per_check_false_alarm", s.tolerances.per_check_false_alarm},
                   {"counts",
                    {{"pass", counts.at(Status::pass)},
                     {"fail", counts.at(Status::fail)},
                     {"deviation", counts.at(Status::deviation)},
                     {"skipped", counts.at(Status::skipped)}}},
                   {"failed", s.failed() || regression_failed},
                   {"wall_s", s.wall_s},
                   {"statuses",
                    {{"pass", status_meaning(Status::pass)},
                     {"fail", status_meaning(Status::fail)},
                     {"deviation", status_meaning(Status::deviation)},
                     {"skipped", status_meaning(Status::skipped)}}},
                   {"scenarios", scenarios}};
  auto lists = check_lists(s.checks);
  j["checks"] = std::move(lists.checks);
  j["details"] = std::move(lists.details);
  j["skipped"] = std::move(lists.skipped);
  if (!o.regression.empty()) {
    auto r = check_lists(o.regression);
    j["regression_reference"] = o.regression_reference;
    j["regression"] = std::move(r.checks);
    j["regression_details"] = std::move(r.details);
    j["regression_skipped"] = std::move(r.skipped);
  }
  return j;
}

ReportFiles write_report(const SuiteResult& s, const ReportOptions& o) {
  namespace fs = std::filesystem;
  ReportFiles files;
  fs::create_directories(o.directory);
  fs::create_directories(o.directory / "figures");
  // Figures: the data first, then the plotting script.
  nlohmann::json figures = nlohmann::json::array();
  for (const auto& f : s.summary_figures) figures.push_back(to_json(f));
  for (const auto& v : s.variants)
    for (const auto& f : v.figures) figures.push_back(to_json(f));
  files.plot_data = o.directory / "plot_data.json";
  write_text(files.plot_data, nlohmann::json{{"synthetic", s.synthetic}, {"figures", figures}}.dump() + "\n");
  // Remove figures of an earlier report in the same directory, so that none is shown by mistake.
  for (const auto& e : fs::directory_iterator(o.directory / "figures"))
    if (e.path().extension() == ".png" || e.path().extension() == ".pdf") fs::remove(e.path());
  if (!o.plots) {
    files.plot_error = "plots disabled (--no-plots)";
  } else if (figures.empty()) {
    // nothing to draw
  } else if (!fs::exists(o.python)) {
    files.plot_error = o.python + " not found (Debian's python3 with matplotlib draws the figures)";
  } else if (!fs::exists(o.plot_script)) {
    files.plot_error = "plotting script " + o.plot_script.string() + " not found";
  } else {
    const auto log = o.directory / "plot.log";
    const std::string cmd = shell_quote(o.python) + " " + shell_quote(o.plot_script.string()) + " " +
                            shell_quote(files.plot_data.string()) + " " +
                            shell_quote((o.directory / "figures").string()) + " " + shell_quote(o.figure_formats) +
                            " > " + shell_quote(log.string()) + " 2>&1";
    const int rc = std::system(cmd.c_str());
    if (rc != 0)
      files.plot_error = fmt::format("the plotting script failed (exit status {}); see {}", rc, log.string());
  }
  for (const auto& e : fs::directory_iterator(o.directory / "figures"))
    if (e.path().extension() == ".png") files.figures.push_back(e.path());
  files.summary = o.directory / "summary.json";
  write_text(files.summary, summary_json(s, o).dump(2) + "\n");
  files.markdown = o.directory / "report.md";
  write_text(files.markdown, markdown(s, o, files));
  files.html = o.directory / "report.html";
  write_text(files.html, html(s, o, files));
  return files;
}

}  // namespace haff::validation
