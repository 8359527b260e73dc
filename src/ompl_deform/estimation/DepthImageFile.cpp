#include "ompl_deform/estimation/DepthImageFile.h"

#include <png.h>

#include <cmath>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

#include "ompl_deform/estimation/EstimationError.h"
#include "ompl_deform/util/AtomicFileWriter.h"
#include "ompl_deform/util/InputFile.h"
#include "ompl_deform/util/YamlReader.h"

namespace ompl_deform::estimation {

namespace {

constexpr int kMaxSide = 10000;

// libpng state shared with the callbacks: plain data only, since libpng leaves its errors by
// longjmp (no C++ object may live in the frames it skips).
struct PngContext {
  const unsigned char* data = nullptr;
  size_t size = 0, pos = 0;
  std::ostream* out = nullptr;
  char message[256] = "";
};

void pngError(png_structp png, png_const_charp msg) {
  auto* ctx = static_cast<PngContext*>(png_get_error_ptr(png));
  std::snprintf(ctx->message, sizeof(ctx->message), "%s", msg);
  png_longjmp(png, 1);
}

void pngWarning(png_structp, png_const_charp) {}

void pngRead(png_structp png, png_bytep dst, png_size_t n) {
  auto* ctx = static_cast<PngContext*>(png_get_io_ptr(png));
  if (n > ctx->size - ctx->pos) png_error(png, "the file ends inside the image data");
  std::memcpy(dst, ctx->data + ctx->pos, n);
  ctx->pos += n;
}

void pngWrite(png_structp png, png_bytep src, png_size_t n) {
  auto* ctx = static_cast<PngContext*>(png_get_io_ptr(png));
  ctx->out->write(reinterpret_cast<const char*>(src), static_cast<std::streamsize>(n));
  if (!*ctx->out) png_error(png, "write failed");
}

void pngFlush(png_structp) {}

// Decode a 16-bit grayscale PNG into big-endian sample bytes (row-major); false with
// ctx.message on failure. The buffers belong to the caller, so that nothing in this frame
// changes between the setjmp and libpng's longjmp.
bool decode(PngContext& ctx, std::vector<unsigned char>& bytes, std::vector<png_bytep>& rows,
            png_uint_32& width, png_uint_32& height) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &ctx, pngError, pngWarning);
  if (!png) {
    std::snprintf(ctx.message, sizeof(ctx.message), "libpng could not start");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    return false;
  }
  if (!info) png_error(png, "libpng could not allocate its info");
  png_set_user_limits(png, kMaxSide, kMaxSide);
  png_set_read_fn(png, &ctx, pngRead);
  png_read_info(png, info);
  const int depth = png_get_bit_depth(png, info), type = png_get_color_type(png, info);
  if (depth != 16 || type != PNG_COLOR_TYPE_GRAY) {
    std::snprintf(ctx.message, sizeof(ctx.message),
                  "expected a 16-bit grayscale PNG, got bit depth %d colour type %d", depth, type);
    png_longjmp(png, 1);
  }
  width = png_get_image_width(png, info);
  height = png_get_image_height(png, info);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  bytes.assign(static_cast<size_t>(width) * height * 2, 0);
  rows.resize(height);
  for (png_uint_32 v = 0; v < height; ++v)
    rows[v] = bytes.data() + static_cast<size_t>(v) * width * 2;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

bool encode(PngContext& ctx, const std::vector<std::uint16_t>& raw, int width, int height) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &ctx, pngError, pngWarning);
  if (!png) {
    std::snprintf(ctx.message, sizeof(ctx.message), "libpng could not start");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, info ? &info : nullptr);
    return false;
  }
  if (!info) png_error(png, "libpng could not allocate its info");
  png_set_write_fn(png, &ctx, pngWrite, pngFlush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 16,
               PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  unsigned char buffer[2 * kMaxSide];
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const std::uint16_t x = raw[static_cast<size_t>(v) * width + u];
      buffer[2 * u] = static_cast<unsigned char>(x >> 8);
      buffer[2 * u + 1] = static_cast<unsigned char>(x & 0xff);
    }
    png_write_row(png, buffer);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

struct Companion {
  DepthCamera::Options intrinsics;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  double depthScale = 0.001;
};

Companion readCompanion(const std::string& path) {
  const util::YamlReader r(path);
  const YAML::Node root = r.parse(
      util::InputFile::readAll(path, util::InputFile::kMaxConfigBytes, "depth camera file"));
  if (!root.IsMap()) throw EstimationError(path + ": expected a mapping of depth camera keys");
  r.checkKeys(root, "",
              {"format", "fx", "fy", "cx", "cy", "depth_scale", "min_range", "max_range", "pose"});
  const YAML::Node format = r.required(root, "format", "");
  if (r.string(format, "format") != "ompl_deform-depth-camera")
    r.fail(format, "format", "must be ompl_deform-depth-camera");
  Companion c;
  c.intrinsics.fx = r.positive(r.required(root, "fx", ""), "fx");
  c.intrinsics.fy = r.positive(r.required(root, "fy", ""), "fy");
  c.intrinsics.cx = r.number(r.required(root, "cx", ""), "cx");
  c.intrinsics.cy = r.number(r.required(root, "cy", ""), "cy");
  if (root["depth_scale"]) c.depthScale = r.positive(root["depth_scale"], "depth_scale");
  if (root["min_range"]) c.intrinsics.minRange = r.positive(root["min_range"], "min_range");
  if (root["max_range"]) c.intrinsics.maxRange = r.positive(root["max_range"], "max_range");
  if (!(c.intrinsics.minRange < c.intrinsics.maxRange))
    r.fail(root["max_range"] ? root["max_range"] : root, "max_range", "must be above min_range");
  if (root["pose"]) {
    const auto p = r.numbers(root["pose"], "pose", {7});
    Eigen::Quaterniond q(p[3], p[4], p[5], p[6]);
    if (!(q.norm() > 1e-9)) r.fail(root["pose"], "pose", "has a zero quaternion");
    c.pose.linear() = q.normalized().toRotationMatrix();
    c.pose.translation() << p[0], p[1], p[2];
  }
  return c;
}

}  // namespace

