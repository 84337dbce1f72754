// A coarse orthogonal cut (AA7075-T6, h = 200 um, 4 particles per feed): a chip forms and the
// forces settle to plausible values. Plus spec validation, cancellation and restart.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/common/error.hpp"
#include "core/io/png_image.hpp"
#include "core/io/result_file.hpp"
#include "core/sph/cutting/orthogonal_run.hpp"
#include "tests/unit/sph/cutting/seed_cut_spec.hpp"

using namespace sphcut::sph;

namespace {
OrthogonalSpec coarse_spec() {
  OrthogonalSpec s = test::seed_cut_spec(200, 4);
  s.cut_length_mm = 1.0;
  s.threads = 1;
  s.conduction = "off";  // the mechanics of chip formation; at Pe 41 "auto" would add conduction
  return s;
}
// A shorter, coarser cut (100 um at 3 particles per feed, 0.3 mm) for the output and heat tests.
OrthogonalSpec tiny_spec() {
  auto s = coarse_spec();
  s.feed_um = 100;
  s.particles_per_feed = 3;
  s.cut_length_mm = 0.3;
  return s;
}
std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("sphcut_test_" + std::to_string(::getpid()) + "_" + name)).string();
}
}  // namespace

TEST(OrthogonalRun, CoarseCutFormsAChipWithSteadyPlausibleForces) {
  const auto r = run_orthogonal(coarse_spec());
  const double h_mm = 0.2, cut_mm = 1.0, dx_mm = 0.05;
  // Mass conservation: most of the removed layer (h x cut length) now sits above the uncut surface.
  EXPECT_GT(double(r.chip_particles) * dx_mm * dx_mm, 0.5 * h_mm * cut_mm);
  EXPECT_NE(r.chip_type, "none");
  // A chip is thicker than the uncut layer (shear angle < 45 deg for these conditions).
  EXPECT_GT(r.chip_thickness_um, 200);
  EXPECT_GT(r.chip_ratio, 0.2);
  EXPECT_LT(r.chip_ratio, 1.0);
  EXPECT_TRUE(r.steady_found);
  EXPECT_GT(r.steady_window_end_us - r.steady_window_start_us, 20);
  EXPECT_GT(r.fc_n_per_mm, 0);
  EXPECT_GT(r.ft_n_per_mm, 0);
  // reference §5: AA7075-T6 at h = 0.2 mm, Fc ~ 254 N/mm (+-30 %); coarse resolution: +-50 %
  EXPECT_GT(r.fc_n_per_mm, 0.5 * 254);
  EXPECT_LT(r.fc_n_per_mm, 1.5 * 254);
  // the error bar is an error bar, not the whole signal
  EXPECT_LT(r.fc_stderr_n_per_mm, 0.1 * r.fc_n_per_mm);
  EXPECT_GT(r.particles, 500);
  EXPECT_GT(r.steps, 1000);
  const auto settings = nlohmann::json::parse(r.settings_json);
  EXPECT_DOUBLE_EQ(settings["derived"]["velocity_scale"].get<double>(), 1.0);
  EXPECT_NEAR(settings["derived"]["dx_um"].get<double>(), 50.0, 1e-9);
  // The rake face's contact layer: the sticking wall's traction drags the tool up the face with
  // the chip, and J2 plasticity caps it at the shear yield stress, (A + B eps^n) / sqrt(3) at most
  // (AA7075-T6 has no rate term; heat only softens; the mean of a concave law is below its value
  // at the mean strain).
  const RakeLayerProfile& layer = r.rake_layer;
  ASSERT_FALSE(layer.distance_um.empty());
  EXPECT_GE(layer.states, 2u);
  EXPECT_DOUBLE_EQ(layer.bin_width_um, 10);
  EXPECT_GT(layer.distance_um.front(), 0);
  EXPECT_LT(layer.distance_um.back(), 100);
  EXPECT_GT(layer.shear_stress_mpa.front(), 0);
  EXPECT_LT(layer.shear_stress_mpa.front(),
            (496 + 310 * std::pow(layer.eps_p.front(), 0.3)) / std::sqrt(3.0));
  EXPECT_GE(layer.temperature_k.front(), 293 - 1e-6);  // plastic work only heats
  EXPECT_GT(layer.eps_p.front(), 0.5);
  // Along the face the chip presses on the tool, and its contact reaches past the uncut surface.
  ASSERT_FALSE(layer.along_height_um.empty());
  EXPECT_GT(layer.along_pressure_mpa.front(), 0);
  EXPECT_GT(layer.contact_height_um, 200);
}

