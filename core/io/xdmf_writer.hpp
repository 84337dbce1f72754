#pragma once
// XDMF 2 sidecar describing particle snapshots stored in an HDF5 file, so that ParaView (Xdmf
// reader) opens a run as a time series of point clouds.
#include <cstddef>
#include <string>
#include <vector>

namespace sphcut::io {

/// Where one snapshot lives in the HDF5 file and what it holds.
struct XdmfSnapshotRef {
  double time_s = 0.0;               ///< simulation time of the snapshot
  std::size_t points = 0;            ///< number of particles
  std::string group;                 ///< HDF5 group, e.g. "/snapshots/3", holding "xy" (N x 2) and fields
  std::string connectivity_dataset;  ///< int dataset 0..N-1, e.g. "/topology/polyvertex_1000"
  std::vector<std::string> fields;   ///< per-point double datasets of length N inside `group`
};

/// The XDMF document: a Temporal collection of Uniform grids with Polyvertex topology, XY geometry
/// and one scalar node Attribute per field, all data items pointing at `h5_file_name` (relative).
std::string xdmf_document(const std::string& h5_file_name, const std::vector<XdmfSnapshotRef>& snapshots);

/// Writes xdmf_document atomically (temporary file then rename) so that a viewer polling the file
/// during a run never sees half a document. Throws std::runtime_error naming the path on failure.
void write_xdmf(const std::string& xmf_path, const std::string& h5_file_name,
                const std::vector<XdmfSnapshotRef>& snapshots);

}  // namespace sphcut::io
