// CoefficientService and MillingService against a real sphcutd (synthetic runner, real fit and
// real milling model): characterise, cache hit, predict from the cached set, missing set.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.hpp"
#include "server/characterization.hpp"
#include "server_process.hpp"

namespace sphcut::testing {
namespace {

class CoefficientsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    server_ = std::make_unique<ServerProcess>(fresh_data_dir(name),
        std::vector<std::string>{"--runner", "synthetic", "--synthetic-run-ms", "100"});
  }
  v1::Job characterize(const v1::CharacterizeSpec& spec, grpc::Status* status = nullptr) {
    grpc::ClientContext ctx;
    v1::CharacterizeRequest req;
    *req.mutable_spec() = spec;
    v1::Job job;
    const grpc::Status s = server_->coefficients().Characterize(&ctx, req, &job);
    if (status) *status = s;
    else EXPECT_TRUE(s.ok()) << s.error_message();
    return job;
  }
  v1::PredictForcesRequest table6_request() {  // seed Table 6 / Lamikiz case
    v1::PredictForcesRequest req;
    req.set_material_name("AA7075-T6");
    req.mutable_edge()->set_edge_radius_um(20);
    req.mutable_cutter()->set_type("ball");
    req.mutable_cutter()->set_diameter_mm(8);
    req.mutable_cutter()->set_flutes(2);
    req.mutable_cutter()->set_helix_deg(30);
    req.set_feed_per_tooth_mm(0.15);
    req.set_axial_depth_mm(2);
    req.set_slope_deg(15);
    return req;
  }
  std::unique_ptr<ServerProcess> server_;
};

TEST_F(CoefficientsTest, CharacterizationFitsTheRunsLinesAndIsCached) {
  const v1::Job job = characterize(seed_characterization());
  EXPECT_FALSE(job.cache_hit());
  const v1::Job done = wait_terminal(server_->jobs(), job.name());
  ASSERT_EQ(done.state(), v1::JOB_STATE_SUCCEEDED) << done.error().message();
  const v1::CoefficientSet& set = done.coefficient_set();
  // The synthetic runs lie exactly on Fc = 15 + 1744 h, Ft = 29 + 1398 h (seed §2 lines).
  EXPECT_NEAR(set.kte_n_per_mm(), 15.0, 1e-6);
  EXPECT_NEAR(set.kre_n_per_mm(), 29.0, 1e-6);
  EXPECT_NEAR(set.ktc_n_per_mm2(), 1744.0, 1e-6);
  EXPECT_NEAR(set.kfc_n_per_mm2(), 1398.0, 1e-6);
  EXPECT_NEAR(set.shear_angle_deg(), 33.7, 0.05);  // chip ratio 0.667 at rake 0: atan(0.667)
  EXPECT_EQ(set.samples_size(), 6);                // 3 feeds x the default 2 realisations
  EXPECT_EQ(set.job_names(0), job.name());
  EXPECT_EQ(set.runner(), "synthetic");
  EXPECT_EQ(set.name(), "coefficients/" + set.spec_hash());

  // Identical inputs (feeds in another order): served from the cache, no new run.
  v1::CharacterizeSpec again = seed_characterization();
  again.clear_feeds_um();
  for (double f : {250.0, 50.0, 200.0}) again.add_feeds_um(f);
  const v1::Job hit = characterize(again);
  EXPECT_TRUE(hit.cache_hit());
  EXPECT_EQ(hit.state(), v1::JOB_STATE_SUCCEEDED);
  EXPECT_EQ(hit.coefficient_set().name(), set.name());
  EXPECT_EQ(hit.attempts(), 0);  // never ran

  // A different speed is a different key.
  v1::CharacterizeSpec faster = seed_characterization();
  faster.set_speed_m_per_s(20);
  EXPECT_FALSE(characterize(faster).cache_hit());

  grpc::ClientContext ctx;
  v1::GetCoefficientSetRequest get;
  get.set_name(set.name());
  v1::CoefficientSet fetched;
  ASSERT_TRUE(server_->coefficients().GetCoefficientSet(&ctx, get, &fetched).ok());
  EXPECT_EQ(fetched.spec_hash(), set.spec_hash());
}