// The split by tool face is a partition of the measured force: over the same steady window the
// faces add up to Fc and Ft, and the chip's pressure sits on the rake face (Fc there from the
// rake face's normal, since the rake angle is 0).
TEST(OrthogonalRun, ToolFaceForcesAddUpToTheToolForce) {
  auto s = tiny_spec();
  s.wear_land_um = 60;  // a worn tool: the land is reported too
  const auto r = run_orthogonal(s);
  ASSERT_EQ(r.tool_faces.size(), 4u);
  double fc = 0, ft = 0;
  for (const auto& f : r.tool_faces) fc += f.fc_n_per_mm, ft += f.ft_n_per_mm;
  EXPECT_NEAR(fc, r.fc_n_per_mm, 1e-9 * std::abs(r.fc_n_per_mm));
  EXPECT_NEAR(ft, r.ft_n_per_mm, 1e-9 * std::abs(r.ft_n_per_mm));
  EXPECT_EQ(r.tool_faces[0].face, "rake_face");
  EXPECT_EQ(r.tool_faces[2].face, "wear_land");
  EXPECT_GT(r.tool_faces[0].fc_n_per_mm, 0.3 * r.fc_n_per_mm);
  // the land, parallel to the cut, is pushed up by the machined surface it rides on
  EXPECT_GT(r.tool_faces[2].ft_n_per_mm, 0);
  // the penalty contact splits its force the same way (by the face nearest each contact)
  s.contact = "penalty";
  s.friction = 0.3;
  const auto p = run_orthogonal(s);
  ASSERT_EQ(p.tool_faces.size(), 4u);
  fc = ft = 0;
  for (const auto& f : p.tool_faces) fc += f.fc_n_per_mm, ft += f.ft_n_per_mm;
  EXPECT_NEAR(fc, p.fc_n_per_mm, 1e-9 * std::abs(p.fc_n_per_mm));
  EXPECT_NEAR(ft, p.ft_n_per_mm, 1e-9 * std::abs(p.ft_n_per_mm));
  EXPECT_GT(p.tool_faces[2].ft_n_per_mm, 0);
}

