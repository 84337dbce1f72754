// Every option of an in-process run reaches a remote one: the API's SolverSettings (heat, scene
// economy, threads, SPH numerics) round-trip into the run's settings JSON, bad values are
// INVALID_ARGUMENT naming the field, and each option is part of the coefficient cache key and of
// a request id's identity (synthetic runner: the SPH runner's validation and keys, no SPH).
#include <gtest/gtest.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "core/common/error.hpp"
#include "core/sph/cutting/orthogonal_spec.hpp"
#include "server/characterization.hpp"
#include "server/cutting_convert.hpp"
#include "server/material_convert.hpp"
#include "server_process.hpp"

namespace sphcut::testing {
namespace {

// Every setting away from its core default (zeros and false included, which need presence).
v1::SolverSettings all_options_changed() {
  v1::SolverSettings s;
  s.set_velocity_scale_thermal("none");
  s.set_conduction("on");
  s.set_tool_thermal("custom");  // a high-speed steel tool
  s.set_tool_conductivity_w_per_m_k(25);
  s.set_tool_density_kg_m3(8100);
  s.set_tool_cp_j_per_kg_k(420);
  s.set_steady_stop_tol(0.1);
  s.set_active_zone_feeds(5);
  s.set_threads(1);
  s.set_max_steps(5000000);
  s.set_kernel("cubic");
  s.set_h_over_dx(1.5);
  s.set_cfl(0.2);
  s.set_av_alpha(0.5);
  s.set_av_beta(0);
  s.set_av_heating(false);
  s.set_artificial_stress_eps(0);
  s.set_artificial_stress_n(2);
  s.set_artificial_stress_form("closing_pairs");
  s.set_xsph_eps(0);
  s.set_renormalise(false);
  s.set_renormalise_min_det(0.3);
  s.set_renormalise_momentum(false);
  s.set_fused_renormalisation(false);
  s.set_neighbour_skin(0.05);
  s.set_tension_cutoff_mpa(1500);
  s.set_heat_conduction(true);
  s.set_thermal_softening(false);
  s.set_rate_hardening(false);
  s.set_tool_stress_from_material(false);
  s.set_second_order_gradient(true);
  s.set_stress_estimate_from_actual_rate(true);
  s.set_pair_precision("double");
  s.set_tool_shear_from_material(false);
  s.set_realisation_seed(3);
  s.set_workpiece_margin_um(400);
  s.set_workpiece_depth_um(250);
  s.set_tool_backstop_dx(0.25);
  s.set_penetration_stop_dx(0.3);
  s.set_eos("mie_gruneisen");
  // needs the tool's borrowed stress, which tool_stress_from_material above turns off: a run of
  // these settings clears them (without_wall_friction)
  s.set_wall_friction(0.3);
  s.set_wall_friction_faces("all");
  s.set_sticking_wall(true);  // contradicts wall_friction: each is keyed alone below
  return s;
}

// The settings above that one run can take: the wall friction is validated against
// tool_stress_from_material = false (WallFrictionRoundTripsIntoTheRunsSettings runs it).
v1::SolverSettings without_wall_friction(v1::SolverSettings s) {
  s.clear_wall_friction();
  s.clear_wall_friction_faces();
  s.clear_sticking_wall();
  return s;
}

// The core spec orthogonal_spec(feed_um) stands for, built directly in the core.
sph::OrthogonalSpec core_of_orthogonal_spec(double feed_um) {
  sph::OrthogonalSpec s;
  s.material_name = "AA7075-T6";
  s.edge_radius_um = 20;
  s.feed_um = feed_um;
  s.speed_m_per_s = 10;
  return s;
}

class SolverSettingsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    server_ = std::make_unique<ServerProcess>(
        fresh_data_dir(name), std::vector<std::string>{"--runner", "synthetic", "--synthetic-run-ms", "50"});
  }
  grpc::Status create(const v1::OrthogonalSpec& spec, v1::Job* job, const std::string& request_id = "") {
    grpc::ClientContext ctx;
    v1::CreateJobRequest req;
    *req.mutable_job()->mutable_orthogonal() = spec;
    req.set_request_id(request_id);
    return server_->jobs().CreateJob(&ctx, req, job);
  }
  grpc::Status characterize(const v1::CharacterizeSpec& spec, v1::Job* job,
                            const std::string& request_id = "") {
    grpc::ClientContext ctx;
    v1::CharacterizeRequest req;
    *req.mutable_spec() = spec;
    req.set_request_id(request_id);
    return server_->coefficients().Characterize(&ctx, req, job);
  }
  nlohmann::json run_settings(const v1::OrthogonalSpec& spec) {
    v1::Job job;
    const grpc::Status s = create(spec, &job);
    EXPECT_TRUE(s.ok()) << s.error_message();
    const v1::Job done = wait_terminal(server_->jobs(), job.name());
    EXPECT_EQ(done.state(), v1::JOB_STATE_SUCCEEDED) << done.error().message();
    return nlohmann::json::parse(done.orthogonal_result().settings_json());
  }
  std::unique_ptr<ServerProcess> server_;
};

