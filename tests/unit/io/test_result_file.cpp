// ResultFile: exact HDF5 round trips, and an XDMF sidecar whose every data item points at an
// existing dataset of the stated dimensions.
#include <H5Cpp.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/common/error.hpp"
#include "core/io/result_file.hpp"
#include "io_test_paths.hpp"
#include "mini_xml.hpp"

namespace sphcut::io {
namespace {

std::vector<double> ramp(std::size_t n, double a, double b) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = a + b * std::sin(0.37 * i + a);  // non-trivial bits
  return v;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::size_t> parse_dims(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::size_t> d;
  for (std::size_t v; in >> v;) d.push_back(v);
  return d;
}

// Opens "file.h5:/a/b" relative to the sidecar's directory and returns the dataset's dimensions.
std::vector<std::size_t> dataset_dims(const std::filesystem::path& dir, const std::string& ref) {
  const auto colon = ref.find(':');
  EXPECT_NE(colon, std::string::npos) << ref;
  H5::H5File f((dir / ref.substr(0, colon)).string(), H5F_ACC_RDONLY);
  H5::DataSpace space = f.openDataSet(ref.substr(colon + 1)).getSpace();
  std::vector<hsize_t> dims(static_cast<std::size_t>(space.getSimpleExtentNdims()));
  space.getSimpleExtentDims(dims.data());
  return {dims.begin(), dims.end()};
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \n\t"), e = s.find_last_not_of(" \n\t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

TEST(ResultFile, SettingsAndSeriesRoundTripExactly) {
  const std::string path = test::output_path("series.h5");
  const std::string json = "{\"feed_um\": 40, \"note\": \"rake 20\u00b0\\nline two\"}";
  const std::vector<double> t = ramp(50, 0.0, 1e-6), fc = ramp(50, 1.0, 123.456), ft = ramp(50, -3.0, 1e-300);
  {
    ResultFile f(path);
    f.write_settings_json("{}");
    f.write_settings_json(json);  // replaces
    f.write_time_series("forces", {"time_s", "fc_n_per_mm", "ft_n_per_mm"}, {t, fc, ft});
    f.write_time_series("energy", {"time_s"}, {{}});
  }
  EXPECT_EQ(read_settings_json(path), json);
  const TimeSeries ts = read_time_series(path, "forces");
  EXPECT_EQ(ts.column_names, (std::vector<std::string>{"time_s", "fc_n_per_mm", "ft_n_per_mm"}));
  EXPECT_EQ(ts.columns.at("time_s"), t);
  EXPECT_EQ(ts.columns.at("fc_n_per_mm"), fc);
  EXPECT_EQ(ts.columns.at("ft_n_per_mm"), ft);
  EXPECT_TRUE(read_time_series(path, "energy").columns.at("time_s").empty());
  EXPECT_EQ(time_series_names(path), (std::vector<std::string>{"energy", "forces"}));
  EXPECT_THROW(read_time_series(path, "missing"), NotFound);
}

TEST(ResultFile, RewritingAGrowingSeriesDoesNotBloatTheFile) {
  // A run rewrites its whole force history at each of many checkpoints, some after a restart
  // (a new session on the file, where HDF5 no longer knows the space it freed before).
  const std::string path = test::output_path("growing.h5");
  std::vector<double> t, fc;
  { ResultFile f(path); }
  for (int session = 0; session < 10; ++session) {
    ResultFile f(path, OpenMode::kAppend);
    for (int checkpoint = 0; checkpoint < 5; ++checkpoint) {
      for (int i = 0; i < 2000; ++i) t.push_back(t.size() * 1e-3), fc.push_back(std::sin(0.01 * t.size()));
      f.write_time_series("forces", {"time_us", "fc_n_per_mm"}, {t, fc});
    }
    f.write_time_series("forces", {"time_us", "fc_n_per_mm"}, {t, fc});  // same length again
  }
  const TimeSeries ts = read_time_series(path, "forces");
  EXPECT_EQ(ts.columns.at("time_us"), t);
  EXPECT_EQ(ts.columns.at("fc_n_per_mm"), fc);
  const double payload = 2.0 * t.size() * sizeof(double);  // 1.6 MB
  EXPECT_LT(static_cast<double>(std::filesystem::file_size(path)), 1.3 * payload);
  {
    ResultFile f(path, OpenMode::kAppend);
    f.write_time_series("forces", {"time_us"}, {{1.0, 2.0}});  // other columns: replaced
  }
  EXPECT_EQ(read_time_series(path, "forces").column_names, std::vector<std::string>{"time_us"});
  EXPECT_EQ(read_time_series(path, "forces").columns.at("time_us"), (std::vector<double>{1.0, 2.0}));
}

TEST(ResultFile, SnapshotsRoundTripExactlyIncludingLargeCompressedOnes) {
  const std::string path = test::output_path("snaps.h5");
  const std::size_t n0 = 7, n1 = 20000;  // the second is chunked and deflated
  {
    ResultFile f(path);
    f.append_snapshot(0.0, ramp(n0, 1, 1e-3), ramp(n0, 2, 1e-3), {{"vm_pa", ramp(n0, 3, 4e8)}});
    f.append_snapshot(2.5e-6, ramp(n1, 4, 1e-3), ramp(n1, 5, 1e-3),
                      {{"vm_pa", ramp(n1, 6, 4e8)}, {"kind", std::vector<double>(n1, 2.0)}});
    EXPECT_EQ(f.snapshot_count(), 2u);
  }
  ASSERT_EQ(snapshot_count(path), 2u);
  EXPECT_EQ(snapshot_times_s(path), (std::vector<double>{0.0, 2.5e-6}));
  const Snapshot s0 = read_snapshot(path, 0), s1 = read_snapshot(path, 1);
  EXPECT_EQ(s0.time_s, 0.0);
  EXPECT_EQ(s0.x_m, ramp(n0, 1, 1e-3));
  EXPECT_EQ(s0.y_m, ramp(n0, 2, 1e-3));
  ASSERT_EQ(s0.fields.size(), 1u);
  EXPECT_EQ(s0.fields.at("vm_pa"), ramp(n0, 3, 4e8));
  EXPECT_EQ(s1.time_s, 2.5e-6);
  EXPECT_EQ(s1.x_m, ramp(n1, 4, 1e-3));
  EXPECT_EQ(s1.fields.at("vm_pa"), ramp(n1, 6, 4e8));
  EXPECT_EQ(s1.fields.at("kind"), std::vector<double>(n1, 2.0));
  EXPECT_THROW(read_snapshot(path, 2), NotFound);
}

TEST(ResultFile, DeflateShrinksRedundantDataAndStaysExact) {
  // Particle kinds and untouched fields are highly redundant: compression must pay off there.
  const std::size_t n = 50000;
  std::vector<double> kind(n, 0.0), x = ramp(n, 1, 1e-3);
  for (std::size_t i = 0; i < n; i += 7) kind[i] = 2.0;
  std::uintmax_t bytes[2] = {};
  for (int level : {0, 1}) {
    const std::string path = test::output_path("deflate" + std::to_string(level) + ".h5");
    {
      ResultFile f(path, OpenMode::kTruncate, level);
      f.append_snapshot(0.0, x, x, {{"kind", kind}, {"zero", std::vector<double>(n, 0.0)}});
    }
    bytes[level] = std::filesystem::file_size(path);
    const Snapshot s = read_snapshot(path, 0);
    EXPECT_EQ(s.fields.at("kind"), kind);
    EXPECT_EQ(s.x_m, x);
  }
  EXPECT_LT(bytes[1], bytes[0] * 3 / 4) << bytes[1] << " vs " << bytes[0];
  EXPECT_THROW(ResultFile(test::output_path("deflate_bad.h5"), OpenMode::kTruncate, 10), InvalidArgument);
}

TEST(ResultFile, XdmfSidecarParsesAndPointsAtExistingDatasets) {
  const std::string path = test::output_path("xdmf_run.h5");
  const std::vector<std::size_t> sizes{5, 5, 9};
  const std::vector<double> times{0.0, 1.0 / 3.0 * 1e-6, 7e-6};
  {
    ResultFile f(path);
    for (std::size_t k = 0; k < sizes.size(); ++k)
      f.append_snapshot(times[k], ramp(sizes[k], k, 1.0), ramp(sizes[k], k + 1, 1.0),
                        {{"vm_pa", ramp(sizes[k], 0, 1.0)}, {"eps_p", ramp(sizes[k], 1, 1.0)}});
    f.flush();
    EXPECT_EQ(f.xdmf_path(), test::output_path("xdmf_run.xmf"));
  }
  const std::filesystem::path xmf = test::output_path("xdmf_run.xmf");
  const auto root = test::MiniXml::parse(slurp(xmf.string()));
  ASSERT_EQ(root->name, "Xdmf");
  const auto& collection = root->one("Domain").one("Grid");
  EXPECT_EQ(collection.attributes.at("GridType"), "Collection");
  EXPECT_EQ(collection.attributes.at("CollectionType"), "Temporal");
  const auto grids = collection.all("Grid");
  ASSERT_EQ(grids.size(), sizes.size());
  for (std::size_t k = 0; k < grids.size(); ++k) {
    const auto& g = *grids[k];
    const std::size_t n = sizes[k];
    EXPECT_EQ(std::stod(g.one("Time").attributes.at("Value")), times[k]);  // full precision
    const auto& topo = g.one("Topology");
    EXPECT_EQ(topo.attributes.at("TopologyType"), "Polyvertex");
    EXPECT_EQ(topo.attributes.at("NumberOfElements"), std::to_string(n));
    EXPECT_EQ(dataset_dims(xmf.parent_path(), trim(topo.one("DataItem").text)), std::vector<std::size_t>{n});
    const auto& geo = g.one("Geometry");
    EXPECT_EQ(geo.attributes.at("GeometryType"), "XY");
    const auto& gi = geo.one("DataItem");
    EXPECT_EQ(gi.attributes.at("Format"), "HDF");
    EXPECT_EQ(parse_dims(gi.attributes.at("Dimensions")), (std::vector<std::size_t>{n, 2}));
    EXPECT_EQ(dataset_dims(xmf.parent_path(), trim(gi.text)), (std::vector<std::size_t>{n, 2}));
    const auto attrs = g.all("Attribute");
    ASSERT_EQ(attrs.size(), 2u);
    for (const auto* a : attrs) {
      EXPECT_TRUE(a->attributes.at("Name") == "vm_pa" || a->attributes.at("Name") == "eps_p");
      EXPECT_EQ(a->attributes.at("Center"), "Node");
      const auto& di = a->one("DataItem");
      EXPECT_EQ(parse_dims(di.attributes.at("Dimensions")), std::vector<std::size_t>{n});
      EXPECT_EQ(dataset_dims(xmf.parent_path(), trim(di.text)), std::vector<std::size_t>{n});
    }
  }
  // The xy geometry interleaves x and y exactly.
  H5::H5File h5(path, H5F_ACC_RDONLY);
  std::vector<double> xy(2 * 9);
  h5.openDataSet("/snapshots/2/xy").read(xy.data(), H5::PredType::NATIVE_DOUBLE);
  const auto s2 = read_snapshot(path, 2);
  for (std::size_t i = 0; i < 9; ++i) {
    EXPECT_EQ(xy[2 * i], s2.x_m[i]);
    EXPECT_EQ(xy[2 * i + 1], s2.y_m[i]);
  }
}

TEST(ResultFile, AppendModeContinuesNumberingForRestart) {
  const std::string path = test::output_path("restart.h5");
  {
    ResultFile f(path);
    f.write_settings_json("{\"a\":1}");
    f.append_snapshot(1e-6, {0, 1}, {0, 0}, {{"p_pa", {1, 2}}});
    f.append_snapshot(2e-6, {0, 1}, {0, 1}, {{"p_pa", {3, 4}}});
  }
  const Snapshot last = read_snapshot(path, snapshot_count(path) - 1);
  {
    ResultFile f(path, OpenMode::kAppend);
    EXPECT_EQ(f.snapshot_count(), 2u);
    f.append_snapshot(3e-6, last.x_m, last.y_m, {{"p_pa", {5, 6}}});
  }
  EXPECT_EQ(snapshot_count(path), 3u);
  EXPECT_EQ(read_snapshot(path, 2).fields.at("p_pa"), (std::vector<double>{5, 6}));
  EXPECT_EQ(read_settings_json(path), "{\"a\":1}");
  const auto root = test::MiniXml::parse(slurp(test::output_path("restart.xmf")));
  EXPECT_EQ(root->one("Domain").one("Grid").all("Grid").size(), 3u);
}

TEST(ResultFile, ReadersSeeFlushedSnapshotsWhileTheWriterIsOpen) {
  // A server answering "how far is this job" reads the file its worker thread is still writing.
  const std::string path = test::output_path("live.h5");
  ResultFile f(path);
  f.append_snapshot(1.0, {0, 1, 2}, {0, 0, 0}, {{"v", {1, 2, 3}}});
  f.flush();
  EXPECT_EQ(snapshot_count(path), 1u);
  f.append_snapshot(2.0, {0, 1, 2}, {0, 0, 0}, {{"v", {4, 5, 6}}});
  f.flush();
  EXPECT_EQ(read_snapshot(path, 1).fields.at("v"), (std::vector<double>{4, 5, 6}));
}

TEST(ResultFile, BadInputNamesTheField) {
  ResultFile f(test::output_path("bad.h5"));
  auto field_of = [](auto&& fn) {
    try {
      fn();
    } catch (const InvalidArgument& e) {
      return e.field();
    }
    return std::string("<no throw>");
  };
  EXPECT_EQ(field_of([&] { f.append_snapshot(0, {0, 1}, {0}, {}); }), "y_m");
  EXPECT_EQ(field_of([&] { f.append_snapshot(0, {0}, {0}, {{"vm", {1, 2}}}); }), "fields");
  EXPECT_EQ(field_of([&] { f.append_snapshot(0, {0}, {0}, {{"xy", {1}}}); }), "fields");
  EXPECT_EQ(field_of([&] { f.append_snapshot(NAN, {0}, {0}, {}); }), "time_s");
  EXPECT_EQ(field_of([&] { f.write_time_series("a/b", {"t"}, {{1}}); }), "name");
  EXPECT_EQ(field_of([&] { f.write_time_series("s", {"t", "u"}, {{1}, {1, 2}}); }), "columns");
  EXPECT_EQ(field_of([&] { f.write_time_series("s", {"t"}, {{1}, {2}}); }), "columns");
  EXPECT_EQ(f.snapshot_count(), 0u);  // failed appends leave nothing behind
}

TEST(ResultFile, MissingThingsAreNotFound) {
  EXPECT_THROW(snapshot_count(test::output_path("does_not_exist.h5")), NotFound);
  const std::string path = test::output_path("empty.h5");
  { ResultFile f(path); }
  EXPECT_EQ(snapshot_count(path), 0u);
  EXPECT_THROW(read_settings_json(path), NotFound);
  EXPECT_THROW(ResultFile(test::output_path("nodir/x/y.h5")), std::runtime_error);
  std::ofstream(test::output_path("not_h5.h5")) << "hello";
  EXPECT_THROW(snapshot_count(test::output_path("not_h5.h5")), std::runtime_error);
}

TEST(ResultFile, TwoThreadsWritingTwoFilesDoNotInterfere) {
  auto job = [](const std::string& name, double scale) {
    ResultFile f(test::output_path(name));
    for (int k = 0; k < 20; ++k)
      f.append_snapshot(k, ramp(200, k, scale), ramp(200, k, 1), {{"v", ramp(200, 0, k)}});
  };
  std::thread a(job, "thread_a.h5", 1.0), b(job, "thread_b.h5", 2.0);
  a.join();
  b.join();
  EXPECT_EQ(snapshot_count(test::output_path("thread_a.h5")), 20u);
  EXPECT_EQ(read_snapshot(test::output_path("thread_b.h5"), 19).x_m, ramp(200, 19, 2.0));
}

}  // namespace
}  // namespace sphcut::io