// The sticking wall drags the flank through the layer that rides on it (a force that falls with
// the spacing; core/sph/cutting/README.md, sessions 14-17). The Coulomb bound on the flank takes
// that drag off: the clearance face keeps its pressure, and its cutting-direction force drops
// inside the friction cone; the ledger stays closed. The bound is the default (session 23): the
// same mu given explicitly is the same run.
TEST(OrthogonalRun, WallFrictionTakesTheDragOffTheFlankAndKeepsTheLedgerClosed) {
  auto s = coarse_spec();
  s.sticking_wall = true;
  const auto stick = run_orthogonal(s);
  s.sticking_wall = false;
  const auto slip = run_orthogonal(s);
  s.wall_friction = kDefaultWallFriction;
  EXPECT_EQ(run_orthogonal(s).fc_n_per_mm, slip.fc_n_per_mm);
  const ToolFaceForce f0 = face_force(stick.tool_faces, ToolFace::kClearanceFace);
  const ToolFaceForce f1 = face_force(slip.tool_faces, ToolFace::kClearanceFace);
  std::printf("clearance face Fc / Ft: sticking %.1f / %.1f, mu 0.5 %.1f / %.1f N/mm; total Fc %.1f / %.1f; "
              "imbalance %.4f / %.4f; bounded %zu, slipping %.1f, let go %.1f per step\n",
              f0.fc_n_per_mm, f0.ft_n_per_mm, f1.fc_n_per_mm, f1.ft_n_per_mm, stick.fc_n_per_mm, slip.fc_n_per_mm,
              stick.energy_imbalance, slip.energy_imbalance, slip.wall_bounded_particles, slip.wall_slipping_per_step,
              slip.wall_released_per_step);
  EXPECT_EQ(stick.wall_bounded_particles, 0u);
  EXPECT_GT(slip.wall_bounded_particles, 10u);
  EXPECT_GT(slip.wall_slipping_per_step, 0.0);
  // measured: clearance face Fc / Ft 89.4 / -4.3 N/mm sticking (a drag with the face pulled
  // down), 14.3 / 44.1 bounded (pressed); total Fc 301.7 / 235.1; imbalance 0.86 % / 1.03 %.
  // (Before session 17 the split also held the tool's own pairs: 105.3 / -9.9 and 30.5 / 49.8,
  // outside the cone.)
  EXPECT_LT(f1.fc_n_per_mm, 0.5 * f0.fc_n_per_mm);
  EXPECT_GT(f1.ft_n_per_mm, 0.0);
  EXPECT_LT(f1.fc_n_per_mm, 0.5 * f1.ft_n_per_mm);  // |T| <= mu N, the face's whole force too
  EXPECT_LT(slip.fc_n_per_mm, stick.fc_n_per_mm);
  EXPECT_LT(slip.energy_imbalance, 0.02);
}

TEST(OrthogonalRun, InvalidSpecNamesTheField) {
  auto s = coarse_spec();
  s.feed_um = -5;
  try {
    run_orthogonal(s);
    FAIL();
  } catch (const sphcut::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "feed_um");
  }
  s = coarse_spec();
  s.contact = "glue";
  EXPECT_THROW(validate(s), sphcut::InvalidArgument);
  s = coarse_spec();
  s.friction = 0.3;  // friction needs the penalty contact
  try {
    validate(s);
    FAIL();
  } catch (const sphcut::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "friction");
  }
  s = coarse_spec();
  s.material_name = "Unobtainium";
  EXPECT_THROW(run_orthogonal(s), sphcut::NotFound);
}

TEST(OrthogonalRun, CanonicalJsonIsStableAndSensitive) {
  auto a = coarse_spec(), b = coarse_spec();
  b.threads = 2;  // no physics
  EXPECT_EQ(canonical_json(a), canonical_json(b));
  b.edge_radius_um = 21;
  EXPECT_NE(canonical_json(a), canonical_json(b));
  // wall friction: the default bound and the same mu given share a key; the sticking wall is absent
  // from it (the runs cached before the bound became the default keep theirs); mu and faces enter
  auto c = coarse_spec(), d = coarse_spec(), e = coarse_spec(), stick = coarse_spec();
  c.wall_friction = kDefaultWallFriction;
  EXPECT_EQ(canonical_json(a), canonical_json(c));
  d.wall_friction_faces = "all";
  EXPECT_NE(canonical_json(a), canonical_json(d));
  e.wall_friction = 0.3;
  EXPECT_NE(canonical_json(a), canonical_json(e));
  stick.sticking_wall = true;
  EXPECT_EQ(canonical_json(stick).find("wall_friction"), std::string::npos);
  EXPECT_NE(canonical_json(a).find("\"wall_friction\":0.5"), std::string::npos);
  // the penalty contact has no wall to bound: no key
  auto pen = coarse_spec();
  pen.contact = "penalty";
  EXPECT_EQ(canonical_json(pen).find("wall_friction"), std::string::npos);
  // a scaled mass heats as the real material since session 24: a new key for it, none for M = 1
  auto heavy = coarse_spec();
  heavy.mass_scale = 4;
  EXPECT_NE(canonical_json(heavy).find("\"mass_scale_thermal\":\"rho_cp_kept\""), std::string::npos);
  EXPECT_EQ(canonical_json(a).find("mass_scale_thermal"), std::string::npos);
}