// Wall friction (a presence field: 0 = frictionless is a value) reaches the run's settings; an
// unset one is the default bound, and the sticking wall stays out of them (the cache key of the
// runs made before the bound became the default is unchanged).
TEST_F(SolverSettingsTest, WallFrictionRoundTripsIntoTheRunsSettings) {
  v1::OrthogonalSpec spec = orthogonal_spec(100);
  spec.mutable_solver()->set_wall_friction(0);
  spec.mutable_solver()->set_wall_friction_faces("all");
  const nlohmann::json got = run_settings(spec)["spec"];
  EXPECT_EQ(got["wall_friction"], 0.0);
  EXPECT_EQ(got["wall_friction_faces"], "all");
  const nlohmann::json plain = run_settings(orthogonal_spec(100));
  EXPECT_EQ(plain["spec"]["wall_friction"], sph::kDefaultWallFriction);
  EXPECT_EQ(plain["spec"]["wall_friction_faces"], "flank");
  v1::OrthogonalSpec sticking = orthogonal_spec(100);
  sticking.mutable_solver()->set_sticking_wall(true);
  const nlohmann::json stuck = run_settings(sticking);
  EXPECT_FALSE(stuck["spec"].contains("wall_friction"));
  sticking.mutable_solver()->set_wall_friction(0.5);
  v1::Job job;
  const grpc::Status s = create(sticking, &job);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(s.error_message().rfind("solver.wall_friction: ", 0), 0u) << s.error_message();
}

