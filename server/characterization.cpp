#include "server/characterization.hpp"

#include <google/protobuf/util/json_util.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>

#include "core/common/error.hpp"
#include "core/common/version.hpp"
#include "server/material_convert.hpp"

#include "core/coeff/missing_chip_thickness.hpp"
#include "core/coeff/orthogonal_fit.hpp"
#include "core/sph/cutting/realisation.hpp"
#include "core/study/ensemble_stat.hpp"

namespace sphcut::server {
namespace {

nlohmann::json to_json(const google::protobuf::Message& m) {
  google::protobuf::util::JsonPrintOptions opts;
  opts.always_print_primitive_fields = true;
  opts.preserve_proto_field_names = true;
  std::string text;
  (void)google::protobuf::util::MessageToJsonString(m, &text, opts);
  return nlohmann::json::parse(text);
}

// The material law itself, not just its name: a changed library entry must miss the cache.
nlohmann::json material_json(const v1::CharacterizeSpec& spec) {
  if (spec.material_name().empty()) return to_json(spec.custom_material());
  try {
    return to_json(to_proto_material(sph::find_material(spec.material_name())));
  } catch (const NotFound&) {  // user data (Fit) may name a material outside the library
    return nlohmann::json{{"name", spec.material_name()}};
  }
}

}  // namespace

std::string fnv1a64_hex(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;  // FNV offset basis
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;  // FNV prime
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

double characterization_speed_m_per_s(const v1::CharacterizeSpec& spec) {
  return spec.speed_m_per_s() != 0.0 ? spec.speed_m_per_s() : 10.0;
}

std::string canonical_characterization_json(const v1::CharacterizeSpec& spec, const std::string& runner,
                                            const std::vector<std::string>& runner_detail) {
  std::vector<double> feeds(spec.feeds_um().begin(), spec.feeds_um().end());
  std::sort(feeds.begin(), feeds.end());
  nlohmann::json j;  // nlohmann objects keep keys sorted: the dump is canonical
  j["material"] = material_json(spec);
  j["edge"] = to_json(spec.edge());
  j["feeds_um"] = feeds;
  j["speed_m_per_s"] = characterization_speed_m_per_s(spec);
  j["realisations"] = characterization_realisations(spec);
  // The solver settings enter through the runs' canonical texts, resolved to the values the runs
  // use: an option left unset and the same option sent at its default share one key, and
  // solver.threads (a resource) is in none of them.
  j["solver_version"] = kSolverVersion;
  j["runner"] = runner;
  j["runs"] = runner_detail;
  return j.dump();
}

std::string characterization_hash(const v1::CharacterizeSpec& spec, const OrthogonalRunner& runner) {
  std::vector<double> feeds(spec.feeds_um().begin(), spec.feeds_um().end());
  std::sort(feeds.begin(), feeds.end());
  std::vector<std::string> runs;
  const int n = characterization_realisations(spec);
  for (double feed : feeds)
    for (int r = 0; r < n; ++r) runs.push_back(runner.canonical_json(feed_run_spec(spec, feed, r)));
  return fnv1a64_hex(canonical_characterization_json(spec, runner.name(), runs));
}

std::string data_hash(const v1::CharacterizeSpec& spec, const std::string& label) {
  return fnv1a64_hex(canonical_characterization_json(spec, label));
}

int characterization_realisations(const v1::CharacterizeSpec& spec) {
  return spec.realisations() > 0 ? spec.realisations() : 1;
}

v1::OrthogonalSpec feed_run_spec(const v1::CharacterizeSpec& spec, double feed_um, int realisation) {
  v1::OrthogonalSpec run;
  run.set_material_name(spec.material_name());
  if (spec.material_name().empty()) *run.mutable_custom_material() = spec.custom_material();
  *run.mutable_edge() = spec.edge();
  run.set_feed_um(feed_um);
  run.set_speed_m_per_s(characterization_speed_m_per_s(spec));
  *run.mutable_solver() = spec.solver();
  run.mutable_solver()->set_realisation_seed(spec.solver().realisation_seed() + realisation);
  return run;
}

void validate_characterization(const v1::CharacterizeSpec& spec, const OrthogonalRunner& runner) {
  const std::set<double> distinct(spec.feeds_um().begin(), spec.feeds_um().end());
  if (distinct.size() < 2)
    throw InvalidArgument("feeds_um", "needs at least 2 distinct feeds (um) to fit a line");
  if (spec.realisations() < 0 || spec.realisations() > 1000)
    throw InvalidArgument("realisations", "must be in [0, 1000] (0 = 1), got " + std::to_string(spec.realisations()));
  sph::require_ensemble_seeds("solver.realisation_seed", spec.solver().realisation_seed(),
                              characterization_realisations(spec));
  for (double feed : spec.feeds_um()) runner.validate(feed_run_spec(spec, feed));
}

v1::CoefficientSet fit_coefficients(const std::vector<v1::OrthogonalResult>& runs, double rake_deg) {
  // A coarse run may measure no chip (hc = 0): its row takes the mean chip ratio of the others, so
  // its forces still enter the force lines; the set's fit_note says so.
  std::vector<coeff::OrthogonalSample> samples;
  for (const auto& r : runs)  // width 1 mm
    samples.push_back({r.feed_um() * 1e-3, r.fc_n_per_mm(), r.ft_n_per_mm(), r.chip_thickness_um() * 1e-3});
  const std::string note = coeff::fill_missing_chip_thickness(samples);
  const coeff::OrthogonalFit fit = coeff::fit_orthogonal(samples, 1.0, rake_deg);
  v1::CoefficientSet set;
  set.set_fit_note(note);
  set.set_kte_n_per_mm(fit.kte_n_per_mm);
  set.set_kre_n_per_mm(fit.kre_n_per_mm);
  set.set_ktc_n_per_mm2(fit.ktc_n_per_mm2);
  set.set_kfc_n_per_mm2(fit.kfc_n_per_mm2);
  set.set_kte_stderr(fit.kte_stderr);  // NaN with only two feeds: no degrees of freedom left
  set.set_kre_stderr(fit.kre_stderr);
  set.set_ktc_stderr(fit.ktc_stderr);
  set.set_kfc_stderr(fit.kfc_stderr);
  set.set_r2_cutting(fit.r2_cutting);
  set.set_r2_thrust(fit.r2_thrust);
  set.set_shear_angle_deg(fit.shear_angle_deg);
  set.set_shear_stress_mpa(fit.shear_stress_mpa);
  set.set_friction_angle_deg(fit.friction_angle_deg);
  set.set_rake_deg(rake_deg);
  for (const auto& r : runs) *set.add_samples() = r;
  // One realisation per feed: no ensemble spread to report.
  const double nan = std::nan("");
  v1::EnsembleError* e = set.mutable_ensemble_error();
  e->set_realisations(1);
  for (auto setter : {&v1::EnsembleError::set_shear_angle_deg, &v1::EnsembleError::set_shear_stress_mpa,
                      &v1::EnsembleError::set_friction_angle_deg, &v1::EnsembleError::set_ktc_n_per_mm2,
                      &v1::EnsembleError::set_kfc_n_per_mm2, &v1::EnsembleError::set_kte_n_per_mm,
                      &v1::EnsembleError::set_kre_n_per_mm})
    (e->*setter)(nan);
  return set;
}

v1::CoefficientSet fit_ensemble(const std::vector<v1::OrthogonalResult>& runs, int n, double rake_deg) {
  if (n < 1 || runs.size() % std::size_t(n) != 0)
    throw InvalidArgument("realisations", "the runs are not a whole number of ensembles");
  if (n == 1) return fit_coefficients(runs, rake_deg);
  const std::size_t feeds = runs.size() / std::size_t(n);
  std::vector<v1::OrthogonalResult> means;
  for (std::size_t k = 0; k < feeds; ++k) {
    std::vector<double> fc, ft, hc;
    for (int r = 0; r < n; ++r) {
      const auto& run = runs[k * n + r];
      fc.push_back(run.fc_n_per_mm()), ft.push_back(run.ft_n_per_mm()), hc.push_back(run.chip_thickness_um());
    }
    v1::OrthogonalResult m;
    m.set_feed_um(runs[k * n].feed_um());
    const auto sfc = study::ensemble_stat(fc), sft = study::ensemble_stat(ft), shc = study::ensemble_stat_of_measured(hc);
    m.set_fc_n_per_mm(sfc.mean), m.set_fc_stderr_n_per_mm(sfc.stderr_);
    m.set_ft_n_per_mm(sft.mean), m.set_ft_stderr_n_per_mm(sft.stderr_);
    m.set_chip_thickness_um(shc.mean);
    means.push_back(m);
  }
  v1::CoefficientSet set = fit_coefficients(means, rake_deg);
  std::vector<v1::CoefficientSet> fits;
  for (int r = 0; r < n; ++r) {
    std::vector<v1::OrthogonalResult> one;
    for (std::size_t k = 0; k < feeds; ++k) one.push_back(runs[k * n + r]);
    fits.push_back(fit_coefficients(one, rake_deg));
  }
  auto se = [&](double (v1::CoefficientSet::*get)() const) {
    std::vector<double> v;
    for (const auto& f : fits) v.push_back((f.*get)());
    return study::ensemble_stat(v).stderr_;
  };
  v1::EnsembleError* e = set.mutable_ensemble_error();
  e->set_realisations(n);
  e->set_shear_angle_deg(se(&v1::CoefficientSet::shear_angle_deg));
  e->set_shear_stress_mpa(se(&v1::CoefficientSet::shear_stress_mpa));
  e->set_friction_angle_deg(se(&v1::CoefficientSet::friction_angle_deg));
  e->set_ktc_n_per_mm2(se(&v1::CoefficientSet::ktc_n_per_mm2));
  e->set_kfc_n_per_mm2(se(&v1::CoefficientSet::kfc_n_per_mm2));
  e->set_kte_n_per_mm(se(&v1::CoefficientSet::kte_n_per_mm));
  e->set_kre_n_per_mm(se(&v1::CoefficientSet::kre_n_per_mm));
  set.clear_samples();
  for (const auto& r : runs) *set.add_samples() = r;
  for (int r = 0; r < n; ++r)
    if (!fits[r].fit_note().empty())
      set.set_fit_note(set.fit_note() + "realisation " + std::to_string(r) + ": " + fits[r].fit_note());
  return set;
}

}  // namespace sphcut::server
