// ResultFile writer: the HDF5 layout documented in result_file.hpp plus the XDMF sidecar.
#include "core/io/result_file.hpp"

#include <filesystem>
#include <set>

#include "core/common/error.hpp"
#include "core/io/hdf5_util.hpp"
#include "core/io/xdmf_writer.hpp"

namespace sphcut::io {

namespace {
constexpr const char* kFormat = "sphcut-result-1";

void require_name(const std::string& field, const std::string& name) {
  if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..")
    throw InvalidArgument(field, "'" + name + "' must be a non-empty name without '/'");
}

std::string topology_name(std::size_t n) { return "polyvertex_" + std::to_string(n); }
}  // namespace

std::string xdmf_path_for(const std::string& h5_path) {
  std::filesystem::path p(h5_path);
  if (p.extension() == ".h5" || p.extension() == ".hdf5") p.replace_extension();
  return p.string() + ".xmf";
}

struct ResultFile::Impl {
  std::string path, xmf_path, h5_name;
  std::unique_ptr<H5::H5File> file_ptr;  // H5File is not assignable without warnings
  H5::H5File& file() { return *file_ptr; }
  std::vector<XdmfSnapshotRef> snapshots;
  int deflate_level = 1;
  std::set<std::size_t> topologies;  // sizes with a /topology/polyvertex_<N> dataset

  // Rebuilds the sidecar's view of a file opened for appending.
  void scan_existing() {
    H5::Group snaps = file().openGroup("/snapshots");
    const std::size_t n = snaps.getNumObjs();
    for (std::size_t k = 0; k < n; ++k) {
      const std::string name = std::to_string(k);
      if (!detail::has_link(snaps, name))
        throw std::runtime_error("result file '" + path + "': snapshot " + name + " missing");
      H5::Group g = snaps.openGroup(name);
      XdmfSnapshotRef ref;
      ref.time_s = detail::read_double_attribute(g, "time_s");
      ref.points = detail::dataset_rows(g, "x");
      ref.group = "/snapshots/" + name;
      ref.connectivity_dataset = "/topology/" + topology_name(ref.points);
      for (const auto& m : detail::member_names(g))
        if (m != "x" && m != "y" && m != "xy") ref.fields.push_back(m);
      snapshots.push_back(std::move(ref));
    }
    H5::Group topo = file().openGroup("/topology");
    for (const auto& s : snapshots)
      if (detail::has_link(topo, topology_name(s.points))) topologies.insert(s.points);
  }
};

ResultFile::ResultFile(const std::string& path, OpenMode mode, int deflate_level)
    : impl_(std::make_unique<Impl>()) {
  require_in_range("deflate_level", deflate_level, 0, 9);
  impl_->deflate_level = deflate_level;
  impl_->path = path;
  impl_->xmf_path = xdmf_path_for(path);
  impl_->h5_name = std::filesystem::path(path).filename().string();
  std::lock_guard lock(detail::hdf5_mutex());
  detail::quiet_hdf5();
  try {
    if (mode == OpenMode::kAppend) {
      if (!std::filesystem::exists(path)) throw NotFound("result file '" + path + "' does not exist");
      impl_->file_ptr = std::make_unique<H5::H5File>(path, H5F_ACC_RDWR);
      if (!impl_->file().attrExists("format") ||
          detail::read_string_attribute(impl_->file(), "format") != kFormat)
        throw std::runtime_error("'" + path + "' is not a sphcut result file");
      impl_->scan_existing();
    } else {
      impl_->file_ptr = std::make_unique<H5::H5File>(path, H5F_ACC_TRUNC);
      detail::write_string_attribute(impl_->file(), "format", kFormat);
      for (const char* g : {"/settings", "/series", "/snapshots", "/topology"}) impl_->file().createGroup(g);
    }
  } catch (const H5::Exception& e) {
    detail::throw_h5(e, path, mode == OpenMode::kAppend ? "cannot open" : "cannot create");
  }
  write_xdmf(impl_->xmf_path, impl_->h5_name, impl_->snapshots);
}

ResultFile::~ResultFile() {
  try {
    flush();
  } catch (...) {
    // A destructor must not throw; callers who care call flush() themselves.
  }
}

void ResultFile::write_settings_json(const std::string& json) {
  std::lock_guard lock(detail::hdf5_mutex());
  try {
    H5::Group g = impl_->file().openGroup("/settings");
    detail::write_string_attribute(g, "json", json);
  } catch (const H5::Exception& e) {
    detail::throw_h5(e, impl_->path, "cannot write settings to");
  }
}

void ResultFile::write_time_series(const std::string& name, const std::vector<std::string>& column_names,
                                   const std::vector<std::vector<double>>& columns) {
  require_name("name", name);
  if (columns.size() != column_names.size())
    throw InvalidArgument("columns", std::to_string(columns.size()) + " columns for " +
                                         std::to_string(column_names.size()) + " column names");
  std::set<std::string> seen;
  std::string joined;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    require_name("column_names", column_names[i]);
    if (!seen.insert(column_names[i]).second)
      throw InvalidArgument("column_names", "'" + column_names[i] + "' appears twice");
    if (columns[i].size() != columns[0].size())
      throw InvalidArgument("columns", "column '" + column_names[i] + "' has " +
                                           std::to_string(columns[i].size()) + " values, '" +
                                           column_names[0] + "' has " + std::to_string(columns[0].size()));
    joined += (i ? "\n" : "") + column_names[i];
  }
  std::lock_guard lock(detail::hdf5_mutex());
  try {
    // Runs rewrite their growing histories at every checkpoint: same columns -> resize in place.
    H5::Group series = impl_->file().openGroup("/series");
    const bool same = detail::has_link(series, name) &&
                      detail::read_string_attribute(series.openGroup(name), "columns") == joined;
    if (!same && detail::has_link(series, name)) series.unlink(name);
    H5::Group g = same ? series.openGroup(name) : series.createGroup(name);
    if (!same) detail::write_string_attribute(g, "columns", joined);
    for (std::size_t i = 0; i < columns.size(); ++i)
      detail::write_growable_doubles(g, column_names[i], columns[i]);
  } catch (const H5::Exception& e) {
    detail::throw_h5(e, impl_->path, "cannot write series '" + name + "' to");
  }
}