TEST_F(SolverSettingsTest, EveryOptionRoundTripsIntoTheRunsSettings) {
  v1::OrthogonalSpec spec = orthogonal_spec(100);
  *spec.mutable_solver() = without_wall_friction(all_options_changed());
  const nlohmann::json got = run_settings(spec)["spec"];
  const v1::SolverSettings& p = spec.solver();
  EXPECT_EQ(got["velocity_scale_thermal"], p.velocity_scale_thermal());
  EXPECT_EQ(got["conduction"], p.conduction());
  EXPECT_EQ(got["tool_thermal"], p.tool_thermal());
  EXPECT_EQ(got["tool"]["conductivity_w_per_m_k"], p.tool_conductivity_w_per_m_k());
  EXPECT_EQ(got["tool"]["density_kg_m3"], p.tool_density_kg_m3());
  EXPECT_EQ(got["tool"]["cp_j_per_kg_k"], p.tool_cp_j_per_kg_k());
  EXPECT_EQ(got["steady_stop_tol"], p.steady_stop_tol());
  EXPECT_EQ(got["active_zone_feeds"], p.active_zone_feeds());
  EXPECT_EQ(got["workpiece_margin_um"], p.workpiece_margin_um());
  EXPECT_EQ(got["workpiece_depth_um"], p.workpiece_depth_um());
  EXPECT_EQ(got["tool_backstop_dx"], p.tool_backstop_dx());
  EXPECT_EQ(got["penetration_stop_dx"], p.penetration_stop_dx());
  EXPECT_EQ(got["material"]["eos"], p.eos());  // the resolved law carries the chosen EOS
  const nlohmann::json& solver = got["solver"];
  EXPECT_EQ(solver["kernel"], p.kernel());
  EXPECT_EQ(solver["artificial_stress_form"], p.artificial_stress_form());
  EXPECT_EQ(solver["h_over_dx"], p.h_over_dx());
  EXPECT_EQ(solver["cfl"], p.cfl());
  EXPECT_EQ(solver["av_alpha"], p.av_alpha());
  EXPECT_EQ(solver["av_beta"], p.av_beta());
  EXPECT_EQ(solver["av_heating"], p.av_heating());
  EXPECT_EQ(solver["artificial_stress_eps"], p.artificial_stress_eps());
  EXPECT_EQ(solver["artificial_stress_n"], p.artificial_stress_n());
  EXPECT_EQ(solver["xsph_eps"], p.xsph_eps());
  EXPECT_EQ(solver["renormalise"], p.renormalise());
  EXPECT_EQ(solver["renormalise_min_det"], p.renormalise_min_det());
  EXPECT_EQ(solver["renormalise_momentum"], p.renormalise_momentum());
  EXPECT_EQ(solver["fused_renormalisation"], p.fused_renormalisation());
  EXPECT_EQ(solver["neighbour_skin"], p.neighbour_skin());
  EXPECT_DOUBLE_EQ(solver["tension_cutoff_mpa"].get<double>(), p.tension_cutoff_mpa());
  EXPECT_EQ(solver["heat_conduction"], p.heat_conduction());
  EXPECT_EQ(solver["thermal_softening"], p.thermal_softening());
  EXPECT_EQ(solver["rate_hardening"], p.rate_hardening());
  EXPECT_EQ(solver["tool_stress_from_material"], p.tool_stress_from_material());
  EXPECT_EQ(solver["second_order_gradient"], p.second_order_gradient());
  EXPECT_EQ(solver["stress_estimate_from_actual_rate"], p.stress_estimate_from_actual_rate());
  EXPECT_EQ(solver["pair_precision"], p.pair_precision());
  EXPECT_EQ(solver["tool_shear_from_material"], p.tool_shear_from_material());

  // Unset settings are the core defaults: the run's spec is the core's own canonical text.
  const nlohmann::json plain = run_settings(orthogonal_spec(100))["spec"];
  EXPECT_EQ(plain, nlohmann::json::parse(sph::canonical_json(core_of_orthogonal_spec(100))));
}

