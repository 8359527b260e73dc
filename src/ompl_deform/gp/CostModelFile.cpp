// Model file I/O of CostModel; layout in docs/gp-model-format.md. A JSON header keeps the file
// self-describing, a raw little-endian payload keeps loading to a memcpy.

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "ompl_deform/gp/CostModel.h"
#include "ompl_deform/gp/GpError.h"
#include "ompl_deform/util/AtomicFileWriter.h"
#include "ompl_deform/util/Checksum.h"
#include "ompl_deform/util/InputFile.h"
#include "ompl_deform/util/IoError.h"

namespace ompl_deform::gp {
namespace {

const char* const kMagic = "ompl_deform_gp_model";
// Version 2 added the header field 'target', version 3 'features'; version 1 files are read as
// target "none", versions 1 and 2 as features "endpoints". Version 4 added line 3
// `header_checksum` and made both checksums the standard bytewise FNV-1a.
constexpr int kVersion = 4;
constexpr int kOldestVersion = 1;
constexpr int kFirstStandardChecksumVersion = 4;

/* Versions 1-3: FNV-1a over 64-bit words from the legacy start value. */
std::uint64_t legacyPayloadHash(const double* v, std::size_t n, std::uint64_t h) {
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t w;
    std::memcpy(&w, v + i, 8);
    h = util::fnv1a64Step(h, w);
  }
  return h;
}

/* Payload checksum of a file of \p version over \p n doubles, continuing from \p h. */
std::uint64_t payloadHash(int version, const double* v, std::size_t n, std::uint64_t h) {
  if (version < kFirstStandardChecksumVersion) return legacyPayloadHash(v, n, h);
  return util::fnv1a64(reinterpret_cast<const char*>(v), n * sizeof(double), h);
}

std::uint64_t payloadHashStart(int version) {
  return version < kFirstStandardChecksumVersion ? util::kLegacyFnvBasis : util::kFnv1a64Basis;
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw GpError(path + ": " + what);
}

}  // namespace

void CostModel::write(const std::string& path) const {
  std::vector<double> payload;
  const int n = size(), d = inputDim();
  payload.reserve(static_cast<size_t>(n) * (d + 1 + (full_ ? n + 1 : 0)));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < d; ++j) payload.push_back(inputs_(i, j));
  payload.insert(payload.end(), costs_.data(), costs_.data() + n);
  if (full_) {
    const Eigen::MatrixXd& l = full_->choleskyFactor();
    payload.insert(payload.end(), l.data(), l.data() + static_cast<size_t>(n) * n);
    payload.insert(payload.end(), full_->alpha().data(), full_->alpha().data() + n);
  }
  nlohmann::json h;
  h["object"] = object_;
  h["dataset_checksum"] = checksum_;
  h["dim"] = dim_;
  h["radius"] = radius_;
  h["strategy"] = toString(strategy_);
  h["kernel_option"] = kernelOption_;
  h["kernel"] = kernel_->toJson();
  h["log_noise"] = logNoise_;
  h["neighbors"] = neighbors_;
  h["target"] = {{"transform", target_.name()},
                 {"scale", target_.scale()},
                 {"back_transform", target_.backTransformName()}};
  h["features"] = TrajectoryFeatures::toString(featureKind_);
  h["local_iterations"] = localIterations_;
  h["training_mean"] = mean_;
  h["training_variance"] = var_;
  h["rows"] = n;
  h["input_dim"] = d;
  h["has_cholesky"] = static_cast<bool>(full_);
  h["byte_order"] = "little";
  h["payload_doubles"] = payload.size();
  h["payload_checksum"] = util::toHex(
      payloadHash(kVersion, payload.data(), payload.size(), payloadHashStart(kVersion)));
  h["training"] = {{"initial_lml", train_.initialLml},
                   {"final_lml", train_.finalLml},
                   {"evaluations", train_.evaluations},
                   {"seconds", train_.seconds}};
  try {
    const std::string head =
        std::string(kMagic) + " " + std::to_string(kVersion) + "\n" + h.dump() + "\n";
    util::AtomicFileWriter::write(path, [&](std::ostream& out) {
      out << head << "header_checksum " << util::toHex(util::fnv1a64(head.data(), head.size()))
          << "\n";
      out.write(reinterpret_cast<const char*>(payload.data()),
                static_cast<std::streamsize>(payload.size() * sizeof(double)));
      out << "\nend\n";
    });
  } catch (const std::runtime_error& e) {
    throw GpError(e.what());  // same message, the module's error type
  }
}

