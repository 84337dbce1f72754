#include "server/characterization.hpp"

#include <google/protobuf/util/json_util.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>

#include "core/coeff/orthogonal_fit.hpp"
#include "core/common/error.hpp"
#include "core/common/version.hpp"
#include "core/sph/cutting/realisation.hpp"
#include "core/study/characterisation.hpp"
#include "core/study/ensemble_fit.hpp"
#include "server/material_convert.hpp"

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
    // Without the Hugoniot constants: the runs' canonical texts carry them, and a library entry's
    // key stays what it was before the API carried them (session 20).
    v1::MaterialLaw law = to_proto_material(sph::find_material(spec.material_name()));
    law.clear_mie_gruneisen();
    return to_json(law);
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
  // Unset: the characterisation's default ensemble, as `sphcut characterize` sends it (one run per
  // feed is one chaotic sample and gives no error estimate).
  return spec.realisations() > 0 ? spec.realisations() : study::kCharacterisationRealisations;
}

v1::OrthogonalSpec feed_run_spec(const v1::CharacterizeSpec& spec, double feed_um, int realisation) {
  v1::OrthogonalSpec run;
  run.set_material_name(spec.material_name());
  if (spec.material_name().empty()) *run.mutable_custom_material() = spec.custom_material();
  *run.mutable_edge() = spec.edge();
  run.set_feed_um(feed_um);
  run.set_speed_m_per_s(characterization_speed_m_per_s(spec));
  *run.mutable_solver() = spec.solver();
  if (spec.solver().particles_per_feed() == 0)  // a characterisation's own default resolution
    run.mutable_solver()->set_particles_per_feed(study::kCharacterisationParticlesPerFeed);
  run.mutable_solver()->set_realisation_seed(spec.solver().realisation_seed() + realisation);
  return run;
}

void validate_characterization(const v1::CharacterizeSpec& spec, const OrthogonalRunner& runner) {
  std::set<double> distinct;
  for (double feed : spec.feeds_um())  // twice would run, and weigh in the fit, that feed twice
    if (!distinct.insert(feed).second)
      throw InvalidArgument("feeds_um", "lists " + format_number(feed) + " um twice: give each feed once");
  if (distinct.size() < 2)
    throw InvalidArgument("feeds_um", "needs at least 2 distinct feeds (um) to fit a line");
  if (spec.realisations() < 0 || spec.realisations() > 1000)
    throw InvalidArgument(
        "realisations", "must be in [0, 1000] (0 = " + std::to_string(study::kCharacterisationRealisations) +
                            "), got " + std::to_string(spec.realisations()));
  // One request must not queue days of runs (or gigabytes of run keys) on a shared server.
  if (spec.feeds_um_size() > kMaxCharacterizationFeeds)
    throw InvalidArgument("feeds_um", "at most " + std::to_string(kMaxCharacterizationFeeds) + " feeds, got " +
                                          std::to_string(spec.feeds_um_size()));
  const long runs = long(spec.feeds_um_size()) * characterization_realisations(spec);
  if (runs > kMaxCharacterizationRuns)
    throw InvalidArgument(characterization_realisations(spec) > 1 ? "realisations" : "feeds_um", "feeds x realisations must be at most " +
                                              std::to_string(kMaxCharacterizationRuns) + " runs, got " +
                                              std::to_string(spec.feeds_um_size()) + " x " +
                                              std::to_string(characterization_realisations(spec)));
  sph::require_ensemble_seeds("solver.realisation_seed", spec.solver().realisation_seed(),
                              characterization_realisations(spec));
  for (double feed : spec.feeds_um()) runner.validate(feed_run_spec(spec, feed));
}

v1::CoefficientSet fit_ensemble(const std::vector<v1::OrthogonalResult>& runs, int n, double rake_deg) {
  // The fit itself is the core's (study::fit_ensemble): this only maps it onto the proto.
  std::vector<study::RunForces> forces;
  for (const auto& r : runs) forces.push_back({r.feed_um(), r.fc_n_per_mm(), r.ft_n_per_mm(), r.chip_thickness_um()});
  const study::EnsembleFit e = study::fit_ensemble(forces, n, rake_deg);
  const coeff::OrthogonalFit& fit = e.fit;
  v1::CoefficientSet set;
  set.set_fit_note(e.fit_note);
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
  // Standard errors over the N per-realisation fits (NaN for one realisation: no spread).
  v1::EnsembleError* err = set.mutable_ensemble_error();
  err->set_realisations(n);
  err->set_shear_angle_deg(e.error.shear_angle_deg.stderr_);
  err->set_shear_stress_mpa(e.error.shear_stress_mpa.stderr_);
  err->set_friction_angle_deg(e.error.friction_angle_deg.stderr_);
  err->set_ktc_n_per_mm2(e.error.ktc_n_per_mm2.stderr_);
  err->set_kfc_n_per_mm2(e.error.kfc_n_per_mm2.stderr_);
  err->set_kte_n_per_mm(e.error.kte_n_per_mm.stderr_);
  err->set_kre_n_per_mm(e.error.kre_n_per_mm.stderr_);
  return set;
}

}  // namespace sphcut::server
