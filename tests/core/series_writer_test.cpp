// The one series writer: CSV with a header of the column names and one row per sample, at the
// requested significant digits; a factor converts units in the CSV only; non-finite values blank
// where asked. The HDF5 side writes each column as group/name, unscaled.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "core/series_writer.hpp"
#include "../test_dir.hpp"

using namespace drillsim;

TEST(SeriesWriter, CsvHasTheHeaderThenOneRowPerSample) {
  const std::vector<double> t{0.0, 0.5}, f{1.0 / 3.0, 2e6};
  const std::string csv = series_csv({{"time_s", &t}, {"force_N", &f}});
  EXPECT_EQ(csv, "time_s,force_N\n0,0.333333333\n0.5,2000000\n");
}

TEST(SeriesWriter, FactorScalesTheCsvAndNonFiniteCellsBlankWhenAsked) {
  const std::vector<double> rop{1.0 / 3600.0, std::numeric_limits<double>::quiet_NaN()};
  const std::vector<SeriesColumn> cols{{"rop_m_per_h", &rop, 3600.0}};
  EXPECT_EQ(series_csv(cols, {10, true}), "rop_m_per_h\n1\n\n");
  EXPECT_EQ(series_csv(cols, {10, false}), "rop_m_per_h\n1\nnan\n");
}

TEST(SeriesWriter, HdfColumnsAreTheUnscaledValuesUnderTheGroup) {
  const auto file = drillsim::testing::process_path("drillsim_series_writer_test.h5");
  const std::vector<double> t{0.0, 1.0, 2.0}, v{4.0, 5.0, 6.0};
  {
    h5::Writer w(file);
    write_series(w, "/series", {{"time_s", &t}, {"v_m_per_s", &v, 3.6}});
    w.commit();
  }
  const h5::Reader r(file);
  EXPECT_EQ(r.read("/series/time_s"), t);
  EXPECT_EQ(r.read("/series/v_m_per_s"), v);
  std::filesystem::remove(file);
}

TEST(SeriesWriter, StreamedCsvFileIsTheSameTextAsTheCsvString) {
  // write_series_csv writes row by row (a long cut's CSV is megabytes, never held whole): the file must be
  // byte for byte the text series_csv gives, blanks and factors included.
  std::vector<double> t, f;
  for (int k = 0; k < 3000; ++k) {
    t.push_back(1e-5 * k);
    f.push_back(k % 7 == 3 ? std::numeric_limits<double>::infinity() : -1.234567891e6 / (k + 1));
  }
  const std::vector<SeriesColumn> cols{{"time_s", &t}, {"force_kN", &f, 1e-3}};
  const auto file = drillsim::testing::process_path("drillsim_series_writer_test.csv");
  for (const SeriesCsvFormat format : {SeriesCsvFormat{9, false}, SeriesCsvFormat{10, true}}) {
    write_series_csv(file, cols, format);
    std::ifstream in(file, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text, series_csv(cols, format)) << format.significant_digits;
  }
  std::filesystem::remove(file);
}
