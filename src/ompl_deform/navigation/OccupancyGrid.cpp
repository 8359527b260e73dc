#include "ompl_deform/navigation/OccupancyGrid.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>

#include "ompl_deform/fem/FemError.h"
#include "ompl_deform/navigation/NavigationError.h"
#include "ompl_deform/util/AtomicFileWriter.h"
#include "ompl_deform/util/InputFile.h"
#include "ompl_deform/util/IoError.h"
#include "ompl_deform/util/OutputFile.h"

namespace fs = std::filesystem;

namespace ompl_deform::navigation {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr unsigned kMaxSide = 1u << 15;  // 32768 cells per side

void checkSettings(const std::string& file, double resolution, double occ, double free) {
  if (!(resolution > 0) || !std::isfinite(resolution))
    throw NavigationError(file + ": 'resolution' must be a positive number of m per cell");
  if (!(occ >= 0 && occ <= 1))
    throw NavigationError(file + ": 'occupied_thresh' must lie in [0, 1]");
  if (!(free >= 0 && free <= 1)) throw NavigationError(file + ": 'free_thresh' must lie in [0, 1]");
  if (!(free < occ))
    throw NavigationError(file + ": 'free_thresh' must be smaller than 'occupied_thresh'");
}

OccupancyGrid::Cell classify(double value, double maxval, bool negate, double occ, double free) {
  const double p = negate ? value / maxval : (maxval - value) / maxval;
  if (p > occ) return OccupancyGrid::Cell::Occupied;
  if (p < free) return OccupancyGrid::Cell::Free;
  return OccupancyGrid::Cell::Unknown;
}

/** Tokenizer of a PGM header: whitespace-separated tokens, '#' comments to the line end. */
class PgmHeader {
 public:
  PgmHeader(const std::string& data, const std::string& path) : d_(data), path_(path) {}
  std::string token() {
    skip();
    const std::size_t start = pos_;
    while (pos_ < d_.size() && !std::isspace(static_cast<unsigned char>(d_[pos_])) &&
           d_[pos_] != '#')
      ++pos_;
    return d_.substr(start, pos_ - start);
  }
  unsigned long number(const char* what, unsigned long max) {
    const std::string t = token();
    if (t.empty() || t.size() > 9 || !std::all_of(t.begin(), t.end(), ::isdigit))
      throw NavigationError(path_ + ": PGM " + what + " '" + t + "' is not a number");
    const unsigned long v = std::stoul(t);
    if (v == 0 || v > max)
      throw NavigationError(path_ + ": PGM " + what + " " + t + " must lie in [1, " +
                            std::to_string(max) + "]");
    return v;
  }
  /** Position after the single whitespace character that ends the header. */
  std::size_t rasterStart() {
    if (pos_ >= d_.size() || !std::isspace(static_cast<unsigned char>(d_[pos_])))
      throw NavigationError(path_ + ": PGM header does not end in a whitespace character");
    return pos_ + 1;
  }
  std::size_t& pos() { return pos_; }

 private:
  void skip() {
    while (pos_ < d_.size()) {
      if (d_[pos_] == '#') {
        while (pos_ < d_.size() && d_[pos_] != '\n') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(d_[pos_]))) {
        ++pos_;
      } else {
        break;
      }
    }
  }
  const std::string& d_;
  const std::string& path_;
  std::size_t pos_ = 0;
};

/** Checked reads of the map YAML: errors name the file, the line and the field. */
struct MapYaml {
  std::string file;
  std::string at(const YAML::Node& n) const {
    return file + ":" + std::to_string(std::max(n.Mark().line, 0) + 1) + ": ";
  }
  double number(const YAML::Node& root, const char* key, double fallback, bool required) const {
    const YAML::Node n = root[key];
    if (!n) {
      if (required) throw NavigationError(file + ": missing field '" + std::string(key) + "'");
      return fallback;
    }
    double v = 0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      throw NavigationError(at(n) + "'" + key + "' must be a number");
    }
    if (!std::isfinite(v)) throw NavigationError(at(n) + "'" + key + "' is not finite");
    return v;
  }
};

}  // namespace

