#include "core/io/xdmf_writer.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sphcut::io {
namespace {

std::string escape_xml(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string full_precision(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void data_item(std::ostringstream& x, const std::string& indent, const std::string& dims, const char* type,
               int precision, const std::string& h5, const std::string& dataset) {
  x << indent << "<DataItem Dimensions=\"" << dims << "\" NumberType=\"" << type << "\" Precision=\""
    << precision << "\" Format=\"HDF\">" << escape_xml(h5) << ':' << escape_xml(dataset) << "</DataItem>\n";
}

}  // namespace

std::string xdmf_document(const std::string& h5_file_name, const std::vector<XdmfSnapshotRef>& snapshots) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n"
    << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
    << "<Xdmf Version=\"2.0\">\n"
    << "  <Domain>\n"
    << "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < snapshots.size(); ++k) {
    const auto& s = snapshots[k];
    const std::string n = std::to_string(s.points);
    x << "      <Grid Name=\"snapshot_" << k << "\" GridType=\"Uniform\">\n"
      << "        <Time Value=\"" << full_precision(s.time_s) << "\"/>\n"
      << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
      << "\" NodesPerElement=\"1\">\n";
    data_item(x, "          ", n, "Int", 4, h5_file_name, s.connectivity_dataset);
    x << "        </Topology>\n"
      << "        <Geometry GeometryType=\"XY\">\n";
    data_item(x, "          ", n + " 2", "Float", 8, h5_file_name, s.group + "/xy");
    x << "        </Geometry>\n";
    for (const auto& f : s.fields) {
      x << "        <Attribute Name=\"" << escape_xml(f) << "\" AttributeType=\"Scalar\" Center=\"Node\">\n";
      data_item(x, "          ", n, "Float", 8, h5_file_name, s.group + "/" + f);
      x << "        </Attribute>\n";
    }
    x << "      </Grid>\n";
  }
  x << "    </Grid>\n"
    << "  </Domain>\n"
    << "</Xdmf>\n";
  return x.str();
}

void write_xdmf(const std::string& xmf_path, const std::string& h5_file_name,
                const std::vector<XdmfSnapshotRef>& snapshots) {
  const std::string tmp = xmf_path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write XDMF '" + xmf_path + "'");
    out << xdmf_document(h5_file_name, snapshots);
    if (!out.flush()) throw std::runtime_error("cannot write XDMF '" + xmf_path + "'");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, xmf_path, ec);
  if (ec) throw std::runtime_error("cannot write XDMF '" + xmf_path + "': " + ec.message());
}

}  // namespace sphcut::io