CostModelPtr CostModel::read(const std::string& path, const std::string& expectedObject) {
  std::uint64_t fileSize = 0;
  try {
    fileSize = util::InputFile::checkedSize(path, util::InputFile::kMaxDataBytes, "model file");
  } catch (const util::IoError& e) {
    throw GpError(e.what());
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open model file");
  std::string line, head;
  auto getLine = [&](int lineNo) {
    const auto got = util::InputFile::getLine(in, line);
    if (got == util::InputFile::Line::TooLong)
      fail(path, "line " + std::to_string(lineNo) + " is longer than " +
                     std::to_string(util::InputFile::kMaxLineBytes) + " bytes (not a GP model?)");
    if (got == util::InputFile::Line::End) return false;
    head += line + "\n";
    return true;
  };
  if (!getLine(1)) fail(path, "empty file, not a GP model");
  int version = -1;
  {
    char magic[64] = {0};
    if (std::sscanf(line.c_str(), "%63s %d", magic, &version) < 1 || kMagic != std::string(magic))
      fail(path, "line 1: not an ompl_deform GP model (expected '" + std::string(kMagic) + " " +
                     std::to_string(kVersion) + "')");
    if (version < kOldestVersion || version > kVersion)
      fail(path, "line 1: model format version " + std::to_string(version) + ", this build reads " +
                     std::to_string(kOldestVersion) + " to " + std::to_string(kVersion));
  }
  if (!getLine(2)) fail(path, "truncated: missing JSON header (line 2)");
  const std::string headerLine = line;
  if (version >= kFirstStandardChecksumVersion) {
    // Line 3 checks lines 1 and 2 before any header field is used.
    const std::string expected = util::toHex(util::fnv1a64(head.data(), head.size()));
    if (!getLine(3)) fail(path, "truncated: missing 'header_checksum' (line 3)");
    if (line.rfind("header_checksum ", 0) != 0)
      fail(path, "line 3: expected 'header_checksum <16 hex digits>'");
    if (line.substr(16) != expected)
      fail(path, "header checksum mismatch (lines 1-2 corrupt): line 3 says " + line.substr(16) +
                     ", the header gives " + expected);
  }
  const std::uint64_t remaining = fileSize - std::min<std::uint64_t>(fileSize, head.size());
  nlohmann::json h;
  try {
    h = nlohmann::json::parse(headerLine);
  } catch (const nlohmann::json::exception& e) {
    fail(path, std::string("line 2: header is not valid JSON (truncated?): ") + e.what());
  }
  CostModelPtr m(new CostModel());
  std::size_t count = 0;
  bool hasFactor = false;
  std::string sum;
  try {
    auto need = [&](const char* f) -> const nlohmann::json& {
      if (!h.contains(f)) fail(path, std::string("header field '") + f + "' is missing");
      return h.at(f);
    };
    m->object_ = need("object").get<std::string>();
    m->checksum_ = need("dataset_checksum").get<std::string>();
    m->dim_ = need("dim").get<int>();
    if (m->dim_ != 2 && m->dim_ != 3) fail(path, "header field 'dim' must be 2 or 3");
    m->radius_ = need("radius").get<double>();
    if (!(m->radius_ > 0) || !std::isfinite(m->radius_))
      fail(path, "header field 'radius' must be a finite number > 0");
    m->strategy_ = strategyFromString(need("strategy").get<std::string>());
    m->kernelOption_ = need("kernel_option").get<std::string>();
    m->kernel_ = Kernel::fromJson(need("kernel"));
    m->logNoise_ = need("log_noise").get<double>();
    if (!std::isfinite(m->logNoise_)) fail(path, "header field 'log_noise' must be finite");
    // An integer field in [lo, hi] (1e9, -1 or 2.5 name the field instead of failing later).
    auto integer = [&](const char* f, int lo, int hi) {
      const nlohmann::json& v = need(f);
      if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi)
        fail(path, std::string("header field '") + f + "' must be an integer in [" +
                       std::to_string(lo) + ", " + std::to_string(hi) + "], is " + v.dump());
      return v.get<int>();
    };
    m->neighbors_ = integer("neighbors", 1, kMaxNeighbors);
    if (version >= 2) {
      const nlohmann::json& t = need("target");
      auto field = [&](const char* f) -> const nlohmann::json& {
        if (!t.is_object() || !t.contains(f))
          fail(path, std::string("header field 'target.") + f + "' is missing");
        return t.at(f);
      };
      const std::string kind = field("transform").get<std::string>(),
                        back = field("back_transform").get<std::string>();
      const double scale = field("scale").get<double>();
      try {
        m->target_ = TargetTransform(TargetTransform::kindFromString(kind), scale,
                                     TargetTransform::backTransformFromString(back));
      } catch (const GpError& e) {
        fail(path, std::string("header field 'target': ") + e.what());
      }
      if (m->strategy_ == Strategy::InverseDistance &&
          m->target_.kind() != TargetTransform::Kind::None)
        fail(path, "header field 'target.transform' must be 'none' for an idw model");
    }
    if (version >= 3) {
      try {
        m->featureKind_ = TrajectoryFeatures::kindFromString(need("features").get<std::string>());
      } catch (const GpError& e) {
        fail(path, std::string("header field 'features': ") + e.what());
      }
      if (m->featureKind_ == FeatureKind::Chord && needsEndpoints(m->strategy_, m->kernelOption_))
        fail(path, "header field 'features' must be 'endpoints' for an idw or se_geodesic model");
    }
    m->localIterations_ = integer("local_iterations", 0, kMaxLocalIterations);
    m->mean_ = need("training_mean").get<double>();
    m->var_ = need("training_variance").get<double>();
    if (!std::isfinite(m->mean_) || !std::isfinite(m->var_) || m->var_ < 0)
      fail(path,
           "header fields 'training_mean'/'training_variance' must be finite, the "
           "variance >= 0");
    const int n = integer("rows", 1, std::numeric_limits<int>::max());
    if (need("input_dim").get<int>() != m->inputDim())
      fail(path, "header fields 'rows'/'input_dim' are inconsistent with 'dim'");
    // The payload must fit in the file before anything is allocated for it.
    if (!util::InputFile::fits(static_cast<std::uint64_t>(n), 8 * (m->inputDim() + 1), remaining))
      fail(path, "header field 'rows' = " + std::to_string(n) + " needs more than the " +
                     std::to_string(remaining) + " payload bytes in the file");
    if (need("byte_order").get<std::string>() != "little")
      fail(path, "header field 'byte_order' must be 'little'");
    hasFactor = need("has_cholesky").get<bool>();
    count = need("payload_doubles").get<std::size_t>();
    const std::size_t expected =
        static_cast<std::size_t>(n) * (m->inputDim() + 1 + (hasFactor ? n + 1 : 0));
    if (count != expected) fail(path, "header field 'payload_doubles' does not match 'rows'");
    if (!util::InputFile::fits(count, sizeof(double), remaining))
      fail(path, "truncated: header field 'payload_doubles' = " + std::to_string(count) +
                     " needs more than the " + std::to_string(remaining) + " bytes in the file");
    sum = need("payload_checksum").get<std::string>();
    m->inputs_.resize(n, m->inputDim());
    m->costs_.resize(n);
    if (h.contains("training")) {
      m->train_.initialLml = h["training"].value("initial_lml", 0.0);
      m->train_.finalLml = h["training"].value("final_lml", 0.0);
      m->train_.evaluations = h["training"].value("evaluations", 0);
      m->train_.seconds = h["training"].value("seconds", 0.0);
    }
  } catch (const nlohmann::json::exception& e) {
    fail(path, std::string("malformed header field: ") + e.what());
  } catch (const GpError& e) {
    const std::string w = e.what();
    if (w.rfind(path, 0) == 0) throw;
    fail(path, w);
  }
  if (!expectedObject.empty() && m->object_ != expectedObject)
    fail(path,
         "model was trained on object '" + m->object_ + "', expected '" + expectedObject + "'");
  // Read the payload straight into its destinations (no staging copy: multi-megabyte
  // buffers cost page faults), checksumming segment by segment.
  const int n = m->size(), d = m->inputDim();
  RowMatrix inputs(n, d);
  Eigen::MatrixXd lower;
  Eigen::VectorXd alpha;
  if (hasFactor) {
    lower.resize(n, n);
    alpha.resize(n);
  }
  std::vector<std::pair<double*, std::size_t>> segs{{inputs.data(), inputs.size()},
                                                    {m->costs_.data(), m->costs_.size()}};
  if (hasFactor) {
    segs.emplace_back(lower.data(), lower.size());
    segs.emplace_back(alpha.data(), alpha.size());
  }
  std::uint64_t hash = payloadHashStart(version);
  std::size_t got = 0;
  for (const auto& [ptr, len] : segs) {
    in.read(reinterpret_cast<char*>(ptr), static_cast<std::streamsize>(len * sizeof(double)));
    got += static_cast<std::size_t>(in.gcount());
    if (static_cast<std::size_t>(in.gcount()) != len * sizeof(double))
      fail(path, "truncated: payload has " + std::to_string(got) + " of " +
                     std::to_string(count * sizeof(double)) + " bytes");
    hash = payloadHash(version, ptr, len, hash);
  }
  char tailBytes[8] = {};
  in.read(tailBytes, sizeof tailBytes);  // "\nend\n" and nothing after it
  const std::string tail(tailBytes, static_cast<std::size_t>(in.gcount()));
  if (tail != "\nend\n") fail(path, "truncated or corrupt: missing 'end' marker after payload");
  if (util::toHex(hash) != sum) fail(path, "payload checksum mismatch (file corrupt)");
  m->inputs_ = inputs;
  if (!m->inputs_.allFinite() || !m->costs_.allFinite()) fail(path, "non-finite training data");
  if ((m->costs_.array() < 0).any()) fail(path, "negative training cost");
  m->setTargets();
  m->features_ = TrajectoryFeatures::embed(m->inputs_, m->dim_, m->featureKind_, m->radius_);
  m->build();
  if (m->strategy_ == Strategy::Full) {
    if (!hasFactor) fail(path, "GPF model without a stored Cholesky factor");
    m->full_ = std::make_unique<ExactGp>(*m->kernel_, m->logNoise_);
    m->full_->restore(m->features_, m->priorMean_, std::move(lower), std::move(alpha));
  }
  return m;
}

}  // namespace ompl_deform::gp
