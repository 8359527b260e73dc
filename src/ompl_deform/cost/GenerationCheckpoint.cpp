#include "ompl_deform/cost/GenerationCheckpoint.h"
#include "ompl_deform/cost/CostError.h"

#include "ompl_deform/util/InputFile.h"
#include "ompl_deform/util/IoError.h"
#include "ompl_deform/util/NumberParser.h"
#include "ompl_deform/util/OutputFile.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>

namespace ompl_deform::cost {
namespace {

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
  throw CostError(path + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + what);
}

std::string firstLine() {
  return std::string(GenerationCheckpoint::kMagic) + " " +
         std::to_string(GenerationCheckpoint::kVersion);
}

}  // namespace

GenerationCheckpoint::GenerationCheckpoint(std::string path, std::string header, int inputDim,
                                           int rows)
    : path_(std::move(path)), header_(std::move(header)), inputDim_(inputDim), rows_(rows) {
  if (header_.find('\n') != std::string::npos)
    throw CostError("GenerationCheckpoint: the header must be a single line");
  if (inputDim_ < 1 || rows_ < 1)
    throw CostError("GenerationCheckpoint: inputDim and rows must be >= 1");
}

GenerationCheckpoint::~GenerationCheckpoint() { close(); }

std::vector<TrajectoryRecord> GenerationCheckpoint::open() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (file_) throw CostError(path_ + ": checkpoint is already open");
  std::vector<TrajectoryRecord> records;
  std::string text;
  util::rethrowAs<CostError>([&] {
    util::OutputFile::checkTarget(path_);  // a FIFO or device would block or be replaced
    if (std::ifstream(path_, std::ios::binary))
      text = util::InputFile::readAll(path_, util::InputFile::kMaxDataBytes, "checkpoint");
  });
  const std::string head = firstLine() + "\n" + header_ + "\n";
  if (text.empty()) {
    file_ = std::fopen(path_.c_str(), "wb");
    if (!file_) fail(path_, 0, std::string("cannot create checkpoint: ") + std::strerror(errno));
    if (std::fputs(head.c_str(), file_) < 0 || std::fflush(file_) != 0)
      fail(path_, 0, "cannot write checkpoint header");
    return records;
  }
  // Header: the first two lines must be complete and match this run.
  const size_t e1 = text.find('\n');
  const size_t e2 = e1 == std::string::npos ? e1 : text.find('\n', e1 + 1);
  if (e1 == std::string::npos || text.compare(0, e1, firstLine()) != 0)
    fail(path_, 1,
         "not a generation checkpoint (expected '" + firstLine() +
             "'); delete it or choose another --out");
  if (e2 == std::string::npos || text.compare(e1 + 1, e2 - e1 - 1, header_) != 0)
    fail(path_, 2,
         "checkpoint was written by a run with different settings; rerun the same command to "
         "resume it, or delete the file to start afresh.\n  checkpoint: " +
             text.substr(e1 + 1, e2 == std::string::npos ? std::string::npos : e2 - e1 - 1) +
             "\n  this run:   " + header_);
  size_t pos = e2 + 1, good = pos;
  int lineNo = 2;
  std::set<std::uint64_t> seen;
  const int values = rows_ * (inputDim_ + 1);
  while (pos < text.size()) {
    const size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;  // torn last line (interrupted write): dropped
    ++lineNo;
    const std::string line = text.substr(pos, end - pos);
    if (line.compare(0, 5, "traj ") != 0) fail(path_, lineNo, "expected 'traj <id> ...'");
    using util::NumberParser;
    std::string_view rest = std::string_view(line).substr(5);
    unsigned long long id = 0;
    if (NumberParser::parseUnsigned(NumberParser::nextToken(rest), id) != NumberParser::Status::Ok)
      fail(path_, lineNo, "trajectory id is not an integer");
    TrajectoryRecord r;
    r.id = id;
    r.inputs.resize(rows_, inputDim_);
    r.costs.resize(rows_);
    for (int k = 0; k < values; ++k) {
      double v = 0;
      if (NumberParser::parseDouble(NumberParser::nextToken(rest), v) != NumberParser::Status::Ok)
        fail(path_, lineNo,
             "expected " + std::to_string(values) + " finite values after the id, value " +
                 std::to_string(k + 1) + " is missing or unreadable");
      const int row = k / (inputDim_ + 1), col = k % (inputDim_ + 1);
      if (col < inputDim_)
        r.inputs(row, col) = v;
      else
        r.costs[row] = v;
    }
    if (!NumberParser::nextToken(rest).empty())
      fail(path_, lineNo, "more than " + std::to_string(values) + " values after the id");
    if (seen.insert(r.id).second) records.push_back(std::move(r));
    pos = end + 1;
    good = pos;
  }
  if (good < text.size() && ::truncate(path_.c_str(), static_cast<off_t>(good)) != 0)
    fail(path_, 0, std::string("cannot drop the torn last line: ") + std::strerror(errno));
  file_ = std::fopen(path_.c_str(), "ab");
  if (!file_) fail(path_, 0, std::string("cannot open checkpoint: ") + std::strerror(errno));
  return records;
}

void GenerationCheckpoint::append(const TrajectoryRecord& record) {
  if (record.inputs.rows() != rows_ || record.inputs.cols() != inputDim_ ||
      record.costs.size() != rows_)
    throw CostError(path_ + ": record of trajectory " + std::to_string(record.id) +
                    " has the wrong shape");
  std::string line = "traj " + std::to_string(record.id);
  char buf[40];
  for (int i = 0; i < rows_; ++i) {
    for (int j = 0; j < inputDim_; ++j) {
      std::snprintf(buf, sizeof buf, " %.17g", record.inputs(i, j));
      line += buf;
    }
    std::snprintf(buf, sizeof buf, " %.17g", record.costs[i]);
    line += buf;
  }
  line += '\n';
  std::lock_guard<std::mutex> lock(mutex_);
  if (!file_) throw CostError(path_ + ": checkpoint is not open");
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0)
    fail(path_, 0, "cannot append to checkpoint (disk full?)");
  ::fdatasync(::fileno(file_));
}

void GenerationCheckpoint::close() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (file_) std::fclose(file_);
  file_ = nullptr;
}

void GenerationCheckpoint::remove() {
  close();
  std::remove(path_.c_str());
}

}  // namespace ompl_deform::cost
