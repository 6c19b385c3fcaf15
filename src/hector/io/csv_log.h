// CSV log for the run loop (STYLE.md section 5: logging writes into a preallocated buffer that
// is flushed outside the tick). Columns are declared at setup with their unit in the name
// ("com_x_m", "tau_left_knee_Nm"); rows of doubles go into a fixed-capacity buffer without
// heap allocation; the buffer is written to the file by Flush(), when it is full, and on
// destruction. Output: one header line, comma separated, values "%.9g" ("nan", "inf" for
// non-finite), readable by pandas.read_csv and PlotJuggler (put the time column first).
//
// Usage:
//   io::CsvLog log;
//   const int t = log.AddColumn("t_s");
//   const int x = log.AddColumn("com_x_m");
//   log.Open("out/walk.csv", 8192);          // setup: allocates, writes the header
//   ...                                      // each logged tick:
//   std::span<double> row = log.AppendRow(); // NaN-filled
//   row[t] = time; row[x] = com.x();
//   ...
//   log.Flush();                             // between ticks, in exception/signal handlers
//
// Flush() never throws and never allocates: it formats with snprintf into a preallocated text
// buffer and writes with write(2), so the runner may call it from a signal handler (a flush
// that interrupts another flush of the same log returns false instead of re-entering).
#pragma once

#include <atomic>
#include <span>
#include <string>
#include <vector>

namespace hector::io {

class CsvLog {
 public:
  /// Default buffer size in rows.
  static constexpr int kDefaultCapacityRows = 4096;

  CsvLog() = default;
  /// Flushes the buffered rows and closes the file.
  ~CsvLog();
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;

  /// Declares a column (before Open()); returns its index in a row. Names must be unique,
  /// non-empty and free of commas, quotes and line breaks (HECTOR_DEMAND).
  int AddColumn(const std::string& name);
  /// Declares several columns; returns the index of the first.
  int AddColumns(const std::vector<std::string>& names);

  /// Creates/truncates path, writes the header and allocates capacity_rows rows. Throws
  /// ConfigError naming the path if the file cannot be created.
  void Open(const std::string& path, int capacity_rows = kDefaultCapacityRows);

  /// Appends a row with values for every column (size num_columns()). No heap allocation;
  /// if the buffer is full it is flushed to the file first (I/O in the caller's context: size
  /// the capacity or call Flush() between ticks to keep it out of the tick).
  void Append(std::span<const double> values);
  /// Appends a NaN-filled row and returns it for filling by column index. The span is valid
  /// until the next AppendRow()/Append()/Flush(). No heap allocation (flushes when full).
  std::span<double> AppendRow();

  /// Writes every buffered row to the file. Returns false on a write error (rows stay in the
  /// buffer for a later retry) or when called re-entrantly. noexcept, allocation-free.
  bool Flush() noexcept;
  /// Flushes and closes the file; later appends are a bug (HECTOR_DEMAND).
  bool Close() noexcept;

  bool is_open() const { return fd_ >= 0; }
  int num_columns() const { return static_cast<int>(columns_.size()); }
  const std::vector<std::string>& columns() const { return columns_; }
  int capacity_rows() const { return capacity_rows_; }
  /// Rows in the buffer, not yet written.
  int buffered_rows() const { return rows_.load(std::memory_order_acquire); }
  /// Rows written to the file so far.
  long long written_rows() const { return written_rows_; }
  /// Rows dropped because the buffer was full and the file could not be written.
  long long dropped_rows() const { return dropped_rows_; }
  /// errno of the last failed write, 0 if none.
  int last_error() const { return last_error_; }
  const std::string& path() const { return path_; }

 private:
  double* ReserveRow();
  bool WriteAll(const char* data, std::size_t size) noexcept;

  std::vector<std::string> columns_;
  std::string path_;
  int fd_ = -1;
  int capacity_rows_ = 0;
  std::vector<double> values_;  // capacity_rows_ x num_columns(), row-major
  std::vector<double> scratch_;  // row handed out when a row has to be dropped
  std::vector<char> text_;      // formatting buffer for Flush()
  std::atomic<int> rows_{0};    // committed rows in values_
  std::atomic<bool> flushing_{false};
  long long written_rows_ = 0;
  long long dropped_rows_ = 0;
  int last_error_ = 0;
};

}  // namespace hector::io
