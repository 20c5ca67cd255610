/// read_csv: the format (comments, header, blank lines, whitespace) and every documented error.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/core/config_error.hpp"
#include "io/study/csv_table.hpp"

namespace fs = std::filesystem;
using theo::read_csv;

namespace {

/// Writes `text` to a fresh file in the temporary directory and returns its path.
fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "theo_test_csv_table";
  fs::create_directories(dir);
  const fs::path file = dir / name;
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

}  // namespace

TEST_CASE("csv: comments, blank lines, whitespace, CRLF, BOM, signs and extra columns") {
  const auto file = write_file("good.csv",
                               "\xEF\xBB\xBF# Source: made up for the test\r\n"
                               "\r\n"
                               "  # indented comment\n"
                               " mach , cd,note_code \n"
                               "0, 0.25 ,1\n"
                               "\n"
                               "+1.5,-2e-3,\t7\r\n"
                               "# trailing comment\n"
                               "3.0E1,.5,8\n");
  const auto t = read_csv(file, {"mach", "cd"});
  CHECK(t.file == file);
  CHECK(t.names == std::vector<std::string>{"mach", "cd", "note_code"});
  CHECK(t.rows() == 3);
  CHECK(t.column("mach") == std::vector<double>{0.0, 1.5, 30.0});
  CHECK(t.column("cd") == std::vector<double>{0.25, -2e-3, 0.5});
  CHECK(t.column("note_code") == std::vector<double>{1.0, 7.0, 8.0});
  CHECK_THROWS_WITH(t.column("alpha"), Catch::Contains(file.string() + ": no column 'alpha'") &&
                                           Catch::Contains("mach, cd, note_code"));
}

TEST_CASE("csv: missing file and directory") {
  const fs::path missing = fs::temp_directory_path() / "theo_test_csv_table" / "nope.csv";
  CHECK_THROWS_WITH(read_csv(missing, {}), Catch::Contains(missing.string()) && Catch::Contains("does not exist"));
  const fs::path dir = write_file("x.csv", "a\n1\n").parent_path();
  CHECK_THROWS_WITH(read_csv(dir, {}), Catch::Contains("is a directory"));
}

TEST_CASE("csv: header errors name the file, line and column") {
  const auto missing = write_file("missing_col.csv", "# c\nmach,cd\n0,1\n");
  CHECK_THROWS_WITH(read_csv(missing, {"mach", "cd_total"}),
                    Catch::Contains(missing.string() + ":2: missing required column 'cd_total'") &&
                        Catch::Contains("header has: mach, cd"));
  const auto dup = write_file("dup.csv", "a,b,a\n1,2,3\n");
  CHECK_THROWS_WITH(read_csv(dup, {}), Catch::Contains(dup.string() + ":1: header names column 'a' twice"));
  const auto empty_name = write_file("empty_name.csv", "a,,c\n1,2,3\n");
  CHECK_THROWS_WITH(read_csv(empty_name, {}), Catch::Contains(":1: header has an empty column name (column 2)"));
  const auto no_header = write_file("no_header.csv", "# only comments\n\n");
  CHECK_THROWS_WITH(read_csv(no_header, {}), Catch::Contains(no_header.string() + ": no header line"));
  const auto no_rows = write_file("no_rows.csv", "# c\na,b\n# nothing\n");
  CHECK_THROWS_WITH(read_csv(no_rows, {}), Catch::Contains(no_rows.string() + ":2: no data rows"));
}

TEST_CASE("csv: row errors name the file, line, column and text") {
  const auto count = write_file("count.csv", "a,b,c\n1,2,3\n# c\n1,2\n");
  CHECK_THROWS_WITH(read_csv(count, {}),
                    Catch::Contains(count.string() + ":4: 2 fields but the header (line 1) has 3 columns"));
  const auto trailing = write_file("trailing.csv", "a,b\n1,2,\n");
  CHECK_THROWS_WITH(read_csv(trailing, {}), Catch::Contains(":2: 3 fields but the header (line 1) has 2 columns"));
  const auto word = write_file("word.csv", "a,b\n1,2\n\n3,abc\n");
  CHECK_THROWS_WITH(read_csv(word, {}),
                    Catch::Contains(word.string() + ":4: column 'b': 'abc' is not a number"));
  const auto junk = write_file("junk.csv", "a,b\n1,2.5x\n");
  CHECK_THROWS_WITH(read_csv(junk, {}), Catch::Contains(":2: column 'b': '2.5x' is not a number"));
  const auto blank = write_file("blank.csv", "a,b\n1, \n");
  CHECK_THROWS_WITH(read_csv(blank, {}), Catch::Contains(":2: column 'b': empty field"));
  const auto nan = write_file("nan.csv", "a,b\nnan,1\n");
  CHECK_THROWS_WITH(read_csv(nan, {}), Catch::Contains(":2: column 'a': 'nan' is not finite"));
  const auto inf = write_file("inf.csv", "a,b\n1,-inf\n");
  CHECK_THROWS_WITH(read_csv(inf, {}), Catch::Contains(":2: column 'b': '-inf' is not finite"));
  const auto huge = write_file("huge.csv", "a\n1e999\n");
  CHECK_THROWS_WITH(read_csv(huge, {}), Catch::Contains(":2: column 'a': '1e999' is out of the range"));
  const auto comma = write_file("decimal_comma.csv", "a;b\n1;2\n");
  CHECK_THROWS_WITH(read_csv(comma, {}), Catch::Contains(":2: column 'a;b': '1;2' is not a number"));
  CHECK_THROWS_AS(read_csv(word, {}), theo::ConfigError);
}

TEST_CASE("csv: table_from_csv builds a Table1D and reports bad abscissae with the file") {
  const auto good = write_file("thrust.csv", "# t [s], F [N]\ntime_s,thrust_n,isp_s\n0,100,300\n10,200,301\n");
  const auto t = theo::table_from_csv(good, "time_s", "thrust_n");
  CHECK(t.at(5.0) == 150.0);
  const auto bad = write_file("thrust_bad.csv", "time_s,thrust_n\n0,100\n0,200\n");
  CHECK_THROWS_WITH(theo::table_from_csv(bad, "time_s", "thrust_n"),
                    Catch::Contains(bad.string() + " (thrust_n vs time_s): row 2") &&
                        Catch::Contains("strictly increasing"));
  CHECK_THROWS_WITH(theo::table_from_csv(good, "time_s", "mass_kg"),
                    Catch::Contains("missing required column 'mass_kg'"));
}