TEST_F(SolverSettingsTest, BadValuesAreInvalidArgumentNamingTheField) {
  const std::vector<std::pair<std::string, std::function<void(v1::SolverSettings&)>>> cases = {
      {"solver.cfl", [](auto& s) { s.set_cfl(2); }},
      {"solver.cfl", [](auto& s) { s.set_cfl(0); }},  // present zero is a value, not "default"
      {"solver.h_over_dx", [](auto& s) { s.set_h_over_dx(3); }},
      {"solver.av_alpha", [](auto& s) { s.set_av_alpha(-1); }},
      {"solver.artificial_stress_n", [](auto& s) { s.set_artificial_stress_n(9); }},
      {"solver.xsph_eps", [](auto& s) { s.set_xsph_eps(1.5); }},
      {"solver.neighbour_skin", [](auto& s) { s.set_neighbour_skin(0.7); }},
      {"solver.tension_cutoff_mpa", [](auto& s) { s.set_tension_cutoff_mpa(-1); }},
      {"solver.renormalise_min_det", [](auto& s) { s.set_renormalise_min_det(2); }},
      {"solver.kernel", [](auto& s) { s.set_kernel("gauss"); }},
      {"solver.artificial_stress_form", [](auto& s) { s.set_artificial_stress_form("closing"); }},
      {"solver.pair_precision", [](auto& s) { s.set_pair_precision("half"); }},
      {"solver.conduction", [](auto& s) { s.set_conduction("sometimes"); }},
      {"solver.conduction",
       [](auto& s) {
         s.set_conduction("off");
         s.set_heat_conduction(true);
       }},
      {"solver.velocity_scale_thermal", [](auto& s) { s.set_velocity_scale_thermal("adiabatic"); }},
      {"solver.steady_stop_tol", [](auto& s) { s.set_steady_stop_tol(0.9); }},
      {"solver.active_zone_feeds", [](auto& s) { s.set_active_zone_feeds(-1); }},
      {"solver.threads", [](auto& s) { s.set_threads(1000); }},
      {"solver.realisation_seed", [](auto& s) { s.set_realisation_seed(-1); }},
      {"solver.max_steps", [](auto& s) { s.set_max_steps(-5); }},
      {"solver.max_steps", [](auto& s) { s.set_max_steps(100); }},  // a budget the cut cannot finish in
      {"solver.workpiece_margin_um", [](auto& s) { s.set_workpiece_margin_um(-1); }},
      {"solver.workpiece_depth_um", [](auto& s) { s.set_workpiece_depth_um(60000); }},
      {"solver.tool_backstop_dx", [](auto& s) { s.set_tool_backstop_dx(2); }},
      {"solver.penetration_stop_dx", [](auto& s) { s.set_penetration_stop_dx(-0.1); }},
      {"solver.eos", [](auto& s) { s.set_eos("ideal_gas"); }},
      {"solver.penetration_stop_dx",
       [](auto& s) {
         s.set_contact("penalty");
         s.set_penetration_stop_dx(0.25);
       }},
      {"solver.wall_friction", [](auto& s) { s.set_wall_friction(3); }},
      {"solver.wall_friction",
       [](auto& s) {
         s.set_contact("penalty");
         s.set_wall_friction(0.5);
       }},
      {"solver.wall_friction_faces",
       [](auto& s) {
         s.set_wall_friction(0.5);
         s.set_wall_friction_faces("rake");
       }},
      {"solver.tool_backstop_dx",
       [](auto& s) {
         s.set_contact("penalty");
         s.set_tool_backstop_dx(0.25);
       }},
  };
  for (const auto& [field, mutate] : cases) {
    v1::OrthogonalSpec spec = orthogonal_spec(100);
    mutate(*spec.mutable_solver());
    v1::Job job;
    grpc::Status s = create(spec, &job);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << field;
    EXPECT_EQ(s.error_message().rfind(field + ": ", 0), 0u) << s.error_message();
    v1::CharacterizeSpec ch = seed_characterization();
    *ch.mutable_solver() = spec.solver();
    s = characterize(ch, &job);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << field;
    EXPECT_EQ(s.error_message().rfind(field + ": ", 0), 0u) << s.error_message();
  }
  // The range is in the message; edge fields carry their message path.
  v1::OrthogonalSpec spec = orthogonal_spec(100);
  spec.mutable_solver()->set_cfl(2);
  v1::Job job;
  EXPECT_NE(create(spec, &job).error_message().find("[1e-06, 1]"), std::string::npos);
  spec = orthogonal_spec(100);
  spec.mutable_edge()->set_rake_deg(50);
  EXPECT_EQ(create(spec, &job).error_message().rfind("edge.rake_deg: ", 0), 0u);
  // The server survived all of it.
  spec = orthogonal_spec(100);
  ASSERT_TRUE(create(spec, &job).ok());
  EXPECT_EQ(wait_terminal(server_->jobs(), job.name()).state(), v1::JOB_STATE_SUCCEEDED);
}

