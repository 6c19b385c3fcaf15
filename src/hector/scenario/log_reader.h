// Reading a run's CSV log (log.csv, written by the closed loop, closed_loop.h) back: its
// header, which columns hold data, and the whole table of values. The figures (plots.h) are
// drawn from what this reads.
#pragma once

#include <string>
#include <vector>

namespace hector::scenario {

/// Names in the header line of a CSV file, in order (surrounding spaces trimmed). Empty with
/// *error set (if error is not null) when the file cannot be read or has no header.
std::vector<std::string> ReadCsvHeader(const std::string& csv_path, std::string* error);

/// Header columns of a CSV file that hold at least one finite value (NaN-only columns, such
/// as MPC columns of a run that never reached the MPC, are left out: gnuplot stops a script
/// on a plot with no valid point). Empty with *error set when the file cannot be read.
std::vector<std::string> ReadCsvColumnsWithData(const std::string& csv_path, std::string* error);

/// A CSV log read whole (values by column, then row). A field that is empty or not a number,
/// and the missing fields of a short row, are NaN.
struct CsvTable {
  std::vector<std::string> columns;          // header names, in order
  std::vector<std::vector<double>> values;   // values[column][row], one entry per data row

  /// Number of data rows.
  int num_rows() const { return values.empty() ? 0 : static_cast<int>(values.front().size()); }
  /// Index of the column `name`, or -1 when the header has none.
  int Find(const std::string& name) const;
  /// The values of the column `name` (one per row), or nullptr when the header has none.
  const std::vector<double>* Column(const std::string& name) const;
};

/// Reads a whole CSV file: the header and every row's values. Empty (no columns) with *error
/// set (if error is not null) when the file cannot be read or has no header.
CsvTable ReadCsvTable(const std::string& csv_path, std::string* error);

/// Columns of a table that hold at least one finite value, in header order (as
/// ReadCsvColumnsWithData for the file).
std::vector<std::string> ColumnsWithData(const CsvTable& table);

}  // namespace hector::scenario
