// The EPW reader on the public Chicago TMY3 year of ../shared/weather (read in place)
// and on small files made to break one rule each. Reference figures were computed from
// the same file independently (Python's csv module, columns 14–16 summed; timestamps
// by datetime), as stated beside each.
#include "skyleaf/core/error.h"
#include "skyleaf/core/utc_time.h"
#include "skyleaf/weather/epw_reader.h"
#include "test_util.h"

#include <gtest/gtest.h>

#include <numeric>
#include <string>

using namespace skyleaf;

namespace {

const std::string kChicago = std::string(SKYLEAF_SHARED_DIR) + "/weather/USA_IL_Chicago-OHare.Intl.AP.725300_TMY3.epw";

constexpr const char* kHeader =
    "LOCATION,Testville,ST,XYZ,TMY3,123456,41.98,-87.92,-6.0,201.0\n"
    "DESIGN CONDITIONS,0\n"
    "TYPICAL/EXTREME PERIODS,0\n"
    "GROUND TEMPERATURES,0\n"
    "HOLIDAYS/DAYLIGHT SAVINGS,No,0,0,0\n"
    "COMMENTS 1,a \"stray quote, as real comments have\n"
    "COMMENTS 2,\n";

// One data row with the given date, hour and irradiances; the other fields as in TMY3.
std::string row(int year, int month, int day, int hour, const std::string& ghi, const std::string& dni,
                const std::string& dhi) {
  return std::to_string(year) + "," + std::to_string(month) + "," + std::to_string(day) + "," + std::to_string(hour) +
         ",0,?9?9,-12.2,-16.1,73,99500,0,0,218," + ghi + "," + dni + "," + dhi +
         ",0,0,0,0,270,2.6,9,9,24.1,2740,9,999999999,40,0.0000,0,88,999.000,999.0,99.0\n";
}

// A one-day file (1/1, 24 hourly rows) whose row `edit_hour` is replaced by `edited`.
std::string one_day(int edit_hour = 0, const std::string& edited = "") {
  std::string text = std::string(kHeader) + "DATA PERIODS,1,1,Data,Sunday, 1/ 1, 1/ 1\n";
  for (int h = 1; h <= 24; ++h) {
    const bool day = h >= 8 && h <= 16;
    text += h == edit_hour ? edited : row(2001, 1, 1, h, day ? "300" : "0", day ? "400" : "0", day ? "100" : "0");
  }
  return text;
}

std::string message_of(const std::string& text, const EpwOptions& options = {}) {
  try {
    parse_epw(text, "test.epw", options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST(EpwReader, ChicagoTypicalYear) {
  const WeatherSeries w = read_epw(kChicago);
  EXPECT_EQ(w.source, kChicago);
  EXPECT_EQ(w.station, "Chicago Ohare Intl Ap, IL, USA (WMO 725300)");
  EXPECT_DOUBLE_EQ(w.site.latitude_deg, 41.98);
  EXPECT_DOUBLE_EQ(w.site.longitude_deg, -87.92);
  EXPECT_DOUBLE_EQ(w.site.elevation_m, 201.0);
  EXPECT_DOUBLE_EQ(w.utc_offset_hours, -6.0);
  ASSERT_EQ(w.steps.size(), 8760u);
  EXPECT_EQ(w.repairs.skipped_missing, 0u);
  // Sums of columns 14, 15, 16 over the 8760 rows (Python csv): Wh m-2 over the year.
  double ghi = 0, dni = 0, dhi = 0;
  for (const WeatherStep& s : w.steps) ghi += s.ghi_w_m2, dni += s.dni_w_m2, dhi += s.dhi_w_m2;
  EXPECT_DOUBLE_EQ(ghi, 1406646.0);
  EXPECT_DOUBLE_EQ(dni, 1294257.0);
  EXPECT_DOUBLE_EQ(dhi, 660253.0);
  // Row 1 (line 9) is 1986-01-01 hour 1: 00:00–01:00 local standard time, UTC−6.
  EXPECT_EQ(format_utc_time(w.steps[0].start), "1986-01-01T06:00:00Z");
  EXPECT_EQ(format_utc_time(w.steps[0].sun_at()), "1986-01-01T06:30:00Z");
  EXPECT_EQ(w.steps[0].line, 9u);
  // Line 4009 is 1979-06-16 hour 17, GHI 389, DNI 400, DHI 188, 30.6 °C, 98600 Pa:
  // the hour 16:00–17:00 local, 22:00–23:00 UTC (datetime: 298418400).
  const WeatherStep& june = w.steps[4000];
  EXPECT_EQ(june.line, 4009u);
  EXPECT_DOUBLE_EQ(june.start.unix_seconds, 298418400.0);
  EXPECT_DOUBLE_EQ(june.end.unix_seconds - june.start.unix_seconds, 3600.0);
  EXPECT_DOUBLE_EQ(june.ghi_w_m2, 389.0);
  EXPECT_DOUBLE_EQ(june.dni_w_m2, 400.0);
  EXPECT_DOUBLE_EQ(june.dhi_w_m2, 188.0);
  ASSERT_TRUE(june.dry_bulb_c && june.pressure_mbar);
  EXPECT_DOUBLE_EQ(*june.dry_bulb_c, 30.6);
  EXPECT_DOUBLE_EQ(*june.pressure_mbar, 986.0);
  // The last row is 1981-12-31 hour 24: each row keeps its own year.
  EXPECT_EQ(format_utc_time(w.steps.back().end), "1982-01-01T06:00:00Z");
}

TEST(EpwReader, TypicalYearMonthsFromOtherYearsFollowOn) {
  // Jan 31 of 1986 then Feb 1 of 1977, as TMY3 does.
  std::string text = std::string(kHeader) + "DATA PERIODS,1,1,Data,Sunday, 1/31, 2/ 1\n";
  for (int h = 1; h <= 24; ++h) text += row(1986, 1, 31, h, "0", "0", "0");
  for (int h = 1; h <= 24; ++h) text += row(1977, 2, 1, h, "0", "0", "0");
  const WeatherSeries w = parse_epw(text, "t.epw");
  ASSERT_EQ(w.steps.size(), 48u);
  EXPECT_EQ(format_utc_time(w.steps[24].start), "1977-02-01T06:00:00Z");
}

TEST(EpwReader, LeftOutLeapDayIsNoGap) {
  std::string text = std::string(kHeader) + "DATA PERIODS,1,1,Data,Sunday, 2/28, 3/ 1\n";
  for (int h = 1; h <= 24; ++h) text += row(1980, 2, 28, h, "0", "0", "0");
  for (int h = 1; h <= 24; ++h) text += row(1980, 3, 1, h, "0", "0", "0");
  EXPECT_EQ(parse_epw(text, "t.epw").steps.size(), 48u);
}

TEST(EpwReader, CrlfAndByteOrderMark) {
  std::string text = "\xEF\xBB\xBF" + one_day();
  std::string crlf;
  for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  EXPECT_EQ(parse_epw(crlf, "t.epw").steps.size(), 24u);
}

TEST(EpwReader, MissingIrradianceIsAnErrorOrCountedWhenSkipped) {
  const std::string text = one_day(10, row(2001, 1, 1, 10, "300", "9999", "100"));
  EXPECT_EQ(message_of(text),
            "test.epw:18: missing direct normal irradiance (9999); use --skip-missing to leave such hours out");
  EpwOptions skip;
  skip.skip_missing = true;
  const WeatherSeries w = parse_epw(text, "test.epw", skip);
  EXPECT_EQ(w.steps.size(), 23u);
  EXPECT_EQ(w.repairs.skipped_missing, 1u);
  EXPECT_EQ(w.repairs.first_skipped_line, 18u);
}

TEST(EpwReader, BadRowsNameTheLineAndWhatWasExpected) {
  EXPECT_EQ(message_of(one_day(9, row(2001, 1, 1, 9, "-5", "0", "0"))),
            "test.epw:17: global horizontal irradiance (field 14) = -5: expected ≥ 0 Wh m-2");
  EXPECT_EQ(message_of(one_day(9, row(2001, 1, 1, 9, "5000", "0", "0"))),
            "test.epw:17: global horizontal irradiance (field 14) = 5000: expected at most 2000 Wh m-2 in an hour, or 9999 "
            "for missing");
  EXPECT_EQ(message_of(one_day(9, row(2001, 1, 1, 9, "100", "0", "120"))),
            "test.epw:17: diffuse horizontal irradiance 120 exceeds global horizontal 100 Wh m-2");
  EXPECT_EQ(message_of(one_day(9, row(2001, 1, 1, 9, "1x", "0", "0"))),
            "test.epw:17: global horizontal irradiance (field 14): expected a number, got '1x'");
  EXPECT_EQ(message_of(one_day(9, row(2001, 1, 1, 10, "0", "0", "0"))),
            "test.epw:17: rows out of order or with a gap: after 1/1 hour 8 (line 16) expected 1/1 hour 9, got 1/1 hour 10");
  EXPECT_EQ(message_of(one_day(9, row(2001, 1, 1, 25, "0", "0", "0"))),
            "test.epw:17: hour (field 4): expected a whole number 1 … 24, got '25'");
  EXPECT_EQ(message_of(one_day(9, "2001,1,1,9,0\n")), "test.epw:17: a data row has 5 fields, expected 35");
  EXPECT_EQ(message_of(one_day(1, row(2001, 2, 30, 1, "0", "0", "0"))), "test.epw:9: date 2001-2-30 does not exist");
}

TEST(EpwReader, AStationNameThatIsNotUtf8IsRefused) {
  std::string text = kHeader;
  text.replace(text.find("Testville"), 9, "M\xFCnchen");  // Latin-1 ü: the summary JSON could not hold it
  EXPECT_NE(message_of(text).find("test.epw:1: the LOCATION station name is not UTF-8 text (byte 0xFC"), std::string::npos)
      << message_of(text);
}

TEST(EpwReader, HeadersThatLie) {
  std::string text = one_day();
  // Truncated: the file stops before the declared end of its data period.
  EXPECT_EQ(message_of(text.substr(0, text.rfind("2001,1,1,20"))),
            "test.epw:27: the file ends at 1/1 hour 19, but DATA PERIODS (line 8) declares data to 1/1 hour 24: "
            "truncated or mislabelled");
  std::string late = text;
  late.replace(late.find(" 1/ 1, 1/ 1"), 11, " 1/ 2, 1/ 2");
  EXPECT_EQ(message_of(late),
            "test.epw:9: the first row is 1/1 hour 1, but DATA PERIODS (line 8) starts at 1/2 hour 1");
  std::string lat = text;
  lat.replace(lat.find("41.98"), 5, "95.00");
  EXPECT_EQ(message_of(lat), "test.epw:1: LOCATION latitude (field 7) = 95.00: expected -90 … 90");
  std::string subhourly = text;
  subhourly.replace(subhourly.find("DATA PERIODS,1,1"), 16, "DATA PERIODS,1,4");
  EXPECT_EQ(message_of(subhourly),
            "test.epw:8: DATA PERIODS: 4 records per hour; only hourly EPW files (1 per hour) are read");
  EXPECT_EQ(message_of("x,y\n"),
            "test.epw:1: expected the EPW header 'LOCATION,city,state,country,source,WMO,latitude,longitude,time "
            "zone,elevation'");
  EXPECT_EQ(message_of(kHeader), "test.epw:7: no DATA PERIODS header line before the data");
  EXPECT_EQ(message_of(""), "test.epw: empty file, expected an EPW weather file");
  EXPECT_THROW(read_epw("/nonexistent/x.epw"), InputError);
}