// Each wall-friction refusal names its field and says why.
TEST(OrthogonalRun, WallFrictionIsValidatedByName) {
  auto refused = [](const OrthogonalSpec& s, const std::string& field, const std::string& why) {
    try {
      validate(s);
      ADD_FAILURE() << "accepted: " << field;
    } catch (const sphcut::InvalidArgument& e) {
      EXPECT_EQ(e.field(), field);
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  auto s = coarse_spec();
  s.wall_friction = 0.0;  // frictionless is a valid bound
  EXPECT_NO_THROW(validate(s));
  s.wall_friction = 2.5;
  refused(s, "wall_friction", "[0, 2]");
  s.wall_friction = -0.1;
  refused(s, "wall_friction", "[0, 2]");
  s = coarse_spec();
  s.wall_friction = 0.5;
  s.contact = "penalty";
  refused(s, "wall_friction", "--contact particles");
  s = coarse_spec();
  s.wall_friction = 0.5;
  s.solver.tool_stress_from_material = false;
  refused(s, "wall_friction", "tool_stress_from_material");
  s = coarse_spec();
  s.wall_friction = 0.5;
  s.wall_friction_faces = "rake";
  refused(s, "wall_friction_faces", "'flank', 'all', 'no_adhesion' or 'release'");
  s = coarse_spec();
  s.wall_friction_faces = "all";  // the default bound on every face
  EXPECT_NO_THROW(validate(s));
  s.sticking_wall = true;  // the faces without a bound
  refused(s, "wall_friction_faces", "needs a Coulomb bound on the wall");
  s = coarse_spec();
  s.sticking_wall = true;
  EXPECT_NO_THROW(validate(s));
  s.wall_friction = 0.5;
  refused(s, "wall_friction", "contradicts the sticking wall");
  s = coarse_spec();
  s.sticking_wall = true;
  s.contact = "penalty";
  refused(s, "sticking_wall", "--contact particles");
  // where the bound cannot act, the default leaves the wall as the options make it
  s = coarse_spec();
  s.solver.second_order_gradient = true;
  EXPECT_FALSE(wall_friction_in_effect(s));
  s = coarse_spec();
  EXPECT_EQ(wall_friction_in_effect(s), kDefaultWallFriction);
}

TEST(OrthogonalRun, CancelThenRestartFinishesTheRunFromTheLastSnapshot) {
  auto s = coarse_spec();
  s.feed_um = 100;
  s.particles_per_feed = 3;
  s.cut_length_mm = 0.4;
  s.contact = "penalty";
  const std::string h5 = temp_path("restart.h5");
  std::atomic<bool> cancel{false};
  RunControl c;
  c.out_h5_path = h5;
  c.snapshots = 10;
  c.cancel = &cancel;
  c.on_progress = [&](double f, const std::string&) { if (f > 0.55) cancel = true; };
  EXPECT_THROW(run_orthogonal(s, c), sphcut::Cancelled);
  const std::size_t before = sphcut::io::snapshot_count(h5);
  EXPECT_GE(before, 5u);  // t = 0 and every tenth of the run up to the cancel
  RunControl r;
  r.out_h5_path = h5;
  r.restart_h5_path = h5;
  r.snapshots = 10;
  const auto res = run_orthogonal(s, r);
  EXPECT_GT(sphcut::io::snapshot_count(h5), before);
  EXPECT_TRUE(std::filesystem::exists(sphcut::io::xdmf_path_for(h5)));
  const auto snap = sphcut::io::read_snapshot(h5, sphcut::io::snapshot_count(h5) - 1);
  EXPECT_EQ(long(snap.x_m.size()), res.particles);
  // the force history spans the whole run, before and after the restart, and so does its split
  ASSERT_FALSE(res.time_us.empty());
  ASSERT_EQ(res.tool_faces.size(), 3u);
  double fc_faces = 0;
  for (const auto& f : res.tool_faces) fc_faces += f.fc_n_per_mm;
  EXPECT_NEAR(fc_faces, res.fc_n_per_mm, 1e-9 * std::abs(res.fc_n_per_mm));
  EXPECT_LT(res.time_us.front(), 1.0);
  EXPECT_GT(res.fc_n_per_mm, 0);
  // a restart with another spec is refused
  auto other = s;
  other.feed_um = 120;
  EXPECT_THROW(run_orthogonal(other, r), sphcut::FailedPrecondition);
  std::filesystem::remove(h5);
  std::filesystem::remove(sphcut::io::xdmf_path_for(h5));
}

TEST(OrthogonalRun, ChipPictureColoursByTheChosenFieldAndRefusesAnUnknownOne) {
  auto s = tiny_spec();
  s.conduction = "auto";
  std::vector<sphcut::io::PngImage> pictures;
  for (const std::string field : {"eps_p", "temperature"}) {
    RunControl c;
    c.png_path = temp_path(field + ".png");
    c.png_field = field;
    run_orthogonal(s, c);
    pictures.push_back(sphcut::io::PngImage::read_png(c.png_path));
    std::filesystem::remove(c.png_path);
  }
  // Same particles, other colours: the temperature picture is not the strain picture again.
  ASSERT_EQ(pictures[0].width(), pictures[1].width());
  ASSERT_EQ(pictures[0].height(), pictures[1].height());
  long differing = 0;
  for (int y = 0; y < pictures[0].height(); ++y)
    for (int x = 0; x < pictures[0].width(); ++x) {
      const auto a = pictures[0].pixel(x, y), b = pictures[1].pixel(x, y);
      differing += a.r != b.r || a.g != b.g || a.b != b.b;
    }
  EXPECT_GT(differing, 1000);
  RunControl bad;
  bad.png_path = temp_path("bad.png");
  bad.png_field = "pressure";
  try {
    run_orthogonal(s, bad);
    FAIL();
  } catch (const sphcut::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "png_field");
    EXPECT_NE(std::string(e.what()).find("temperature"), std::string::npos);
  }
}

// A --restart file that is not a run file is bad input named by its path, without the HDF5
// library's text (it had been "H5File constructor: H5Fopen failed"); an HDF5 file without a run's
// settings is the same (it had been "not found"); a missing file is still not found.
TEST(OrthogonalRun, ARestartFileThatIsNoRunFileIsBadInputWithoutHdf5Text) {
  const std::string text = temp_path("not_hdf5.h5"), bare = temp_path("no_settings.h5");
  std::ofstream(text) << "root:x:0:0\n";
  { sphcut::io::ResultFile f(bare); }
  const std::vector<std::pair<std::string, std::string>> cases = {
      {text, "not a run file of sphcut ('" + text + "' cannot be read as HDF5)"},
      {bare, "not a run file of sphcut ('" + bare + "' holds no run settings)"}};
  for (const auto& [path, message] : cases) {
    RunControl c;
    c.restart_h5_path = path;
    try {
      validate(c);
      ADD_FAILURE() << path;
    } catch (const sphcut::InvalidArgument& e) {
      EXPECT_EQ(e.field(), "restart");
      EXPECT_EQ(e.message(), message);
    }
  }
  RunControl missing;
  missing.restart_h5_path = text + ".missing";
  EXPECT_THROW(validate(missing), sphcut::NotFound);
  for (const auto& p : {text, bare, bare.substr(0, bare.size() - 3) + ".xmf"}) std::filesystem::remove(p);
}

// The run reports its heat: plastic work warms the workpiece; with no heat source (Taylor-Quinney
// 0, no artificial-viscosity heating) every particle keeps the reference temperature exactly.
TEST(OrthogonalRun, ReportsTheHottestParticleAndTheMoltenShare) {
  auto s = tiny_spec();
  const auto heated = run_orthogonal(s);
  const auto& law = find_material("AA7075-T6");
  EXPECT_GT(heated.max_temperature_k, law.jc.tr_k + 20);
  EXPECT_GE(heated.molten_fraction, 0.0);
  EXPECT_LT(heated.molten_fraction, 0.1);
  Material cold = law;
  cold.taylor_quinney = 0;
  s.material_name.clear();
  s.custom_material = cold;
  s.solver.av_heating = false;
  const auto r = run_orthogonal(s);
  EXPECT_EQ(r.max_temperature_k, law.jc.tr_k);
  EXPECT_EQ(r.molten_fraction, 0.0);
}

// Thermally consistent velocity scaling heats with 1/K of the artificial viscosity's dissipation.
// With plastic heating, conduction and thermal softening off, the AV heat is the only source and
// does not act back on the mechanics, so the x10 run's temperature rise is exactly a tenth of the
// one with the scaling's heat correction off ("none").
TEST(OrthogonalRun, ConsistentVelocityScalingHeatsWithOneKthOfTheArtificialViscosity) {
  auto s = tiny_spec();
  s.velocity_scale = 10;
  Material law = find_material("AA7075-T6");
  law.taylor_quinney = 0;
  s.material_name.clear();
  s.custom_material = law;
  s.solver.thermal_softening = false;
  s.conduction = "off";
  const auto consistent = run_orthogonal(s);
  s.velocity_scale_thermal = "none";
  const auto full = run_orthogonal(s);
  EXPECT_DOUBLE_EQ(consistent.fc_n_per_mm, full.fc_n_per_mm);  // the heat does not reach the forces
  const double rise_full = full.max_temperature_k - law.jc.tr_k;
  EXPECT_GT(rise_full, 1.0);  // the AV does heat
  EXPECT_NEAR((consistent.max_temperature_k - law.jc.tr_k) / rise_full, 0.1, 1e-9);
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(consistent.settings_json)["derived"]["av_heating_fraction"].get<double>(),
                   0.1);
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(full.settings_json)["derived"]["av_heating_fraction"].get<double>(), 1.0);
}

