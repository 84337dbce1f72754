#include <nlohmann/json.hpp>

#include <chrono>
#include <thread>

#include "core/common/error.hpp"
#include "server/cutting_convert.hpp"
#include "server/orthogonal_runner.hpp"

namespace sphcut::server {
namespace {

class SyntheticRunner final : public OrthogonalRunner {
 public:
  explicit SyntheticRunner(int run_ms) : run_ms_(run_ms) {}
  std::string name() const override { return "synthetic"; }

  // Accepts exactly what the SPH runner accepts, so tests of validation need no SPH run.
  void validate(const v1::OrthogonalSpec& spec) const override { validate_spec(spec); }

  // The SPH runner's key (resolved settings), so cache behaviour is testable without SPH.
  std::string canonical_json(const v1::OrthogonalSpec& spec) const override {
    return sph::canonical_json(to_core_spec(spec));
  }

  v1::OrthogonalResult run(const v1::OrthogonalSpec& spec, const RunContext& ctx) const override {
    const int slices = std::max(1, run_ms_ / 10);
    for (int i = 0; i < slices; ++i) {
      if (ctx.cancel && ctx.cancel->load()) throw Cancelled("job cancelled");
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      ctx.on_progress(double(i + 1) / slices, "synthetic step");
    }
    const double h_mm = spec.feed_um() * 1e-3;
    v1::OrthogonalResult r;
    r.set_feed_um(spec.feed_um());
    r.set_fc_n_per_mm(15.0 + 1744.0 * h_mm);
    r.set_ft_n_per_mm(29.0 + 1398.0 * h_mm);
    r.set_chip_ratio(0.667);
    r.set_chip_thickness_um(spec.feed_um() / 0.667);
    r.set_chip_type("continuous");
    r.set_wall_s(run_ms_ * 1e-3);
    // What an SPH run would have used (its settings "spec"), so settings round trips are testable.
    r.set_settings_json(nlohmann::json{{"runner", "synthetic"},
                                       {"spec", nlohmann::json::parse(sph::canonical_json(to_core_spec(spec)))}}
                            .dump());
    return r;
  }

 private:
  int run_ms_;
};

}  // namespace

std::unique_ptr<OrthogonalRunner> make_synthetic_runner(int run_ms) {
  return std::make_unique<SyntheticRunner>(run_ms);
}

}  // namespace sphcut::server