TEST_F(SolverSettingsTest, AnOptionIsPartOfTheCacheKeyAndOfTheRequestIdentity) {
  v1::Job first;
  ASSERT_TRUE(characterize(seed_characterization(), &first, "base").ok());
  const v1::Job base = wait_terminal(server_->jobs(), first.name());
  ASSERT_EQ(base.state(), v1::JOB_STATE_SUCCEEDED) << base.error().message();

  // One solver option changed: no cache hit, its own set once done.
  v1::CharacterizeSpec finer = seed_characterization();
  finer.mutable_solver()->set_cfl(0.2);
  v1::Job job;
  ASSERT_TRUE(characterize(finer, &job).ok());
  EXPECT_FALSE(job.cache_hit());
  const v1::Job done = wait_terminal(server_->jobs(), job.name());
  ASSERT_EQ(done.state(), v1::JOB_STATE_SUCCEEDED) << done.error().message();
  EXPECT_NE(done.coefficient_set().name(), base.coefficient_set().name());

  // The default sent explicitly, or a different thread count, is the same computation: cached.
  v1::CharacterizeSpec explicit_default = seed_characterization();
  explicit_default.mutable_solver()->set_cfl(sph::SolverOptions{}.cfl);
  explicit_default.mutable_solver()->set_conduction(sph::OrthogonalSpec{}.conduction);
  explicit_default.mutable_solver()->set_threads(1);
  ASSERT_TRUE(characterize(explicit_default, &job).ok());
  EXPECT_TRUE(job.cache_hit());
  EXPECT_EQ(job.coefficient_set().name(), base.coefficient_set().name());

  // A request id names one request: a retry gets the job, another option under it is refused.
  ASSERT_TRUE(characterize(seed_characterization(), &job, "base").ok());
  EXPECT_EQ(job.name(), first.name());
  grpc::Status s = characterize(finer, &job, "base");
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(s.error_message().rfind("request_id: ", 0), 0u) << s.error_message();
  v1::OrthogonalSpec run = orthogonal_spec(100);
  v1::Job a;
  ASSERT_TRUE(create(run, &a, "run-1").ok());
  run.mutable_solver()->set_threads(1);  // a resource: still the same request
  ASSERT_TRUE(create(run, &job, "run-1").ok());
  EXPECT_EQ(job.name(), a.name());
  run.mutable_solver()->set_velocity_scale_thermal("none");
  s = create(run, &job, "run-1");
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(s.error_message().rfind("request_id: ", 0), 0u) << s.error_message();
}

// Every option, one at a time, gives its own key with either runner (no server, no runs).
TEST(SolverSettingsKey, EachOptionChangesTheCharacterizationHash) {
  const v1::SolverSettings all = all_options_changed();
  const google::protobuf::Descriptor* d = all.GetDescriptor();
  const google::protobuf::Reflection* r = all.GetReflection();
  const std::set<std::string> older = {"particles_per_feed", "cut_length_mm", "velocity_scale",
                                       "mass_scale",         "contact",       "friction"};
  for (int i = 0; i < d->field_count(); ++i)  // a field added to the API must be added above
    EXPECT_TRUE(r->HasField(all, d->field(i)) || older.count(d->field(i)->name())) << d->field(i)->name();
  for (const auto& runner : {server::make_sph_runner(), server::make_synthetic_runner(0)}) {
    const std::string base = server::characterization_hash(seed_characterization(), *runner);
    std::set<std::string> keys{base};
    for (int i = 0; i < d->field_count(); ++i) {
      const google::protobuf::FieldDescriptor* f = d->field(i);
      if (!r->HasField(all, f)) continue;
      v1::CharacterizeSpec spec = seed_characterization();
      spec.mutable_solver()->CopyFrom(all);
      // keep only field f (the faces with the coefficient they qualify, a custom tool's property with
      // its mode: alone they are refused)
      const bool faces = f->name() == "wall_friction_faces";
      const bool tool_property = f->name() == "tool_conductivity_w_per_m_k" ||
                                 f->name() == "tool_density_kg_m3" || f->name() == "tool_cp_j_per_kg_k";
      for (int j = 0; j < d->field_count(); ++j)
        if (j != i && !(faces && d->field(j)->name() == "wall_friction") &&
            !(tool_property && d->field(j)->name() == "tool_thermal"))
          r->ClearField(spec.mutable_solver(), d->field(j));
      const std::string key = server::characterization_hash(spec, *runner);
      if (f->name() == "threads" || f->name() == "max_steps")
        EXPECT_EQ(key, base) << runner->name() << " " << f->name();  // resources, not physics
      else
        EXPECT_TRUE(keys.insert(key).second) << runner->name() << " " << f->name();
    }
  }
}

