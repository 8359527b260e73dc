#include "ompl_deform/fem/VtkWriter.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <type_traits>

#include "ompl_deform/fem/FemError.h"
#include "ompl_deform/util/AtomicFileWriter.h"

namespace ompl_deform::fem {

namespace {

constexpr int kVtkTetra = 10;

std::string lowerExtension(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

void validate(const std::string& path, const TetMesh& mesh,
              const std::vector<Eigen::Vector3d>* displacement, const std::vector<double>* energy) {
  if (displacement) {
    if (displacement->size() != mesh.nodes().size()) {
      std::ostringstream s;
      s << path << ": displacement has " << displacement->size() << " entries, the mesh has "
        << mesh.numNodes() << " nodes";
      throw FemError(s.str());
    }
    for (std::size_t i = 0; i < displacement->size(); ++i)
      if (!(*displacement)[i].allFinite())
        throw FemError(path + ": displacement of node " + std::to_string(i) + " is not finite");
  }
  if (energy) {
    if (energy->size() != mesh.tets().size()) {
      std::ostringstream s;
      s << path << ": energy has " << energy->size() << " entries, the mesh has " << mesh.numTets()
        << " tetrahedra";
      throw FemError(s.str());
    }
    for (std::size_t t = 0; t < energy->size(); ++t)
      if (!std::isfinite((*energy)[t]))
        throw FemError(path + ": energy of tetrahedron " + std::to_string(t) + " is not finite");
  }
}

Eigen::Vector3d point(const TetMesh& mesh, const std::vector<Eigen::Vector3d>* displacement,
                      int i) {
  return displacement ? Eigen::Vector3d(mesh.nodes()[i] + (*displacement)[i]) : mesh.nodes()[i];
}

// Appends the bytes of v (an integer or a double) in little- or big-endian order, whatever
// the host's order.
template <class T>
void appendBytes(std::string& out, T v, bool bigEndian) {
  std::uint64_t bits = 0;
  if constexpr (std::is_floating_point_v<T>) {
    static_assert(sizeof(T) == 8, "doubles only");
    std::memcpy(&bits, &v, 8);
  } else {
    bits = static_cast<std::uint64_t>(v);
  }
  for (std::size_t k = 0; k < sizeof(T); ++k) {
    const std::size_t shift = 8 * (bigEndian ? sizeof(T) - 1 - k : k);
    out.push_back(static_cast<char>((bits >> shift) & 0xff));
  }
}

// One XML DataArray: ASCII rows of `components` values, or an offset into the appended blob.
class XmlArrays {
 public:
  XmlArrays(std::ostream& o, bool binary) : o_(o), binary_(binary) {}
  template <class T>
  void write(const char* type, const char* name, int components, const std::vector<T>& v) {
    o_ << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\"";
    if (components > 1) o_ << " NumberOfComponents=\"" << components << "\"";
    if (binary_) {
      o_ << " format=\"appended\" offset=\"" << blob_.size() << "\"/>\n";
      appendBytes(blob_, static_cast<std::uint64_t>(v.size() * sizeof(T)), false);
      for (T x : v) appendBytes(blob_, x, false);
      return;
    }
    o_ << " format=\"ascii\">\n";
    for (std::size_t i = 0; i < v.size(); i += components) {
      o_ << "         ";
      for (int c = 0; c < components; ++c) o_ << ' ' << +v[i + c];
      o_ << '\n';
    }
    o_ << "        </DataArray>\n";
  }
  void finish() {
    if (binary_)
      o_ << "  <AppendedData encoding=\"raw\">\n    _" << blob_ << "\n  </AppendedData>\n";
  }

 private:
  std::ostream& o_;
  bool binary_;
  std::string blob_;
};

std::vector<double> flatten(const std::vector<Eigen::Vector3d>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const Eigen::Vector3d& p : v) out.insert(out.end(), {p.x(), p.y(), p.z()});
  return out;
}

std::vector<Eigen::Vector3d> points(const TetMesh& mesh,
                                    const std::vector<Eigen::Vector3d>* displacement) {
  std::vector<Eigen::Vector3d> p(mesh.numNodes());
  for (int i = 0; i < mesh.numNodes(); ++i) p[i] = point(mesh, displacement, i);
  return p;
}

void writeXml(std::ostream& o, const TetMesh& mesh,
              const std::vector<Eigen::Vector3d>* displacement, const std::vector<double>* energy,
              bool binary) {
  const int n = mesh.numNodes(), m = mesh.numTets();
  o << "<?xml version=\"1.0\"?>\n"
    << "<!-- ompl_deform tet mesh: points = rest + displacement -->\n"
    << "<VTKFile type=\"UnstructuredGrid\" version=\"" << (binary ? "1.0" : "0.1")
    << "\" byte_order=\"LittleEndian\"" << (binary ? " header_type=\"UInt64\"" : "") << ">\n"
    << "  <UnstructuredGrid>\n"
    << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << m << "\">\n";
  XmlArrays arrays(o, binary);
  if (displacement) {
    o << "      <PointData Vectors=\"displacement\">\n";
    arrays.write("Float64", "displacement", 3, flatten(*displacement));
    o << "      </PointData>\n";
  }
  if (energy) {
    o << "      <CellData Scalars=\"energy\">\n";
    arrays.write("Float64", "energy", 1, *energy);
    o << "      </CellData>\n";
  }
  o << "      <Points>\n";
  arrays.write("Float64", "Points", 3, flatten(points(mesh, displacement)));
  o << "      </Points>\n"
    << "      <Cells>\n";
  std::vector<std::int64_t> connectivity, offsets(m);
  connectivity.reserve(4 * m);
  for (const Tet& t : mesh.tets()) connectivity.insert(connectivity.end(), t.begin(), t.end());
  for (int c = 0; c < m; ++c) offsets[c] = 4 * (c + 1);
  arrays.write("Int64", "connectivity", 4, connectivity);
  arrays.write("Int64", "offsets", 1, offsets);
  arrays.write("UInt8", "types", 1, std::vector<std::uint8_t>(m, kVtkTetra));
  o << "      </Cells>\n"
    << "    </Piece>\n"
    << "  </UnstructuredGrid>\n";
  arrays.finish();
  o << "</VTKFile>\n";
}

// Legacy section values: text rows of `components`, or big-endian binary followed by '\n'.
template <class T>
void writeLegacyValues(std::ostream& o, const std::vector<T>& v, int components, bool binary) {
  if (binary) {
    std::string bytes;
    bytes.reserve(v.size() * sizeof(T));
    for (T x : v) appendBytes(bytes, x, true);
    o << bytes << '\n';
    return;
  }
  for (std::size_t i = 0; i < v.size(); i += components)
    for (int c = 0; c < components; ++c) o << v[i + c] << (c + 1 < components ? ' ' : '\n');
}

void writeLegacy(std::ostream& o, const TetMesh& mesh,
                 const std::vector<Eigen::Vector3d>* displacement,
                 const std::vector<double>* energy, bool binary) {
  const int n = mesh.numNodes(), m = mesh.numTets();
  o << "# vtk DataFile Version 3.0\n"
    << "ompl_deform tet mesh: points = rest + displacement\n"
    << (binary ? "BINARY\n" : "ASCII\n") << "DATASET UNSTRUCTURED_GRID\n"
    << "POINTS " << n << " double\n";
  writeLegacyValues(o, flatten(points(mesh, displacement)), 3, binary);
  std::vector<std::int32_t> cells;
  cells.reserve(5 * m);
  for (const Tet& t : mesh.tets()) cells.insert(cells.end(), {4, t[0], t[1], t[2], t[3]});
  o << "CELLS " << m << ' ' << 5 * m << '\n';
  writeLegacyValues(o, cells, 5, binary);
  o << "CELL_TYPES " << m << '\n';
  writeLegacyValues(o, std::vector<std::int32_t>(m, kVtkTetra), 1, binary);
  if (energy) {
    o << "CELL_DATA " << m << '\n'
      << "SCALARS energy double 1\n"
      << "LOOKUP_TABLE default\n";
    writeLegacyValues(o, *energy, 1, binary);
  }
  if (displacement) {
    o << "POINT_DATA " << n << '\n' << "VECTORS displacement double\n";
    writeLegacyValues(o, flatten(*displacement), 3, binary);
  }
}

}  // namespace

void VtkWriter::write(const std::string& path, const TetMesh& mesh,
                      const std::vector<Eigen::Vector3d>* displacement,
                      const std::vector<double>* energy, Encoding encoding) {
  const std::string ext = lowerExtension(path);
  if (ext != ".vtu" && ext != ".vtk")
    throw FemError(path + ": unknown VTK file extension '" + ext + "' (use .vtu or .vtk)");
  validate(path, mesh, displacement, energy);
  asFemError([&] {
    util::AtomicFileWriter file(path);
    std::ostream& o = file.stream();
    o << std::setprecision(17);
    if (ext == ".vtu")
      writeXml(o, mesh, displacement, energy, encoding == Encoding::Binary);
    else
      writeLegacy(o, mesh, displacement, energy, encoding == Encoding::Binary);
    file.commit();
  });
}

}  // namespace ompl_deform::fem
