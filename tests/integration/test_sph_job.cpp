// One real (very coarse) SPH orthogonal run through sphcutd: the job runs the core solver,
// reports progress, and writes its HDF5 result (+ XDMF sidecar) under the data dir.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>

#include "core/sph/cutting/chip_geometry.hpp"
#include "core/sph/material.hpp"
#include "server_process.hpp"

namespace sphcut::testing {
namespace {

// Submits one orthogonal job and waits for it; fails the test unless it succeeds.
void run_to_success(ServerProcess& server, const v1::OrthogonalSpec& spec, v1::Job& done) {
  grpc::ClientContext ctx;
  v1::CreateJobRequest req;
  *req.mutable_job()->mutable_orthogonal() = spec;
  v1::Job job;
  ASSERT_TRUE(server.jobs().CreateJob(&ctx, req, &job).ok());
  done = wait_terminal(server.jobs(), job.name(), std::chrono::seconds(240));
  ASSERT_EQ(done.state(), v1::JOB_STATE_SUCCEEDED) << done.error().message();
}

TEST(SphJob, CoarseOrthogonalRunGivesSeedOrderForcesAndAResultFile) {
  const std::string dir = fresh_data_dir("sph");
  ServerProcess server(dir, {"--runner", "sph", "--threads-per-job", "2"});
  v1::OrthogonalSpec spec = orthogonal_spec(100);
  spec.mutable_solver()->set_particles_per_feed(3);  // ~500 particles: seconds, not minutes
  spec.mutable_solver()->set_velocity_scale(20);
  spec.mutable_solver()->set_cut_length_mm(0.4);
  v1::Job done;
  ASSERT_NO_FATAL_FAILURE(run_to_success(server, spec, done));
  const v1::OrthogonalResult& r = done.orthogonal_result();
  // Seed line for AA7075-T6 at h = 0.1 mm: Fc ~ 15 + 1744 h = 189 N/mm, Ft ~ 29 + 1398 h = 169.
  // A 3-particles-per-feed run is crude: accept a factor of two.
  EXPECT_GT(r.fc_n_per_mm(), 189.0 / 2);
  EXPECT_LT(r.fc_n_per_mm(), 189.0 * 2);
  EXPECT_GT(r.ft_n_per_mm(), 0.0);
  // The chip-type evidence comes with the verdict: segmented = shear bands and a periodic profile
  // (the thickness's or the bands').
  EXPECT_TRUE(std::isfinite(r.shear_band_strain_contrast()));
  EXPECT_GE(r.shear_band_strain_contrast(), 0.0);
  EXPECT_GE(r.segmentation_degree(), 0.0);
  if (r.chip_type() != "none") {
    EXPECT_EQ(r.chip_type() == "segmented",
              (r.thickness_segmented() || r.bands_periodic()) &&
                  r.shear_band_strain_contrast() > sph::kShearBandStrainContrast);
  }
  // The force split by tool face reaches the client and adds up to the force.
  ASSERT_EQ(r.tool_faces_size(), 3);
  EXPECT_EQ(r.tool_faces(0).face(), "rake_face");
  EXPECT_EQ(r.tool_faces(2).face(), "clearance_face");
  double fc_faces = 0, ft_faces = 0;
  for (const auto& f : r.tool_faces()) fc_faces += f.fc_n_per_mm(), ft_faces += f.ft_n_per_mm();
  EXPECT_NEAR(fc_faces, r.fc_n_per_mm(), 1e-9 * std::abs(r.fc_n_per_mm()));
  EXPECT_NEAR(ft_faces, r.ft_n_per_mm(), 1e-9 * std::abs(r.ft_n_per_mm()));
  // The chip cut last reaches it too: here the whole 4-feed chip, thicker than the cut.
  EXPECT_GT(r.recent_chip_thickness_um(), r.feed_um());
  EXPECT_TRUE(std::isfinite(r.recent_chip_thickness_drift()));
  // So does the rake face's contact layer, bin by bin.
  ASSERT_GT(r.rake_layer().bins_size(), 0);
  EXPECT_GT(r.rake_layer().states(), 0);
  EXPECT_DOUBLE_EQ(r.rake_layer().bin_width_um(), r.feed_um() / 20);
  EXPECT_DOUBLE_EQ(r.rake_layer().along_bin_um(), r.feed_um() / 4);
  ASSERT_GT(r.rake_layer().along_size(), 0);
  EXPECT_GT(r.rake_layer().contact_height_um(), 0);
  for (const auto& bin : r.rake_layer().bins()) {
    EXPECT_GT(bin.distance_um(), 0);
    EXPECT_LT(bin.distance_um(), r.feed_um() / 2);
    EXPECT_GT(bin.particles(), 0);
    EXPECT_GE(bin.temperature_k(), 290);
  }
  EXPECT_GT(r.particles(), 100);
  EXPECT_GT(r.steps(), 100);
  ASSERT_FALSE(r.result_file().empty());
  EXPECT_TRUE(std::filesystem::exists(r.result_file())) << r.result_file();
  EXPECT_EQ(r.result_file().rfind(dir, 0), 0u);  // under the data dir
}

// The API's options reach the real solver: what it reports using is what was asked for, and
// "none" thermal scaling runs with the material's own conductivity (not x velocity_scale); the
// wall's bound reports what it did.
TEST(SphJob, SolverOptionsReachTheSolverAsAsked) {
  ServerProcess server(fresh_data_dir("sph-options"), {"--runner", "sph", "--threads-per-job", "2"});
  v1::OrthogonalSpec spec = orthogonal_spec(100);
  v1::SolverSettings& s = *spec.mutable_solver();
  s.set_particles_per_feed(3);
  s.set_velocity_scale(20);
  s.set_cut_length_mm(0.2);
  s.set_velocity_scale_thermal("none");
  s.set_conduction("on");
  s.set_cfl(0.25);
  s.set_xsph_eps(0);
  s.set_threads(1);  // below the server's budget of 2: honoured
  s.set_wall_friction(0.5);
  v1::Job done;
  ASSERT_NO_FATAL_FAILURE(run_to_success(server, spec, done));
  const auto settings = nlohmann::json::parse(done.orthogonal_result().settings_json());
  EXPECT_EQ(settings["spec"]["wall_friction"], 0.5);
  // what the bound did comes back with the result
  ASSERT_TRUE(done.orthogonal_result().has_wall_friction());
  const v1::WallFrictionReport& wall = done.orthogonal_result().wall_friction();
  EXPECT_GT(wall.bounded_particles(), 0);
  EXPECT_GE(wall.slipping_per_step(), wall.released_per_step());
  EXPECT_GE(wall.released_per_step(), 0.0);
  EXPECT_LE(wall.slipping_per_step(), double(wall.bounded_particles()));
  EXPECT_EQ(settings["spec"]["solver"]["cfl"], 0.25);
  EXPECT_EQ(settings["spec"]["solver"]["xsph_eps"], 0.0);
  EXPECT_EQ(settings["derived"]["threads"], 1);
  EXPECT_EQ(settings["economy"]["velocity_scale_thermal"], "none");
  EXPECT_EQ(settings["economy"]["conduction_on"], true);
  EXPECT_DOUBLE_EQ(settings["economy"]["conductivity_w_per_m_k"].get<double>(),
                   sph::find_material("AA7075-T6").conductivity_w_per_m_k);
}

}  // namespace
}  // namespace sphcut::testing