TEST_F(CoefficientsTest, PredictionFromTheCachedSetAndFailedPreconditionWithout) {
  grpc::ClientContext c0;
  v1::PredictForcesResponse missing;
  const grpc::Status s0 = server_->milling().PredictForces(&c0, table6_request(), &missing);
  EXPECT_EQ(s0.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_NE(s0.error_message().find("AA7075-T6"), std::string::npos) << s0.error_message();
  // An edge no cut has is bad input, not a set that is missing.
  v1::PredictForcesRequest nan_rake = table6_request();
  nan_rake.mutable_edge()->set_rake_deg(std::nan(""));
  grpc::ClientContext cn;
  const grpc::Status sn = server_->milling().PredictForces(&cn, nan_rake, &missing);
  EXPECT_EQ(sn.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << sn.error_message();
  EXPECT_EQ(sn.error_message().rfind("edge.rake_deg: ", 0), 0u) << sn.error_message();

  const v1::Job done = wait_terminal(server_->jobs(), characterize(seed_characterization()).name());
  ASSERT_EQ(done.state(), v1::JOB_STATE_SUCCEEDED) << done.error().message();
  grpc::ClientContext c1;
  v1::PredictForcesResponse out;
  const grpc::Status s1 = server_->milling().PredictForces(&c1, table6_request(), &out);
  ASSERT_TRUE(s1.ok()) << s1.error_message();
  EXPECT_EQ(out.coefficient_set(), done.coefficient_set().name());
  EXPECT_EQ(out.fx_n_size(), 360);
  EXPECT_EQ(out.angle_deg_size(), out.fx_n_size());
  // Forces ON the tool are of order 100 N for this cut; the resultant must not vanish.
  EXPECT_GT(out.fx().max() - out.fx().min(), 10.0);
  EXPECT_GT(std::abs(out.fy().mean()) + std::abs(out.fx().mean()), 10.0);
  EXPECT_LT(out.fx().max(), 2000.0);

  // By name gives the same answer; an unknown name is NOT_FOUND.
  v1::PredictForcesRequest by_name = table6_request();
  by_name.set_coefficient_set(out.coefficient_set());
  grpc::ClientContext c2;
  v1::PredictForcesResponse out2;
  ASSERT_TRUE(server_->milling().PredictForces(&c2, by_name, &out2).ok());
  EXPECT_DOUBLE_EQ(out2.fx().max(), out.fx().max());
  by_name.set_coefficient_set("coefficients/0123456789abcdef");
  grpc::ClientContext c3;
  EXPECT_EQ(server_->milling().PredictForces(&c3, by_name, &out2).error_code(), grpc::StatusCode::NOT_FOUND);
  // A name the service never writes is bad input, as a malformed job name is, not a missing set.
  for (const char* malformed : {"coefficients/nope", "jobs/1", "bogus", "coefficients/0123456789ABCDEF"}) {
    by_name.set_coefficient_set(malformed);
    grpc::ClientContext c4;
    const grpc::Status s4 = server_->milling().PredictForces(&c4, by_name, &out2);
    EXPECT_EQ(s4.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << malformed;
    EXPECT_EQ(s4.error_message().rfind("coefficient_set: must be 'coefficients/{hash}'", 0), 0u)
        << s4.error_message();
    v1::GetCoefficientSetRequest get;
    get.set_name(malformed);
    v1::CoefficientSet set;
    grpc::ClientContext c5;
    const grpc::Status s5 = server_->coefficients().GetCoefficientSet(&c5, get, &set);
    EXPECT_EQ(s5.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << malformed;
    EXPECT_EQ(s5.error_message().rfind("name: must be 'coefficients/{hash}'", 0), 0u) << s5.error_message();
  }
  // A material the library lacks, with no set cached for it, is the library's refusal.
  v1::PredictForcesRequest bogus = table6_request();
  bogus.set_material_name("Bogus");
  grpc::ClientContext c6;
  const grpc::Status s6 = server_->milling().PredictForces(&c6, bogus, &out2);
  EXPECT_EQ(s6.error_code(), grpc::StatusCode::NOT_FOUND) << s6.error_message();
  EXPECT_EQ(s6.error_message().rfind("material 'Bogus' is not in the library; known: ", 0), 0u)
      << s6.error_message();
}

TEST_F(CoefficientsTest, MissingSetStartsACharacterizationWhenAsked) {
  v1::PredictForcesRequest req = table6_request();
  req.set_characterize_if_missing(true);
  for (double f : {50.0, 250.0}) req.mutable_characterize()->add_feeds_um(f);
  grpc::ClientContext ctx;
  v1::PredictForcesResponse out;
  ASSERT_TRUE(server_->milling().PredictForces(&ctx, req, &out).ok());
  ASSERT_FALSE(out.characterize_job().name().empty());
  EXPECT_EQ(out.fx_n_size(), 0);
  const v1::Job done = wait_terminal(server_->jobs(), out.characterize_job().name());
  EXPECT_EQ(done.state(), v1::JOB_STATE_SUCCEEDED) << done.error().message();
  EXPECT_EQ(done.coefficient_set().material_name(), "AA7075-T6");
}

TEST_F(CoefficientsTest, InvalidRequestsNameTheField) {
  v1::CharacterizeSpec one_feed = seed_characterization();
  one_feed.clear_feeds_um();
  one_feed.add_feeds_um(100);
  grpc::Status s;
  characterize(one_feed, &s);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(s.error_message().rfind("feeds_um", 0), 0u) << s.error_message();
  // A feed listed twice had been run, and weighed in the fit, twice (the CLI refused it, the API not).
  v1::CharacterizeSpec twice = seed_characterization();
  twice.add_feeds_um(200);
  characterize(twice, &s);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(s.error_message(), "feeds_um: lists 200 um twice: give each feed once");

  wait_terminal(server_->jobs(), characterize(seed_characterization()).name());
  v1::PredictForcesRequest bad = table6_request();
  bad.set_axial_depth_mm(-1);
  grpc::ClientContext ctx;
  v1::PredictForcesResponse out;
  s = server_->milling().PredictForces(&ctx, bad, &out);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(s.error_message().find("axial_depth_mm"), std::string::npos) << s.error_message();
  // A Z-map cell size with the analytic model (the default) would be ignored: refused by name.
  v1::PredictForcesRequest cell = table6_request();
  cell.set_zmap_cell_mm(0.05);
  grpc::ClientContext cell_ctx;
  s = server_->milling().PredictForces(&cell_ctx, cell, &out);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(s.error_message().rfind("zmap_cell_mm: applies to model zmap only", 0), 0u) << s.error_message();
}

TEST_F(CoefficientsTest, EnsembleRunsEveryRealisationAndKeysOnTheirNumber) {
  v1::CharacterizeSpec spec = seed_characterization();
  spec.set_realisations(2);
  const v1::Job job = characterize(spec);
  const v1::Job done = wait_terminal(server_->jobs(), job.name());
  ASSERT_EQ(done.state(), v1::JOB_STATE_SUCCEEDED) << done.error().message();
  const v1::CoefficientSet& set = done.coefficient_set();
  EXPECT_EQ(set.samples_size(), 6);  // 3 feeds x 2 realisations
  EXPECT_EQ(set.ensemble_error().realisations(), 2);
  EXPECT_NEAR(set.kfc_n_per_mm2(), 1398.0, 1e-6);
  // The synthetic runs do not depend on the seed: no spread.
  EXPECT_NEAR(set.ensemble_error().friction_angle_deg(), 0, 1e-9);
  // One realisation is another key (and reports no ensemble spread).
  v1::CharacterizeSpec one = seed_characterization();
  one.set_realisations(1);
  const v1::Job single = wait_terminal(server_->jobs(), characterize(one).name());
  EXPECT_NE(single.coefficient_set().spec_hash(), set.spec_hash());
  EXPECT_EQ(single.coefficient_set().ensemble_error().realisations(), 1);
  EXPECT_TRUE(std::isnan(single.coefficient_set().ensemble_error().friction_angle_deg()));
  // Unset (or 0) is the characterisation's default ensemble, 2, as `sphcut characterize` sends it:
  // the same key as the set above.
  v1::CharacterizeSpec zero = seed_characterization();
  zero.set_realisations(0);
  const v1::Job unset = characterize(zero);
  EXPECT_TRUE(unset.cache_hit());
  EXPECT_EQ(unset.coefficient_set().spec_hash(), set.spec_hash());

  v1::CharacterizeSpec bad = seed_characterization();
  bad.set_realisations(-1);
  grpc::Status s;
  characterize(bad, &s);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(s.error_message().rfind("realisations: ", 0), 0u) << s.error_message();
  EXPECT_NE(s.error_message().find("[0, 1000]"), std::string::npos) << s.error_message();
}

// A characterization job runs its runs --threads-per-job at a time; the set is the same as
// one run at a time (results keep the feed-major order).
TEST(CharacterizationJob, ConcurrentRunsGiveTheSequentialSet) {
  v1::CharacterizeSpec spec = seed_characterization();
  spec.set_realisations(2);
  std::vector<v1::CoefficientSet> sets;
  for (const char* threads : {"1", "3"}) {
    ServerProcess server(fresh_data_dir(std::string("ConcurrentRuns") + threads),
                         {"--runner", "synthetic", "--synthetic-run-ms", "100", "--threads-per-job", threads});
    grpc::ClientContext ctx;
    v1::CharacterizeRequest req;
    *req.mutable_spec() = spec;
    v1::Job job;
    ASSERT_TRUE(server.coefficients().Characterize(&ctx, req, &job).ok());
    const v1::Job done = wait_terminal(server.jobs(), job.name());
    ASSERT_EQ(done.state(), v1::JOB_STATE_SUCCEEDED) << done.error().message();
    sets.push_back(done.coefficient_set());
  }
  ASSERT_EQ(sets[0].samples_size(), 6);
  ASSERT_EQ(sets[1].samples_size(), 6);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(sets[0].samples(i).feed_um(), sets[1].samples(i).feed_um()) << i;
    EXPECT_EQ(sets[0].samples(i).ft_n_per_mm(), sets[1].samples(i).ft_n_per_mm()) << i;
  }
  EXPECT_EQ(sets[0].kfc_n_per_mm2(), sets[1].kfc_n_per_mm2());
  EXPECT_EQ(sets[0].spec_hash(), sets[1].spec_hash());
}

// Ensemble arithmetic against hand values: Ft of realisation r is the seed line + (r - 1) x 10
// N/mm, so the mean is on the line and Kre's standard error over the three fits is 10 / sqrt 3.
TEST(FitEnsemble, FitsTheMeanForcesWithTheRealisationsStandardError) {
  std::vector<v1::OrthogonalResult> runs;
  for (double feed : {50.0, 200.0, 250.0})
    for (int r = 0; r < 3; ++r) {
      v1::OrthogonalResult o;
      const double h = feed * 1e-3;
      o.set_feed_um(feed);
      o.set_fc_n_per_mm(15 + 1744 * h);
      o.set_ft_n_per_mm(29 + 1398 * h + 10.0 * (r - 1));
      o.set_chip_thickness_um(feed / 0.667);
      runs.push_back(o);
    }
  const v1::CoefficientSet set = server::fit_ensemble(runs, 3, 0);
  EXPECT_NEAR(set.kre_n_per_mm(), 29, 1e-9);
  EXPECT_NEAR(set.kfc_n_per_mm2(), 1398, 1e-6);
  EXPECT_EQ(set.samples_size(), 9);
  EXPECT_NEAR(set.ensemble_error().kre_n_per_mm(), 10 / std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(set.ensemble_error().kfc_n_per_mm2(), 0, 1e-6);
  EXPECT_NEAR(set.ensemble_error().ktc_n_per_mm2(), 0, 1e-6);
  EXPECT_NEAR(set.ensemble_error().friction_angle_deg(), 0, 1e-9);  // beta_a is from the slopes (eq. 8)
  EXPECT_THROW(server::fit_ensemble(runs, 2, 0), sphcut::InvalidArgument);  // 9 runs are not 2 per feed
}

// A realisation that measured no chip (hc = 0) is left out of its feed's mean chip thickness
// instead of dragging it toward 0; a feed where none did takes the other feeds' chip ratio.
TEST(FitEnsemble, RunsWithoutAMeasuredChipDoNotThinTheMeanChip) {
  std::vector<v1::OrthogonalResult> runs;
  for (double feed : {50.0, 200.0, 250.0})
    for (int r = 0; r < 2; ++r) {
      v1::OrthogonalResult o;
      const double h = feed * 1e-3;
      o.set_feed_um(feed);
      o.set_fc_n_per_mm(15 + 1744 * h);
      o.set_ft_n_per_mm(29 + 1398 * h);
      const bool measured = feed > 100 ? (feed != 200 || r == 0) : false;
      o.set_chip_thickness_um(measured ? feed / 0.667 : 0);
      runs.push_back(o);
    }
  const v1::CoefficientSet set = server::fit_ensemble(runs, 2, 0);
  EXPECT_NEAR(set.shear_angle_deg(), std::atan(0.667) * 180 / M_PI, 1e-9);  // eq. 6 at rake 0
  // The fit on the means fills only the 50 um feed; the per-realisation fits say which of theirs.
  EXPECT_EQ(set.fit_note().rfind("feed 50 um measured no chip", 0), 0u) << set.fit_note();
  EXPECT_NE(set.fit_note().find("realisation 1: feed 50 um measured no chip, used the mean chip ratio; feed 200 um"),
            std::string::npos)
      << set.fit_note();
  EXPECT_EQ(set.fit_note().find("realisation 0: feed 50 um measured no chip, used the mean chip ratio; feed 200"),
            std::string::npos)
      << set.fit_note();
}

// Listing the sets of a material the library lacks is the library's refusal (it had been an empty
// list, exit 0 in the CLI), unless sets are cached under that name (Fit of user data).
TEST_F(CoefficientsTest, ListingAMaterialTheLibraryLacksIsNotFoundUnlessCached) {
  const auto list = [&](const std::string& material, v1::ListCoefficientSetsResponse* out) {
    grpc::ClientContext ctx;
    v1::ListCoefficientSetsRequest req;
    req.set_material_name(material);
    return server_->coefficients().ListCoefficientSets(&ctx, req, out);
  };
  v1::ListCoefficientSetsResponse out;
  const grpc::Status bogus = list("Bogus", &out);
  EXPECT_EQ(bogus.error_code(), grpc::StatusCode::NOT_FOUND) << bogus.error_message();
  EXPECT_EQ(bogus.error_message().rfind("material 'Bogus' is not in the library; known: ", 0), 0u)
      << bogus.error_message();
  ASSERT_TRUE(list("Ti6Al4V", &out).ok());  // in the library, nothing cached: an empty list
  EXPECT_EQ(out.coefficient_sets_size(), 0);

  grpc::ClientContext fit_ctx;
  v1::FitRequest fit;
  fit.set_material_name("MyAlloy");
  for (double feed : {50.0, 200.0}) {
    v1::OrthogonalResult* r = fit.add_samples();
    r->set_feed_um(feed);
    r->set_fc_n_per_mm(15 + 1.744 * feed);
    r->set_ft_n_per_mm(29 + 1.398 * feed);
    r->set_chip_thickness_um(feed / 0.667);
  }
  v1::CoefficientSet set;
  ASSERT_TRUE(server_->coefficients().Fit(&fit_ctx, fit, &set).ok());
  v1::ListCoefficientSetsResponse mine;
  ASSERT_TRUE(list("MyAlloy", &mine).ok());
  EXPECT_EQ(mine.coefficient_sets_size(), 1);
}

TEST_F(CoefficientsTest, ListMaterialsHasTheLibrary) {
  grpc::ClientContext ctx;
  v1::ListMaterialsResponse out;
  ASSERT_TRUE(server_->materials().ListMaterials(&ctx, {}, &out).ok());
  bool found = false;
  for (const auto& m : out.materials())
    if (m.name() == "AA7075-T6") found = std::abs(m.jc_a_pa() - 496e6) < 1.0;
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace sphcut::testing