// The CLI's core spec and the API's spec convert into each other without loss.
TEST(SolverSettingsConvert, CoreSpecRoundTripsThroughTheApi) {
  v1::OrthogonalSpec p = orthogonal_spec(80);
  *p.mutable_solver() = all_options_changed();
  p.mutable_solver()->set_particles_per_feed(4);
  p.mutable_solver()->set_velocity_scale(10);
  const sph::OrthogonalSpec core = server::to_core_spec(p);
  const sph::OrthogonalSpec back = server::to_core_spec(server::to_proto_spec(core));
  EXPECT_EQ(sph::canonical_json(back), sph::canonical_json(core));
  EXPECT_EQ(back.threads, 1);
  EXPECT_EQ(back.max_steps, 5000000);
  EXPECT_EQ(core.solver.cfl, 0.2);
  // A default core spec sends no settings at all, so the server's defaults apply.
  EXPECT_EQ(server::to_proto_solver_settings(core_of_orthogonal_spec(80)).ByteSizeLong(), 0u);
}

// A custom law with the TANH softening reaches the core through the API unchanged, and only a
// softening law carries the constants in its canonical text (plain JC keeps its cache key).
TEST(SolverSettingsConvert, ATanhLawRoundTripsThroughTheApi) {
  sph::OrthogonalSpec core = core_of_orthogonal_spec(80);
  sph::Material law = sph::find_material("Ti6Al4V-TANH");
  law.name = "custom";
  law.mg_s = sph::Material{}.mg_s;  // a custom law has no Hugoniot constants of its own (CLI or API)
  law.mg_gamma0 = sph::Material{}.mg_gamma0;
  law.hugoniot_given = false;
  core.custom_material = law;
  core.material_name.clear();
  const sph::OrthogonalSpec back = server::to_core_spec(server::to_proto_spec(core));
  ASSERT_TRUE(back.custom_material.has_value());
  EXPECT_TRUE(back.custom_material->jc.tanh.enabled);
  EXPECT_EQ(back.custom_material->jc.tanh.c, 12.0);
  EXPECT_EQ(sph::canonical_json(back), sph::canonical_json(core));
  const auto text = nlohmann::json::parse(sph::canonical_json(core));
  EXPECT_EQ(text["material"]["jc"]["tanh"]["a"], 1.1);
  core.custom_material->jc.tanh.enabled = false;
  EXPECT_FALSE(nlohmann::json::parse(sph::canonical_json(core))["material"]["jc"].contains("tanh"));
  EXPECT_FALSE(server::to_proto_spec(core).custom_material().has_tanh_softening());
  EXPECT_FALSE(server::to_proto_spec(core).custom_material().has_mie_gruneisen());
}

// The API's MaterialLaw carries a library entry's Hugoniot constants since session 20; the
// characterisation's own material text leaves them out (its runs' texts carry them), so a library
// material's cache key is what it was (the README job's 7ba77088e4ca5616 had become e0abd49e...).
TEST(SolverSettingsKey, ALibraryMaterialsKeyLeavesOutTheApisHugoniotBlock) {
  const std::string text = server::canonical_characterization_json(seed_characterization(), "sph", {});
  EXPECT_EQ(text.find("mie_gruneisen"), std::string::npos) << text;
  EXPECT_NE(text.find("AA7075-T6"), std::string::npos) << text;
  EXPECT_TRUE(server::to_proto_material(sph::find_material("AA7075-T6")).has_mie_gruneisen());
}

