// Summary table and failed-case JSON of the stability matrix (declared in stability_run.hpp).
#include <nlohmann/json.hpp>

#include <cstdio>
#include <map>

#include "core/study/stability_run.hpp"

namespace sphcut::study {
namespace {

std::string cfl_band(double cfl) { return cfl < 0.3 ? "cfl<0.3" : cfl < 0.45 ? "cfl 0.3-0.45" : "cfl>=0.45"; }
std::string speed_band(double v) { return v < 5 ? "v<5" : v < 30 ? "v 5-30" : "v>=30"; }

}  // namespace

std::string stability_summary_text(const std::vector<StabilityOutcome>& outcomes) {
  const StabilitySummary s = summarize(outcomes);
  std::string out;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "cases %d: finished %d, non-finite %d, blown-up %d; energy imbalance of finished cases: median "
                "%.2f %%, max %.2f %%, %d over 2 %%; total wall %.1f s\n",
                s.cases, s.finished, s.non_finite, s.blown_up, 100 * s.median_energy_imbalance,
                100 * s.max_energy_imbalance, s.imbalance_over_2pct, s.wall_s);
  out += buf;
  std::snprintf(buf, sizeof buf, "finished with tool travel >= 1 dx: %d, energy imbalance median %.2f %%, max %.2f %%\n",
                s.engaged, 100 * s.median_engaged_imbalance, 100 * s.max_engaged_imbalance);
  out += buf;
  // Failure rate per value of each axis: where the trouble lives.
  std::map<std::string, std::pair<int, int>> buckets;  // key -> (cases, failures)
  for (const auto& o : outcomes) {
    const bool fail = o.verdict != Verdict::kFinished;
    const std::string keys[] = {"material " + o.spec.material_name, "contact " + o.spec.contact,
                                std::string("correction ") + (o.spec.solver.renormalise ? "on" : "off"),
                                cfl_band(o.spec.solver.cfl), speed_band(o.spec.speed_m_per_s),
                                "ppf " + std::to_string(int(o.spec.particles_per_feed))};
    for (const auto& k : keys) {
      ++buckets[k].first;
      buckets[k].second += fail;
    }
  }
  std::snprintf(buf, sizeof buf, "%-24s %6s %8s\n", "axis value", "cases", "failed");
  out += buf;
  for (const auto& [k, v] : buckets) {
    std::snprintf(buf, sizeof buf, "%-24s %6d %8d\n", k.c_str(), v.first, v.second);
    out += buf;
  }
  return out;
}

std::string failed_cases_json(const std::vector<StabilityOutcome>& outcomes) {
  nlohmann::json arr = nlohmann::json::array();
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const auto& o = outcomes[i];
    if (o.verdict == Verdict::kFinished) continue;
    arr.push_back({{"case", i},
                   {"verdict", to_string(o.verdict)},
                   {"reasons", o.reasons},
                   {"steps", o.steps},
                   {"particles", o.particles},
                   {"travel_dx", o.travel_dx},
                   {"energy_imbalance", o.energy_imbalance},
                   {"max_speed_over_tool_speed", o.max_speed_ratio},
                   {"density_ratio_range", {o.min_density_ratio, o.max_density_ratio}},
                   {"max_penetration_dx", o.max_penetration_dx},
                   {"spec", nlohmann::json::parse(sph::canonical_json(o.spec))}});
  }
  return arr.dump(2);
}

}  // namespace sphcut::study