void ResultFile::append_snapshot(double time_s, const std::vector<double>& x_m,
                                 const std::vector<double>& y_m,
                                 const std::vector<std::pair<std::string, std::vector<double>>>& fields) {
  require_finite("time_s", time_s);
  const std::size_t n = x_m.size();
  if (y_m.size() != n)
    throw InvalidArgument("y_m",
                          "has " + std::to_string(y_m.size()) + " values, x_m has " + std::to_string(n));
  std::set<std::string> seen;
  for (const auto& [fname, values] : fields) {
    require_name("fields", fname);
    if (fname == "x" || fname == "y" || fname == "xy" || !seen.insert(fname).second)
      throw InvalidArgument("fields", "'" + fname + "' is reserved or appears twice");
    if (values.size() != n)
      throw InvalidArgument("fields", "'" + fname + "' has " + std::to_string(values.size()) +
                                          " values for " + std::to_string(n) + " points");
  }
  std::vector<double> xy(2 * n);
  for (std::size_t i = 0; i < n; ++i) xy[2 * i] = x_m[i], xy[2 * i + 1] = y_m[i];

  std::lock_guard lock(detail::hdf5_mutex());
  const std::string k = std::to_string(impl_->snapshots.size());
  XdmfSnapshotRef ref{time_s, n, "/snapshots/" + k, "/topology/" + topology_name(n), {}};
  try {
    H5::Group g = impl_->file().openGroup("/snapshots").createGroup(k);
    detail::write_double_attribute(g, "time_s", time_s);
    detail::write_doubles(g, "x", x_m.data(), n, 1, impl_->deflate_level);
    detail::write_doubles(g, "y", y_m.data(), n, 1, impl_->deflate_level);
    detail::write_doubles(g, "xy", xy.data(), n, 2, impl_->deflate_level);
    for (const auto& [fname, values] : fields) {
      detail::write_doubles(g, fname, values.data(), n, 1, impl_->deflate_level);
      ref.fields.push_back(fname);
    }
    if (impl_->topologies.insert(n).second) {
      H5::Group topo = impl_->file().openGroup("/topology");
      detail::write_iota_int32(topo, topology_name(n), n, impl_->deflate_level);
    }
  } catch (const H5::Exception& e) {
    detail::throw_h5(e, impl_->path, "cannot append snapshot " + k + " to");
  }
  impl_->snapshots.push_back(std::move(ref));
}

void ResultFile::flush() {
  write_xdmf(impl_->xmf_path, impl_->h5_name, impl_->snapshots);
  std::lock_guard lock(detail::hdf5_mutex());
  try {
    impl_->file().flush(H5F_SCOPE_GLOBAL);
  } catch (const H5::Exception& e) {
    detail::throw_h5(e, impl_->path, "cannot flush");
  }
}

std::size_t ResultFile::snapshot_count() const { return impl_->snapshots.size(); }
const std::string& ResultFile::path() const { return impl_->path; }
const std::string& ResultFile::xdmf_path() const { return impl_->xmf_path; }

}  // namespace sphcut::io
