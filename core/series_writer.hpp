#pragma once
// One writer for the time series of every run (cut, drill, UCS and tension curves): the columns as
// datasets of one HDF5 group, and as CSV text (a header of the column names, one row per sample).
#include <filesystem>
#include <string>
#include <vector>

#include "core/hdf5_io.hpp"

namespace drillsim {

/// One column of a series: its name (with its unit, e.g. "time_s") and its values; `factor`
/// multiplies them in the CSV (a unit conversion, 1 for SI).
struct SeriesColumn {
  std::string name;
  const std::vector<double>* values = nullptr;
  double factor = 1.0;
};

struct SeriesCsvFormat {
  int significant_digits = 9;     // {:.Ng}
  bool blank_non_finite = false;  // an empty cell for NaN or ±inf (else "nan", "inf")
};

/// Writes each column as the dataset group/name (its values as they are; `factor` is for the CSV).
void write_series(h5::Writer& w, const std::string& group, const std::vector<SeriesColumn>& columns);

/// The columns as CSV text. Columns are of equal length (the first one's rows are written).
std::string series_csv(const std::vector<SeriesColumn>& columns, const SeriesCsvFormat& format = {});

/// The same text written to `file` atomically (atomic_file.hpp), one row at a time: the whole text is
/// never held in memory (a long cut's series is megabytes of CSV).
void write_series_csv(const std::filesystem::path& file, const std::vector<SeriesColumn>& columns,
                      const SeriesCsvFormat& format = {});

}  // namespace drillsim
