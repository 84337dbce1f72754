// Readers of ResultFile files (restart, post-processing, tests).
#include <filesystem>
#include <sstream>

#include "core/common/error.hpp"
#include "core/io/hdf5_util.hpp"
#include "core/io/result_file.hpp"

namespace sphcut::io {
namespace {

// Opens read-only under the HDF5 lock; `fn(file)` runs with the lock held.
template <class Fn>
auto with_file(const std::string& path, Fn fn) {
  if (!std::filesystem::exists(path)) throw NotFound("result file '" + path + "' does not exist");
  std::lock_guard lock(detail::hdf5_mutex());
  detail::quiet_hdf5();
  try {
    H5::H5File file(path, H5F_ACC_RDONLY);
    return fn(file);
  } catch (const H5::Exception& e) {
    detail::throw_h5(e, path, "cannot read");
  }
}

std::size_t count_in(const H5::H5File& f) {
  return detail::has_link(f, "snapshots") ? f.openGroup("/snapshots").getNumObjs() : 0;
}

}  // namespace

std::size_t snapshot_count(const std::string& path) {
  return with_file(path, [](H5::H5File& f) { return count_in(f); });
}

Snapshot read_snapshot(const std::string& path, std::size_t index) {
  return with_file(path, [&](H5::H5File& f) {
    const std::size_t n = count_in(f);
    if (index >= n)
      throw NotFound("snapshot " + std::to_string(index) + " not in '" + path + "' (it has " +
                     std::to_string(n) + ")");
    H5::Group g = f.openGroup("/snapshots/" + std::to_string(index));
    Snapshot s;
    s.time_s = detail::read_double_attribute(g, "time_s");
    s.x_m = detail::read_doubles(g, "x");
    s.y_m = detail::read_doubles(g, "y");
    for (const auto& m : detail::member_names(g))
      if (m != "x" && m != "y" && m != "xy") s.fields[m] = detail::read_doubles(g, m);
    return s;
  });
}

std::vector<double> snapshot_times_s(const std::string& path) {
  return with_file(path, [](H5::H5File& f) {
    std::vector<double> t(count_in(f));
    for (std::size_t k = 0; k < t.size(); ++k)
      t[k] = detail::read_double_attribute(f.openGroup("/snapshots/" + std::to_string(k)), "time_s");
    return t;
  });
}

std::string read_settings_json(const std::string& path) {
  return with_file(path, [&](H5::H5File& f) {
    if (!detail::has_link(f, "settings") || !f.openGroup("/settings").attrExists("json"))
      throw NotFound("no settings in '" + path + "'");
    return detail::read_string_attribute(f.openGroup("/settings"), "json");
  });
}

TimeSeries read_time_series(const std::string& path, const std::string& name) {
  return with_file(path, [&](H5::H5File& f) {
    if (!detail::has_link(f, "series") || !detail::has_link(f.openGroup("/series"), name))
      throw NotFound("no series '" + name + "' in '" + path + "'");
    H5::Group g = f.openGroup("/series/" + name);
    TimeSeries ts;
    std::istringstream names(detail::read_string_attribute(g, "columns"));
    for (std::string col; std::getline(names, col);) {
      ts.column_names.push_back(col);
      ts.columns[col] = detail::read_doubles(g, col);
    }
    return ts;
  });
}

std::vector<std::string> time_series_names(const std::string& path) {
  return with_file(path, [](H5::H5File& f) {
    return detail::has_link(f, "series") ? detail::member_names(f.openGroup("/series"))
                                         : std::vector<std::string>{};
  });
}

}  // namespace sphcut::io