// Mass scaling keeps rho c_p: the heavier particles hold 1/M of the specific heat, so a unit of
// plastic work heats as much as in the real material (with c_p kept, before session 24, the x16
// run's rise was ~1/16 of this one's and its forces 53-82 % high; core/study/README.md). With
// plastic heat alone the hottest particles agree (measured 429 / 438 K over Tr); the mechanics differ a
// little (a 4x longer step), so within 10 %, not to the bit. The AV heat, whose stress goes as
// rho_sim c0_sim = sqrt(M) rho c0, is taken at 1 / sqrt(M), times 1 / K under consistent velocity
// scaling.
TEST(OrthogonalRun, MassScalingKeepsTheHeatOfThePlasticWork) {
  auto s = tiny_spec();
  s.conduction = "off";
  s.solver.av_heating = false;
  const auto real = run_orthogonal(s);
  s.mass_scale = 16;
  const auto heavy = run_orthogonal(s);
  const double tr_k = find_material("AA7075-T6").jc.tr_k;
  const double rise = real.max_temperature_k - tr_k, heavy_rise = heavy.max_temperature_k - tr_k;
  std::printf(
      "hottest particle, plastic heat only: %.1f K over Tr unscaled, %.1f K at mass_scale 16 (%ld / %ld "
      "steps)\n",
      rise, heavy_rise, real.steps, heavy.steps);
  EXPECT_GT(rise, 20);
  EXPECT_NEAR(heavy_rise / rise, 1.0, 0.1);
  EXPECT_NEAR(double(real.steps) / double(heavy.steps), 4.0, 0.4);  // dt ~ sqrt(M)
  const auto derived = nlohmann::json::parse(heavy.settings_json)["derived"];
  EXPECT_DOUBLE_EQ(
      derived["simulated_density_kg_m3"].get<double>() * derived["simulated_cp_j_per_kg_k"].get<double>(),
      2810 * 960.0);
  s.solver.av_heating = true;
  EXPECT_DOUBLE_EQ(simulated_solver_options(s).av_heating_fraction, 0.25);
  s.velocity_scale = 10;
  EXPECT_DOUBLE_EQ(simulated_solver_options(s).av_heating_fraction, 0.025);
  s.velocity_scale_thermal = "none";
  EXPECT_DOUBLE_EQ(simulated_solver_options(s).av_heating_fraction, 0.25);
}