OccupancyGrid::OccupancyGrid(unsigned width, unsigned height, double resolution,
                             const Eigen::Vector3d& origin, Cell fill)
    : width_(width), height_(height), resolution_(resolution), origin_(origin) {
  if (!(resolution > 0) || !std::isfinite(resolution))
    throw NavigationError("occupancy grid: resolution must be positive");
  if (width == 0 || height == 0 || width > kMaxSide || height > kMaxSide)
    throw NavigationError("occupancy grid: size " + std::to_string(width) + " x " +
                          std::to_string(height) + " must lie in [1, " + std::to_string(kMaxSide) +
                          "] per side");
  if (!origin.allFinite()) throw NavigationError("occupancy grid: origin must be finite");
  cells_.assign(static_cast<std::size_t>(width) * height, fill);
}

void OccupancyGrid::setThresholds(double occupiedThresh, double freeThresh) {
  checkSettings("occupancy grid", resolution_, occupiedThresh, freeThresh);
  occupiedThresh_ = occupiedThresh;
  freeThresh_ = freeThresh;
}

OccupancyGrid OccupancyGrid::fromPgm(const std::string& path, double resolution,
                                     const Eigen::Vector3d& origin, double occupiedThresh,
                                     double freeThresh, bool negate) {
  checkSettings(path, resolution, occupiedThresh, freeThresh);
  std::string data;
  try {
    data = util::InputFile::readAll(path, util::InputFile::kMaxMeshBytes, "map image");
  } catch (const util::IoError& e) {
    throw NavigationError(e.what());
  }
  PgmHeader h(data, path);
  const std::string magic = h.token();
  if (magic != "P5" && magic != "P2")
    throw NavigationError(path + ": wrong magic '" + magic.substr(0, 8) +
                          "' (expected P5 or P2: a binary or ASCII greyscale PGM image)");
  const unsigned width = h.number("width", kMaxSide);
  const unsigned height = h.number("height", kMaxSide);
  const unsigned long maxval = h.number("maxval", 65535);
  OccupancyGrid g(width, height, resolution, origin);
  g.occupiedThresh_ = occupiedThresh;
  g.freeThresh_ = freeThresh;
  g.negate_ = negate;
  const std::size_t pixels = static_cast<std::size_t>(width) * height;
  std::vector<unsigned long> values(pixels);
  if (magic == "P5") {
    const std::size_t start = h.rasterStart();
    const std::size_t bytesPer = maxval > 255 ? 2 : 1;
    const std::size_t have = data.size() - std::min(start, data.size());
    if (have != pixels * bytesPer)
      throw NavigationError(path + ": size mismatch: the header's " + std::to_string(width) +
                            " x " + std::to_string(height) + " image needs " +
                            std::to_string(pixels * bytesPer) + " bytes of pixels, the file has " +
                            std::to_string(have));
    for (std::size_t i = 0; i < pixels; ++i) {
      const auto* b = reinterpret_cast<const unsigned char*>(data.data() + start + i * bytesPer);
      values[i] = bytesPer == 2 ? (static_cast<unsigned long>(b[0]) << 8) | b[1] : b[0];
    }
  } else {
    std::size_t n = 0;
    for (std::string t = h.token(); !t.empty(); t = h.token()) {
      if (n == pixels)
        throw NavigationError(path + ": size mismatch: more than the header's " +
                              std::to_string(width) + " x " + std::to_string(height) + " pixels");
      if (t.size() > 6 || !std::all_of(t.begin(), t.end(), ::isdigit))
        throw NavigationError(path + ": pixel " + std::to_string(n) + " '" + t.substr(0, 8) +
                              "' is not a number");
      values[n++] = std::stoul(t);
    }
    if (h.pos() < data.size())
      throw NavigationError(path + ": unexpected character in the pixel data");
    if (n != pixels)
      throw NavigationError(path + ": size mismatch: " + std::to_string(n) +
                            " pixels, the header's " + std::to_string(width) + " x " +
                            std::to_string(height) + " image needs " + std::to_string(pixels));
  }
  for (std::size_t i = 0; i < pixels; ++i) {
    if (values[i] > maxval)
      throw NavigationError(path + ": pixel " + std::to_string(i) + " value " +
                            std::to_string(values[i]) + " exceeds maxval " +
                            std::to_string(maxval));
    const unsigned row = static_cast<unsigned>(i / width), col = static_cast<unsigned>(i % width);
    g.set(col, height - 1 - row,
          classify(static_cast<double>(values[i]), static_cast<double>(maxval), negate,
                   occupiedThresh, freeThresh));
  }
  return g;
}

