#include "core/series_writer.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "core/atomic_file.hpp"

namespace drillsim {

void write_series(h5::Writer& w, const std::string& group, const std::vector<SeriesColumn>& columns) {
  for (const SeriesColumn& c : columns) w.write(group + "/" + c.name, *c.values);
}

namespace {
std::string header_of(const std::vector<SeriesColumn>& columns) {
  std::string text;
  for (std::size_t c = 0; c < columns.size(); ++c) text += (c ? "," : "") + columns[c].name;
  return text + '\n';
}

/// Appends row k of the columns to `text`.
void append_row(std::string& text, const std::vector<SeriesColumn>& columns, std::size_t k,
                const SeriesCsvFormat& format) {
  for (std::size_t c = 0; c < columns.size(); ++c) {
    const double v = columns[c].factor * (*columns[c].values)[k];
    if (c) text += ',';
    if (!format.blank_non_finite || std::isfinite(v)) text += fmt::format("{:.{}g}", v, format.significant_digits);
  }
  text += '\n';
}

std::size_t rows_of(const std::vector<SeriesColumn>& columns) {
  return columns.empty() ? 0 : columns.front().values->size();
}
}  // namespace

std::string series_csv(const std::vector<SeriesColumn>& columns, const SeriesCsvFormat& format) {
  const std::size_t rows = rows_of(columns);
  std::string text = header_of(columns);
  text.reserve((rows + 1) * columns.size() * 14);
  for (std::size_t k = 0; k < rows; ++k) append_row(text, columns, k, format);
  return text;
}

void write_series_csv(const std::filesystem::path& file, const std::vector<SeriesColumn>& columns,
                      const SeriesCsvFormat& format) {
  write_atomically(file, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << header_of(columns);
    std::string row;
    for (std::size_t k = 0, rows = rows_of(columns); k < rows; ++k) {
      row.clear();
      append_row(row, columns, k, format);
      out << row;
    }
    out.flush();
    if (!out) throw std::runtime_error(fmt::format("cannot write {} (disk full?)", tmp.string()));
  });
}

}  // namespace drillsim
