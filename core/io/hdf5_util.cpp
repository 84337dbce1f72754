#include "core/io/hdf5_util.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace sphcut::io::detail {

std::mutex& hdf5_mutex() {
  static std::mutex m;
  return m;
}

void quiet_hdf5() {
  static const bool done = [] {
    H5::Exception::dontPrint();
    return true;
  }();
  (void)done;
}

void throw_h5(const H5::Exception& e, const std::string& path, const std::string& what) {
  throw std::runtime_error("HDF5 " + what + " '" + path + "': " + e.getFuncName() + ": " + e.getDetailMsg());
}

bool has_link(const H5::Group& loc, const std::string& name) {
  return H5Lexists(loc.getId(), name.c_str(), H5P_DEFAULT) > 0;
}

namespace {
// Chunk and deflate only where it pays: small arrays stay contiguous (fast to read, no overhead).
// Chunks are near-equal in size so that the last one is not mostly empty padding.
H5::DSetCreatPropList creation_props(std::size_t rows, std::size_t cols, int deflate_level) {
  H5::DSetCreatPropList props;
  if (deflate_level > 0 && rows * cols >= 4096) {
    constexpr std::size_t kMaxChunkRows = 131072;  // ~1 MiB of doubles per column
    const std::size_t chunks = (rows + kMaxChunkRows - 1) / kMaxChunkRows;
    const hsize_t chunk[2] = {(rows + chunks - 1) / chunks, cols};
    props.setChunk(cols == 1 ? 1 : 2, chunk);
    props.setShuffle();
    props.setDeflate(static_cast<unsigned>(deflate_level));
  }
  return props;
}
}  // namespace

void write_doubles(H5::Group& loc, const std::string& name, const double* data, std::size_t n,
                   std::size_t cols, int deflate_level) {
  const hsize_t dims[2] = {n, cols};
  H5::DataSpace space(cols == 1 ? 1 : 2, dims);
  H5::DataSet ds =
      loc.createDataSet(name, H5::PredType::NATIVE_DOUBLE, space, creation_props(n, cols, deflate_level));
  if (n * cols > 0) ds.write(data, H5::PredType::NATIVE_DOUBLE);
}

void write_growable_doubles(H5::Group& loc, const std::string& name, const std::vector<double>& values) {
  const hsize_t dims[1] = {values.size()};
  H5::DataSet ds;
  if (has_link(loc, name)) {
    ds = loc.openDataSet(name);
    ds.extend(dims);  // shrinking is allowed too: chunked datasets take any size up to maxdims
  } else {
    const hsize_t maxdims[1] = {H5S_UNLIMITED}, chunk[1] = {4096};
    H5::DSetCreatPropList props;
    props.setChunk(1, chunk);
    ds = loc.createDataSet(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(1, dims, maxdims), props);
  }
  if (!values.empty()) ds.write(values.data(), H5::PredType::NATIVE_DOUBLE);
}

void write_iota_int32(H5::Group& loc, const std::string& name, std::size_t n, int deflate_level) {
  std::vector<std::int32_t> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  const hsize_t dims[1] = {n};
  H5::DataSpace space(1, dims);
  H5::DataSet ds =
      loc.createDataSet(name, H5::PredType::NATIVE_INT32, space, creation_props(n, 1, deflate_level));
  if (n > 0) ds.write(idx.data(), H5::PredType::NATIVE_INT32);
}

std::vector<double> read_doubles(const H5::Group& loc, const std::string& name) {
  H5::DataSet ds = loc.openDataSet(name);
  const hssize_t n = ds.getSpace().getSimpleExtentNpoints();
  std::vector<double> out(static_cast<std::size_t>(n));
  if (n > 0) ds.read(out.data(), H5::PredType::NATIVE_DOUBLE);
  return out;
}

std::size_t dataset_rows(const H5::Group& loc, const std::string& name) {
  H5::DataSpace space = loc.openDataSet(name).getSpace();
  if (space.getSimpleExtentNdims() < 1) return 1;
  hsize_t dims[8] = {};
  space.getSimpleExtentDims(dims);
  return static_cast<std::size_t>(dims[0]);
}

void write_string_attribute(H5::H5Object& obj, const std::string& name, const std::string& value) {
  if (obj.attrExists(name)) obj.removeAttr(name);
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  type.setCset(H5T_CSET_UTF8);
  H5::Attribute attr = obj.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
  attr.write(type, value);
}

std::string read_string_attribute(const H5::H5Object& obj, const std::string& name) {
  H5::Attribute attr = obj.openAttribute(name);
  std::string value;
  attr.read(attr.getStrType(), value);
  return value;
}

void write_double_attribute(H5::H5Object& obj, const std::string& name, double value) {
  if (obj.attrExists(name)) obj.removeAttr(name);
  H5::Attribute attr = obj.createAttribute(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(H5S_SCALAR));
  attr.write(H5::PredType::NATIVE_DOUBLE, &value);
}

double read_double_attribute(const H5::H5Object& obj, const std::string& name) {
  double v = 0.0;
  obj.openAttribute(name).read(H5::PredType::NATIVE_DOUBLE, &v);
  return v;
}

std::vector<std::string> member_names(const H5::Group& g) {
  std::vector<std::string> names;
  const hsize_t n = g.getNumObjs();
  names.reserve(n);
  for (hsize_t i = 0; i < n; ++i) names.push_back(g.getObjnameByIdx(i));
  return names;
}

}  // namespace sphcut::io::detail