// A custom law's Mie-Grueneisen constants reach the core through the API (and only a law that
// gives them may run that EOS: refused by its API name otherwise).
TEST(SolverSettingsConvert, ACustomLawsHugoniotConstantsRoundTripThroughTheApi) {
  sph::OrthogonalSpec core = core_of_orthogonal_spec(80);
  sph::Material law = sph::find_material("OFHC-Cu");
  law.name = "custom";
  law.mg_s = 1.49;
  law.mg_gamma0 = 1.96;
  core.custom_material = law;
  core.material_name.clear();
  core.eos = "mie_gruneisen";
  const v1::OrthogonalSpec p = server::to_proto_spec(core);
  ASSERT_TRUE(p.custom_material().has_mie_gruneisen());
  EXPECT_EQ(p.custom_material().mie_gruneisen().hugoniot_s(), 1.49);
  const sph::OrthogonalSpec back = server::to_core_spec(p);
  ASSERT_TRUE(back.custom_material.has_value());
  EXPECT_TRUE(back.custom_material->hugoniot_given);
  EXPECT_EQ(back.custom_material->mg_gamma0, 1.96);
  EXPECT_EQ(sph::canonical_json(back), sph::canonical_json(core));
  EXPECT_NO_THROW(server::validate_spec(p));
  v1::OrthogonalSpec without = p;
  without.mutable_custom_material()->clear_mie_gruneisen();
  try {
    server::validate_spec(without);
    ADD_FAILURE() << "a custom law without Hugoniot constants ran the Mie-Grueneisen EOS";
  } catch (const sphcut::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "solver.eos");
  }
  v1::OrthogonalSpec bad = p;
  bad.mutable_custom_material()->mutable_mie_gruneisen()->set_hugoniot_s(9);
  try {
    server::validate_spec(bad);
    ADD_FAILURE() << "a Hugoniot slope of 9 was accepted";
  } catch (const sphcut::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "custom_material.mie_gruneisen.hugoniot_s");
  }
}

// A setting the core adds to its canonical spec (the cache key and the run's settings) needs an
// API field of the same name, or a remote run cannot reproduce a local one.
TEST(SolverSettingsConvert, EveryCoreSettingHasAnApiField) {
  sph::OrthogonalSpec with_workpiece = core_of_orthogonal_spec(80);  // keys present only when set
  with_workpiece.workpiece_margin_um = 300;
  with_workpiece.workpiece_depth_um = 200;
  with_workpiece.tool_backstop_dx = 0.25;
  with_workpiece.penetration_stop_dx = 0.25;
  with_workpiece.wall_friction = 0.5;
  const auto core = nlohmann::json::parse(sph::canonical_json(with_workpiece));
  EXPECT_TRUE(core.contains("workpiece_margin_um") && core.contains("workpiece_depth_um"));
  const google::protobuf::Descriptor* d = v1::SolverSettings::descriptor();
  const std::set<std::string> elsewhere = {
      "material_name", "material",       "feed_um",       "rake_deg", "clearance_deg",  "edge_radius_um",
      "wear_land_um",  "wear_angle_deg", "speed_m_per_s", "solver",   "solver_version", "sphcut_version"};
  for (const auto& [key, value] : core.items()) {
    if (!elsewhere.count(key)) {
      EXPECT_NE(d->FindFieldByName(key), nullptr) << key;
    }
  }
  for (const auto& [key, value] : core["solver"].items()) {
    if (key != "max_dt_s") {  // a bound for tests, not an option of the CLI or the API
      EXPECT_NE(d->FindFieldByName(key), nullptr) << "solver." << key;
    }
  }
}

}  // namespace
}  // namespace sphcut::testing