std::string DepthImageFile::companionPath(const std::string& pngPath) {
  const auto slash = pngPath.find_last_of('/');
  const auto dot = pngPath.find_last_of('.');
  const bool hasExt = dot != std::string::npos && (slash == std::string::npos || dot > slash);
  return (hasExt ? pngPath.substr(0, dot) : pngPath) + ".yaml";
}

DepthImage DepthImageFile::read(const std::string& pngPath, const std::string& intrinsicsPath) {
  return asEstimationError([&] {
    const std::string yaml = intrinsicsPath.empty() ? companionPath(pngPath) : intrinsicsPath;
    const std::string data =
        util::InputFile::readAll(pngPath, util::InputFile::kMaxMeshBytes, "depth image");
    PngContext ctx;
    ctx.data = reinterpret_cast<const unsigned char*>(data.data());
    ctx.size = data.size();
    std::vector<unsigned char> bytes;
    std::vector<png_bytep> rows;
    png_uint_32 width = 0, height = 0;
    if (!decode(ctx, bytes, rows, width, height))
      throw EstimationError(pngPath + ": not a readable depth PNG: " + ctx.message);
    Companion c = readCompanion(yaml);
    c.intrinsics.width = static_cast<int>(width);
    c.intrinsics.height = static_cast<int>(height);
    c.intrinsics.depthSigma = 0;
    std::vector<double> depth(bytes.size() / 2);
    for (size_t k = 0; k < depth.size(); ++k) {
      const double z = (bytes[2 * k] << 8 | bytes[2 * k + 1]) * c.depthScale;
      depth[k] = z >= c.intrinsics.minRange && z <= c.intrinsics.maxRange ? z : 0.0;
    }
    DepthImage image(c.intrinsics, c.pose, std::move(depth), pngPath);
    if (image.validPixels() == 0)
      throw EstimationError(pngPath + ": no pixel holds a depth within [" +
                            std::to_string(c.intrinsics.minRange) + ", " +
                            std::to_string(c.intrinsics.maxRange) + "] m (with " + yaml + ")");
    return image;
  });
}

void DepthImageFile::write(const std::string& pngPath, const DepthImage& image, double depthScale,
                           const std::string& intrinsicsPath) {
  asEstimationError([&] {
    if (!(depthScale > 0 && std::isfinite(depthScale)))
      throw EstimationError(pngPath + ": depth scale must be > 0");
    std::vector<std::uint16_t> raw(image.depths().size());
    for (size_t k = 0; k < raw.size(); ++k) {
      const double x = std::round(image.depths()[k] / depthScale);
      if (x > std::numeric_limits<std::uint16_t>::max())
        throw EstimationError(pngPath + ": depth " + std::to_string(image.depths()[k]) +
                              " m does not fit in 16 bits at depth scale " +
                              std::to_string(depthScale));
      raw[k] = static_cast<std::uint16_t>(x);
    }
    const std::string yaml = intrinsicsPath.empty() ? companionPath(pngPath) : intrinsicsPath;
    util::AtomicFileWriter png(pngPath), companion(yaml);
    PngContext ctx;
    ctx.out = &png.stream();
    if (!encode(ctx, raw, image.width(), image.height()))
      throw EstimationError(pngPath + ": PNG encoding failed: " + ctx.message);
    const DepthCamera::Options& o = image.intrinsics();
    const Eigen::Quaterniond q(image.pose().rotation());
    const Eigen::Vector3d t = image.pose().translation();
    std::ostream& out = companion.stream();
    out.precision(std::numeric_limits<double>::max_digits10);
    out << "# depth camera of " << pngPath << " (docs/estimation.md)\n"
        << "format: ompl_deform-depth-camera\nfx: " << o.fx << "\nfy: " << o.fy << "\ncx: " << o.cx
        << "\ncy: " << o.cy << "\ndepth_scale: " << depthScale << "\nmin_range: " << o.minRange
        << "\nmax_range: " << o.maxRange << "\npose: [" << t.x() << ", " << t.y() << ", " << t.z()
        << ", " << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z()
        << "]  # camera to world: t, quaternion (w, x, y, z)\n";
    png.close();
    companion.close();
    png.commit();
    companion.commit();
  });
}

}  // namespace ompl_deform::estimation
