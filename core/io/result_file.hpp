#pragma once
// One HDF5 file per run plus an XDMF sidecar. Generic: it knows nothing of SPH.
// Layout:
//   /                 attribute "format" = "sphcut-result-1"
//   /settings         attribute "json" (UTF-8 string)
//   /series/<name>/<column>       1-D double datasets of equal length; group attribute "columns"
//                                 lists the column names in order, one per line
//   /snapshots/<k>/{x, y, xy, <field>...}   k = 0, 1, ...; x, y, fields length N, xy is N x 2
//                                 (XDMF geometry); group attribute "time_s"
//   /topology/polyvertex_<N>      int32 0..N-1 shared by all snapshots of N points
// Sidecar: <path without .h5>.xmf, a Temporal collection that ParaView opens as a time series.
// All HDF5 access is serialised by one process-wide lock, so different jobs may write different
// files from different threads; one ResultFile object must not be used by two threads at once.
#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace sphcut::io {

/// Whether ResultFile starts afresh or continues an existing file (restart from a checkpoint).
enum class OpenMode { kTruncate, kAppend };

class ResultFile {
 public:
  /// Creates/truncates `path` (kTruncate) or opens it to add snapshots (kAppend; the file must be a
  /// ResultFile, else std::runtime_error). Writes the (possibly empty) XDMF sidecar at once.
  /// `deflate_level` 0..9 (InvalidArgument "deflate_level"): 0 stores raw arrays; 1 (default) saves
  /// 40 % or more of the space for ~20x the write time (~0.2 s for 50 000 points x 15 fields).
  /// Throws std::runtime_error naming the path when the file cannot be created or opened.
  explicit ResultFile(const std::string& path, OpenMode mode = OpenMode::kTruncate, int deflate_level = 1);
  /// Flushes (sidecar and HDF5); errors at this point are swallowed: call flush() to see them.
  ~ResultFile();
  ResultFile(const ResultFile&) = delete;
  ResultFile& operator=(const ResultFile&) = delete;

  /// Stores the run's settings as /settings attribute "json" (replacing an earlier value).
  void write_settings_json(const std::string& json);
  /// Stores /series/<name>/<column>; columns must match column_names in count and share one length
  /// (InvalidArgument "columns"); names must be non-empty without '/' (InvalidArgument "name" /
  /// "column_names"). Writing a name again replaces that series; with the same columns it is resized
  /// in place, so rewriting a growing history at every checkpoint does not bloat the file.
  void write_time_series(const std::string& name, const std::vector<std::string>& column_names,
                         const std::vector<std::vector<double>>& columns);
  /// Appends snapshot k = snapshot_count() as /snapshots/<k> with x, y (metres, Polyvertex points) and
  /// named per-point fields of the same length (InvalidArgument "y_m" / "fields" otherwise; the names
  /// x, y, xy are reserved). time_s must be finite (InvalidArgument "time_s").
  void append_snapshot(double time_s, const std::vector<double>& x_m, const std::vector<double>& y_m,
                       const std::vector<std::pair<std::string, std::vector<double>>>& fields);
  /// Rewrites the XDMF sidecar (temporal collection of all snapshots) and flushes HDF5 to disk.
  void flush();

  /// Number of snapshots in the file so far.
  std::size_t snapshot_count() const;
  const std::string& path() const;
  /// Path of the XDMF sidecar.
  const std::string& xdmf_path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Sidecar path for an HDF5 path: "run.h5" -> "run.xmf", "run" -> "run.xmf".
std::string xdmf_path_for(const std::string& h5_path);

/// One particle snapshot as read back for restart or post-processing.
struct Snapshot {
  double time_s = 0.0;
  std::vector<double> x_m, y_m;
  std::map<std::string, std::vector<double>> fields;
};

/// A named table of equal-length columns.
struct TimeSeries {
  std::vector<std::string> column_names;  ///< in the order written
  std::map<std::string, std::vector<double>> columns;
};

// Readers. A missing file throws NotFound; a file that is not HDF5 throws std::runtime_error.
/// Number of snapshots in the file (0 if none).
std::size_t snapshot_count(const std::string& path);
/// Snapshot `index` (0-based); NotFound when index >= snapshot_count(path).
Snapshot read_snapshot(const std::string& path, std::size_t index);
/// Time of every snapshot, in index order, without reading particle data.
std::vector<double> snapshot_times_s(const std::string& path);
/// The JSON written by write_settings_json; NotFound if none was written.
std::string read_settings_json(const std::string& path);
/// Series `name`; NotFound if absent.
TimeSeries read_time_series(const std::string& path, const std::string& name);
/// Names of all stored series, sorted.
std::vector<std::string> time_series_names(const std::string& path);

}  // namespace sphcut::io
