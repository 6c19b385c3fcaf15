// Reading a run's CSV log (log.csv, written by the closed loop, closed_loop.h) back: its
// header and which columns hold data. The figures (plots.h) are drawn from what this reads.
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

}  // namespace hector::scenario
