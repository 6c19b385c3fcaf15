#include "hector/io/csv_log.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <limits>

#include "hector/common/error.h"

namespace hector::io {
namespace {

// longest "%.9g" text: sign, 9 digits, point, "e-308" -> 16; keep margin for the comma
constexpr std::size_t kMaxValueChars = 32;
constexpr std::size_t kTextBufferBytes = 1 << 16;

}  // namespace

CsvLog::~CsvLog() { Close(); }

int CsvLog::AddColumn(const std::string& name) {
  HECTOR_DEMAND(fd_ < 0);  // columns are fixed once the file is open
  HECTOR_DEMAND(!name.empty());
  HECTOR_DEMAND(name.find_first_of(",\"\r\n") == std::string::npos);
  for (const std::string& c : columns_) HECTOR_DEMAND(c != name);
  columns_.push_back(name);
  return static_cast<int>(columns_.size()) - 1;
}

int CsvLog::AddColumns(const std::vector<std::string>& names) {
  const int first = num_columns();
  for (const std::string& n : names) AddColumn(n);
  return first;
}

void CsvLog::Open(const std::string& path, int capacity_rows) {
  HECTOR_DEMAND(fd_ < 0);
  HECTOR_DEMAND(!columns_.empty());
  HECTOR_DEMAND(capacity_rows > 0);
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw ConfigError(path, 0, "", std::string("cannot create CSV log: ") + std::strerror(errno));
  }
  fd_ = fd;
  path_ = path;
  capacity_rows_ = capacity_rows;
  values_.assign(static_cast<std::size_t>(capacity_rows) * columns_.size(), 0.0);
  scratch_.assign(columns_.size(), 0.0);
  const std::size_t line_bytes = columns_.size() * kMaxValueChars + 2;
  text_.assign(std::max(kTextBufferBytes, 2 * line_bytes), '\0');
  rows_.store(0, std::memory_order_release);
  written_rows_ = 0;
  dropped_rows_ = 0;
  last_error_ = 0;

  // header line
  std::string header;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i > 0) header += ',';
    header += columns_[i];
  }
  header += '\n';
  if (!WriteAll(header.data(), header.size())) {
    const int error = last_error_;
    ::close(fd_);
    fd_ = -1;
    throw ConfigError(path, 0, "", std::string("cannot write CSV log: ") + std::strerror(error));
  }
}

double* CsvLog::ReserveRow() {
  HECTOR_DEMAND(fd_ >= 0);
  int rows = rows_.load(std::memory_order_relaxed);
  if (rows == capacity_rows_) {
    Flush();
    rows = rows_.load(std::memory_order_relaxed);
    if (rows == capacity_rows_) {
      // the file cannot take it: keep the older rows, count the loss
      ++dropped_rows_;
      return nullptr;
    }
  }
  return values_.data() + static_cast<std::size_t>(rows) * columns_.size();
}

void CsvLog::Append(std::span<const double> values) {
  HECTOR_ASSERT(static_cast<int>(values.size()) == num_columns());
  double* row = ReserveRow();
  if (row == nullptr) return;
  std::memcpy(row, values.data(), columns_.size() * sizeof(double));
  rows_.fetch_add(1, std::memory_order_release);
}

std::span<double> CsvLog::AppendRow() {
  double* row = ReserveRow();
  if (row == nullptr) {
    // dropped (counted in ReserveRow): the caller fills a scratch row nobody writes out
    return {scratch_.data(), scratch_.size()};
  }
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    row[i] = std::numeric_limits<double>::quiet_NaN();
  }
  rows_.fetch_add(1, std::memory_order_release);
  return {row, columns_.size()};
}

bool CsvLog::WriteAll(const char* data, std::size_t size) noexcept {
  while (size > 0) {
    const ssize_t n = ::write(fd_, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      last_error_ = errno;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool CsvLog::Flush() noexcept {
  if (fd_ < 0) return true;
  if (flushing_.exchange(true, std::memory_order_acq_rel)) return false;
  const int rows = rows_.load(std::memory_order_acquire);
  const std::size_t cols = columns_.size();
  const std::size_t line_bytes = cols * kMaxValueChars + 2;
  bool ok = true;
  std::size_t used = 0;
  int done = 0;  // rows fully handed to write()
  int formatted = 0;
  for (int r = 0; r < rows && ok; ++r) {
    if (text_.size() - used < line_bytes) {
      ok = WriteAll(text_.data(), used);
      if (ok) done = formatted;
      used = 0;
    }
    const double* row = values_.data() + static_cast<std::size_t>(r) * cols;
    for (std::size_t c = 0; c < cols && ok; ++c) {
      const int n = std::snprintf(text_.data() + used, kMaxValueChars,
                                  c + 1 < cols ? "%.9g," : "%.9g\n", row[c]);
      used += std::min(static_cast<std::size_t>(n > 0 ? n : 0), kMaxValueChars - 1);
    }
    ++formatted;
  }
  if (ok && used > 0) {
    ok = WriteAll(text_.data(), used);
    if (ok) done = formatted;
  }
  // drop the written rows from the buffer; rows appended meanwhile (none in a single thread)
  // and rows that failed to write move to the front
  const int now = rows_.load(std::memory_order_acquire);
  if (done > 0) {
    const std::size_t keep = static_cast<std::size_t>(now - done) * cols;
    if (keep > 0) {
      std::memmove(values_.data(), values_.data() + static_cast<std::size_t>(done) * cols,
                   keep * sizeof(double));
    }
    rows_.store(now - done, std::memory_order_release);
    written_rows_ += done;
  }
  flushing_.store(false, std::memory_order_release);
  return ok;
}

bool CsvLog::Close() noexcept {
  if (fd_ < 0) return true;
  const bool ok = Flush();
  const bool closed = ::close(fd_) == 0;
  if (!closed) last_error_ = errno;
  fd_ = -1;
  return ok && closed;
}

}  // namespace hector::io
