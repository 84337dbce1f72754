#pragma once
// Internal to result_file*.cpp: small HDF5 C++ helpers, one lock for the whole library, and the
// translation of H5::Exception into this project's errors.
#include <H5Cpp.h>

#include <mutex>
#include <string>
#include <vector>

namespace sphcut::io::detail {

/// HDF5 calls from several jobs in one process go through this lock: the C++ API is not
/// thread-safe even where the C library is built thread-safe.
std::mutex& hdf5_mutex();

/// Switches off HDF5's automatic error printing (we throw instead); idempotent.
void quiet_hdf5();

/// Throws std::runtime_error "HDF5 <what> '<path>': <detail>".
[[noreturn]] void throw_h5(const H5::Exception& e, const std::string& path, const std::string& what);

/// Whether `name` is a link inside `loc`.
bool has_link(const H5::Group& loc, const std::string& name);

/// Rank-1 (cols == 1) or rank-2 (n x cols) double dataset; large ones are chunked, and deflated
/// when deflate_level (0..9) is above 0.
void write_doubles(H5::Group& loc, const std::string& name, const double* data, std::size_t n,
                   std::size_t cols = 1, int deflate_level = 0);
/// Rank-1 growable double dataset (chunked, unlimited, uncompressed) created or, if it exists,
/// resized and overwritten in place: rewriting a growing history leaves no dead space in the file.
void write_growable_doubles(H5::Group& loc, const std::string& name, const std::vector<double>& values);
/// Rank-1 int32 dataset holding 0 .. n-1 (Polyvertex connectivity).
void write_iota_int32(H5::Group& loc, const std::string& name, std::size_t n, int deflate_level = 0);
/// All values of a double dataset, flattened row-major.
std::vector<double> read_doubles(const H5::Group& loc, const std::string& name);
/// Number of rows (first dimension) of a dataset.
std::size_t dataset_rows(const H5::Group& loc, const std::string& name);

/// Variable-length string attribute, replaced if present.
void write_string_attribute(H5::H5Object& obj, const std::string& name, const std::string& value);
std::string read_string_attribute(const H5::H5Object& obj, const std::string& name);
void write_double_attribute(H5::H5Object& obj, const std::string& name, double value);
double read_double_attribute(const H5::H5Object& obj, const std::string& name);

/// Member names of a group, in HDF5's (alphabetical) order.
std::vector<std::string> member_names(const H5::Group& g);

}  // namespace sphcut::io::detail