OccupancyGrid OccupancyGrid::read(const std::string& yamlPath) {
  std::string text;
  try {
    text = util::InputFile::readAll(yamlPath, util::InputFile::kMaxConfigBytes, "map file");
  } catch (const util::IoError& e) {
    throw NavigationError(e.what());
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw NavigationError(yamlPath + ":" + std::to_string(e.mark.line + 1) +
                          ": YAML syntax error: " + e.msg);
  }
  const MapYaml y{yamlPath};
  if (!root.IsMap()) throw NavigationError(yamlPath + ": a map file must be a YAML mapping");
  std::set<std::string> seen;
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    static const std::set<std::string> known{"image",           "resolution",  "origin", "negate",
                                             "occupied_thresh", "free_thresh", "mode"};
    if (!known.count(key))
      throw NavigationError(y.at(kv.first) + "unknown field '" + key +
                            "' (expected image, resolution, origin, negate, occupied_thresh, "
                            "free_thresh, mode)");
    if (!seen.insert(key).second)
      throw NavigationError(y.at(kv.first) + "field '" + key + "' is given twice");
  }
  const YAML::Node image = root["image"];
  if (!image) throw NavigationError(yamlPath + ": missing field 'image'");
  if (!image.IsScalar() || image.Scalar().empty())
    throw NavigationError(y.at(image) + "'image' must name an image file");
  fs::path imagePath(image.Scalar());
  if (imagePath.is_relative()) imagePath = fs::path(yamlPath).parent_path() / imagePath;
  std::error_code ec;
  if (!fs::is_regular_file(imagePath, ec))
    throw NavigationError(y.at(image) + "'image' names a missing file '" + imagePath.string() +
                          "'");
  const double resolution = y.number(root, "resolution", 0, true);
  if (!(resolution > 0))
    throw NavigationError(y.at(root["resolution"]) + "'resolution' must be positive (got " +
                          root["resolution"].Scalar() + ")");
  const YAML::Node originNode = root["origin"];
  if (!originNode) throw NavigationError(yamlPath + ": missing field 'origin'");
  if (!originNode.IsSequence() || originNode.size() != 3)
    throw NavigationError(y.at(originNode) + "'origin' must be a list [x, y, yaw]");
  Eigen::Vector3d origin;
  for (int i = 0; i < 3; ++i) {
    try {
      origin[i] = originNode[i].as<double>();
    } catch (const YAML::Exception&) {
      throw NavigationError(y.at(originNode) + "'origin[" + std::to_string(i) +
                            "]' must be a number");
    }
    if (!std::isfinite(origin[i]))
      throw NavigationError(y.at(originNode) + "'origin[" + std::to_string(i) + "]' is not finite");
  }
  const double occ = y.number(root, "occupied_thresh", 0.65, false);
  const double free = y.number(root, "free_thresh", 0.196, false);
  const std::pair<const char*, double> thresholds[] = {{"occupied_thresh", occ},
                                                       {"free_thresh", free}};
  for (const auto& [key, v] : thresholds)
    if (!(v >= 0 && v <= 1))
      throw NavigationError(y.at(root[key]) + "'" + key + "' must lie in [0, 1] (got " +
                            root[key].Scalar() + ")");
  if (!(free < occ))
    throw NavigationError(yamlPath + ": 'free_thresh' must be smaller than 'occupied_thresh'");
  bool negate = false;
  if (const YAML::Node n = root["negate"]) {
    const std::string v = n.Scalar();
    if (v == "0" || v == "false")
      negate = false;
    else if (v == "1" || v == "true")
      negate = true;
    else
      throw NavigationError(y.at(n) + "'negate' must be 0 or 1 (got '" + v + "')");
  }
  if (const YAML::Node n = root["mode"])
    if (n.Scalar() != "trinary")
      throw NavigationError(y.at(n) + "'mode' '" + n.Scalar() +
                            "' is not supported (only trinary)");
  return fromPgm(imagePath.string(), resolution, origin, occ, free, negate);
}