// The equation of state is the material's own unless the spec picks one: the Mie-Grueneisen EOS
// takes the library entry's Hugoniot constants, changes the resolved law and so the cache key
// (linear, the library's own, keeps it), and is refused by name for a custom law or a bad value.
TEST(OrthogonalRun, EosChoiceReachesTheLawAndIsValidatedByName) {
  auto s = coarse_spec();
  const std::string key = canonical_json(s);
  EXPECT_EQ(resolve_material(s).eos, EosKind::kLinear);
  s.eos = "linear";
  EXPECT_EQ(canonical_json(s), key);
  s.eos = "mie_gruneisen";
  EXPECT_NO_THROW(validate(s));
  const Material mg = resolve_material(s);
  EXPECT_EQ(mg.eos, EosKind::kMieGruneisen);
  EXPECT_EQ(mg.mg_s, find_material(s.material_name).mg_s);
  EXPECT_NE(canonical_json(s), key);
  EXPECT_NE(canonical_json(s).find("\"eos\":\"mie_gruneisen\""), std::string::npos);
  auto refused = [](const OrthogonalSpec& spec, const std::string& why) {
    try {
      validate(spec);
      ADD_FAILURE() << "accepted eos '" << spec.eos << "'";
    } catch (const sphcut::InvalidArgument& e) {
      EXPECT_EQ(e.field(), "eos");
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  s.eos = "ideal_gas";
  refused(s, "'linear' or 'mie_gruneisen'");
  // A custom law runs it with the constants it gives (here the library entry's, so the same law)
  // and is refused without them, whether the spec or the law itself asks for it.
  s.eos = "mie_gruneisen";
  const std::string library_key = canonical_json(s);
  s.custom_material = find_material(s.material_name);
  s.material_name.clear();
  EXPECT_NO_THROW(validate(s));
  EXPECT_EQ(resolve_material(s).mg_gamma0, find_material("AA7075-T6").mg_gamma0);
  s.custom_material->hugoniot_given = false;
  refused(s, "custom law carries them only when it gives them");
  s.eos.clear();
  s.custom_material->eos = EosKind::kMieGruneisen;
  refused(s, "--hugoniot-s and --gruneisen-gamma0");
  s.custom_material->eos = EosKind::kLinear;
  EXPECT_NO_THROW(validate(s));  // linear needs no Hugoniot constants
  EXPECT_NE(library_key, canonical_json(s));
}

// The step budget: minimum_steps() bounds a run's steps from below (the time step only shrinks),
// validate() refuses a cut that cannot finish within max_steps, and a run that outgrows its
// budget stops with its state saved, so a restart with a larger budget finishes it.
TEST(OrthogonalRun, StepBudgetRefusesACutItCannotFinishAndStopsARunThatOutgrowsIt) {
  auto s = tiny_spec();
  s.speed_m_per_s = 100;  // ~1.5e3 steps
  s.contact = "penalty";
  const double need = minimum_steps(s);
  ASSERT_GT(need, 1000);
  const auto full = run_orthogonal(s);
  EXPECT_GE(double(full.steps), need);
  EXPECT_LT(double(full.steps), 1.1 * need);  // the t = 0 step is close to the run's at 100 m/s
  EXPECT_EQ(nlohmann::json::parse(full.settings_json)["derived"]["minimum_steps"].get<double>(), need);

  auto small = s;
  small.max_steps = long(need) - 1;
  try {
    validate(small);
    ADD_FAILURE() << "a budget under the cut's minimum was accepted";
  } catch (const sphcut::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "max_steps");
    EXPECT_NE(std::string(e.what()).find("raise speed_m_per_s, velocity_scale or mass_scale"),
              std::string::npos)
        << e.what();
  }
  small.max_steps = 0;
  EXPECT_THROW(validate(small), sphcut::InvalidArgument);
  // A slow speed is refused at once (it would need ~1e9 steps), not run for days.
  auto slow = s;
  slow.speed_m_per_s = 1e-4;
  try {  // the message names the speed that made the count, not only the budget
    validate(slow);
    ADD_FAILURE() << "a cut at 1e-4 m/s was accepted";
  } catch (const sphcut::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "max_steps");
    EXPECT_NE(e.message().find("steps at speed_m_per_s 0.0001 "), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("over the max_steps budget of 20000000"), std::string::npos) << e.message();
  }
  slow.speed_m_per_s = 1e-300;
  EXPECT_THROW(validate(slow), sphcut::InvalidArgument);

  // A budget the estimate passes but the run outgrows: stopped, state saved, restartable.
  ASSERT_GT(double(full.steps), need + 2);
  auto tight = s;
  tight.max_steps = long(need) + 2;
  const std::string h5 = temp_path("budget.h5");
  RunControl c;
  c.out_h5_path = h5;
  c.snapshots = 4;
  EXPECT_THROW(run_orthogonal(tight, c), sphcut::BudgetExhausted);
  const std::size_t saved = sphcut::io::snapshot_count(h5);
  ASSERT_GE(saved, 2u);
  const auto last = sphcut::io::read_snapshot(h5, saved - 1);
  const double end_us = nlohmann::json::parse(full.settings_json)["derived"]["end_time_us"].get<double>();
  EXPECT_LT(last.time_s * 1e6, end_us);  // stopped inside the cut, near its end
  EXPECT_GT(last.time_s * 1e6, 0.9 * end_us);
  RunControl r = c;
  r.restart_h5_path = h5;
  // The same budget again is refused before anything is appended to the file.
  EXPECT_THROW(run_orthogonal(tight, r), sphcut::InvalidArgument);
  EXPECT_EQ(sphcut::io::snapshot_count(h5), saved);
  const auto res = run_orthogonal(s, r);  // the default budget: max_steps is not part of the spec's identity
  EXPECT_GT(res.steps, tight.max_steps);  // it went on from the budget's step
  EXPECT_GT(sphcut::io::snapshot_count(h5), saved);
  EXPECT_NEAR(res.cut_length_run_mm, full.cut_length_run_mm, 1e-3);  // to the end of the cut (within a step)
  EXPECT_LT(res.time_us.front(), 1.0);  // the force history spans the run before the stop too
  EXPECT_GT(res.fc_n_per_mm, 0);
  std::filesystem::remove(h5);
  std::filesystem::remove(sphcut::io::xdmf_path_for(h5));
}

// An output that cannot be written fails before the run, not after it.
TEST(OrthogonalRun, UnwritablePictureFailsBeforeTheRunStarts) {
  const std::string h5 = temp_path("never.h5");
  RunControl c;
  c.out_h5_path = h5;
  c.png_path = "/nonexistent-sphcut-dir/chip.png";
  try {
    run_orthogonal(tiny_spec(), c);
    ADD_FAILURE() << "an unwritable PNG path was accepted";
  } catch (const sphcut::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "png");
    EXPECT_NE(std::string(e.what()).find("/nonexistent-sphcut-dir/chip.png"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(h5));  // refused before the run file was opened
}

// The solver checks the simulated law (density x mass_scale, conductivity x velocity_scale): the
// material bounds leave room for every scaling the spec allows, on every library entry.
TEST(OrthogonalRun, TheMaterialBoundsAdmitEveryAllowedScaling) {
  for (const Material& m : material_library()) {
    auto s = tiny_spec();
    s.material_name = m.name;
    s.mass_scale = 1e4;
    s.velocity_scale = 100;
    EXPECT_NO_THROW(validate(s)) << m.name;
    EXPECT_NO_THROW(validate(simulated_material(s))) << m.name;
  }
}