void OccupancyGrid::write(const std::string& yamlPath, const std::string& imagePath) const {
  if (cells_.empty()) throw NavigationError(yamlPath + ": cannot save an empty map");
  const std::string image =
      imagePath.empty() ? fs::path(yamlPath).replace_extension(".pgm").string() : imagePath;
  // One pixel value per class that reads back as that class under this map's settings.
  unsigned char value[3] = {0, 0, 0};
  const Cell classes[3] = {Cell::Free, Cell::Occupied, Cell::Unknown};
  const double pOf[3] = {0, 1, (occupiedThresh_ + freeThresh_) / 2};
  const int preferred[3] = {254, 0, 205};
  for (int c = 0; c < 3; ++c) {
    const bool present = std::find(cells_.begin(), cells_.end(), classes[c]) != cells_.end();
    const int pv = negate_ ? 255 - preferred[c] : preferred[c];
    const long computed = std::lround(negate_ ? pOf[c] * 255 : (1 - pOf[c]) * 255);
    bool found = false;
    for (const long v : {static_cast<long>(pv), computed})
      if (!found && classify(static_cast<double>(v), 255, negate_, occupiedThresh_, freeThresh_) ==
                        classes[c]) {
        value[c] = static_cast<unsigned char>(v);
        found = true;
      }
    if (present && !found)
      throw NavigationError(
          yamlPath + ": the thresholds (occupied " + std::to_string(occupiedThresh_) + ", free " +
          std::to_string(freeThresh_) + ") leave no 8-bit pixel value for a class of the map");
  }
  try {
    util::OutputFile::checkAll({{"map file", yamlPath}, {"map image", image}}, {});
    {
      util::AtomicFileWriter w(image);
      w.stream() << "P5\n" << width_ << " " << height_ << "\n255\n";
      std::string raster(cells_.size(), '\0');
      for (unsigned iy = 0; iy < height_; ++iy)
        for (unsigned ix = 0; ix < width_; ++ix) {
          const Cell c = at(ix, iy);
          raster[static_cast<std::size_t>(height_ - 1 - iy) * width_ + ix] =
              static_cast<char>(value[c == Cell::Free       ? 0
                                      : c == Cell::Occupied ? 1
                                                            : 2]);
        }
      w.stream().write(raster.data(), static_cast<std::streamsize>(raster.size()));
      w.commit();
    }
    const fs::path yamlDir = fs::absolute(yamlPath).parent_path();
    const fs::path imageAbs = fs::absolute(image);
    const std::string named =
        imageAbs.parent_path() == yamlDir ? imageAbs.filename().string() : imageAbs.string();
    util::AtomicFileWriter w(yamlPath);
    w.stream().precision(17);
    w.stream() << "image: " << named << "\nresolution: " << resolution_ << "\norigin: ["
               << origin_.x() << ", " << origin_.y() << ", " << origin_.z()
               << "]\nnegate: " << (negate_ ? 1 : 0) << "\noccupied_thresh: " << occupiedThresh_
               << "\nfree_thresh: " << freeThresh_ << "\nmode: trinary\n";
    w.commit();
  } catch (const fem::FemError& e) {
    throw NavigationError(e.what());
  } catch (const util::IoError& e) {
    throw NavigationError(e.what());
  }
}

Eigen::Vector2d OccupancyGrid::toWorld(const Eigen::Vector2d& local) const {
  const double c = std::cos(origin_.z()), s = std::sin(origin_.z());
  return {origin_.x() + c * local.x() - s * local.y(), origin_.y() + s * local.x() + c * local.y()};
}

Eigen::Vector2d OccupancyGrid::toMap(const Eigen::Vector2d& world) const {
  const double c = std::cos(origin_.z()), s = std::sin(origin_.z());
  const Eigen::Vector2d d = world - origin_.head<2>();
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

Eigen::Vector2d OccupancyGrid::cellCentre(unsigned ix, unsigned iy) const {
  return toWorld({(ix + 0.5) * resolution_, (iy + 0.5) * resolution_});
}

bool OccupancyGrid::cellOf(const Eigen::Vector2d& p, long& ix, long& iy) const {
  const Eigen::Vector2d m = toMap(p) / resolution_;
  if (!m.allFinite()) return false;
  const double fx = std::floor(m.x()), fy = std::floor(m.y());
  if (fx < 0 || fy < 0 || fx >= width_ || fy >= height_) return false;
  ix = static_cast<long>(fx);
  iy = static_cast<long>(fy);
  return true;
}

bool OccupancyGrid::isFreeAt(const Eigen::Vector2d& p) const {
  long ix = 0, iy = 0;
  return cellOf(p, ix, iy) && isFree(ix, iy);
}

void OccupancyGrid::fillRectangle(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, Cell c) {
  for (unsigned iy = 0; iy < height_; ++iy)
    for (unsigned ix = 0; ix < width_; ++ix) {
      const double x = (ix + 0.5) * resolution_, y = (iy + 0.5) * resolution_;
      if (x >= lo.x() && x <= hi.x() && y >= lo.y() && y <= hi.y()) set(ix, iy, c);
    }
}

namespace {

/** Felzenszwalb-Huttenlocher 1D squared distance transform of \p f (n values) into \p d. */
void squaredDistance1d(const std::vector<double>& f, std::vector<double>& d) {
  const std::size_t n = f.size();
  std::vector<std::size_t> v(n);
  std::vector<double> z(n + 1);
  std::size_t k = 0;
  std::size_t first = n;
  for (std::size_t q = 0; q < n; ++q)
    if (f[q] < kInf) {
      first = q;
      break;
    }
  d.assign(n, kInf);
  if (first == n) return;
  v[0] = first;
  z[0] = -kInf;
  z[1] = kInf;
  auto inter = [&](std::size_t q, std::size_t p) {
    return ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * q - 2.0 * p);
  };
  for (std::size_t q = first + 1; q < n; ++q) {
    if (!(f[q] < kInf)) continue;
    double s = inter(q, v[k]);
    while (s <= z[k]) {
      --k;
      s = inter(q, v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  k = 0;
  for (std::size_t q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = double(q) - double(v[k]);
    d[q] = dq * dq + f[v[k]];
  }
}

}  // namespace

std::vector<double> OccupancyGrid::distanceToObstacles() const {
  const std::size_t n = cells_.size();
  std::vector<double> g(n, kInf);
  for (std::size_t i = 0; i < n; ++i)
    if (cells_[i] != Cell::Free) g[i] = 0;
  std::vector<double> f, d;
  f.resize(height_);
  for (unsigned ix = 0; ix < width_; ++ix) {
    for (unsigned iy = 0; iy < height_; ++iy) f[iy] = g[index(ix, iy)];
    squaredDistance1d(f, d);
    for (unsigned iy = 0; iy < height_; ++iy) g[index(ix, iy)] = d[iy];
  }
  f.resize(width_);
  for (unsigned iy = 0; iy < height_; ++iy) {
    for (unsigned ix = 0; ix < width_; ++ix) f[ix] = g[index(ix, iy)];
    squaredDistance1d(f, d);
    for (unsigned ix = 0; ix < width_; ++ix) g[index(ix, iy)] = std::sqrt(d[ix]) * resolution_;
  }
  return g;
}

OccupancyGrid OccupancyGrid::inflated(double radius) const {
  if (!(radius >= 0) || !std::isfinite(radius))
    throw NavigationError("occupancy grid: inflation radius must be >= 0");
  OccupancyGrid out = *this;
  const std::vector<double> dist = distanceToObstacles();
  const double limit = radius + std::sqrt(2.0) * resolution_;
  for (std::size_t i = 0; i < cells_.size(); ++i)
    if (cells_[i] != Cell::Free || dist[i] < limit) out.cells_[i] = Cell::Occupied;
  return out;
}

}  // namespace ompl_deform::navigation
