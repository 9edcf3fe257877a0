// post/csv_table.h: named columns from a CSV with a header; every error names the file, and the
// line and column where there is one.
#include <catch2/catch.hpp>
#include <functional>
#include <string>

#include "core/error.h"
#include "post/csv_table.h"
#include "support/temp_deck.h"

using Catch::Matchers::Contains;
using pdamp::InputError;
using pdamp::test::TempDir;
using namespace pdamp::post;

TEST_CASE("csv table: reads named columns, all or some", "[post][csv]") {
  TempDir dir;
  const std::string path = dir.write("h.csv", "t, 1.ux ,1.uz\n0,1.5,2\n0.5,-1e-3,3.0D2\n\n1,+4,5\r\n");
  const CsvTable all = read_csv_table(path);
  REQUIRE(all.names == std::vector<std::string>{"t", "1.ux", "1.uz"});
  REQUIRE(all.rows() == 3);
  CHECK(all.column("1.ux") == std::vector<double>{1.5, -1e-3, 4.0});
  CHECK(all.column("1.uz")[1] == 300.0);  // Fortran D exponent
  CHECK(all.column("1.uz")[2] == 5.0);    // CRLF
  const CsvTable some = read_csv_table(path, {"1.uz"});
  CHECK(some.column("1.uz").size() == 3);
  CHECK(some.column("t").empty());
  CHECK(read_csv_header(path) == all.names);
}

TEST_CASE("csv table: errors name the file, the line and the column", "[post][csv]") {
  TempDir dir;
  auto message = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string missing = (dir.path() / "nope.csv").string();
  CHECK_THAT(message([&] { read_csv_table(missing); }), Contains(missing) && Contains("cannot open"));
  const std::string empty = dir.write("empty.csv", "\n\n");
  CHECK_THAT(message([&] { read_csv_table(empty); }), Contains("empty.csv") && Contains("empty"));
  const std::string bad = dir.write("bad.csv", "t,a,b\n0,1,2\n1,x1,2\n");
  CHECK_THAT(message([&] { read_csv_table(bad); }), Contains("bad.csv:3:") && Contains("column a") && Contains("'x1'"));
  // A column that is not parsed is not checked.
  CHECK_NOTHROW(read_csv_table(bad, {"b"}));
  const std::string short_row = dir.write("short.csv", "t,a,b\n0,1,2\n1,2\n");
  CHECK_THAT(message([&] { read_csv_table(short_row); }),
             Contains("short.csv:3:") && Contains("2 fields") && Contains("truncated"));
  const std::string nan = dir.write("nan.csv", "t,a\n0,nan\n");
  CHECK_THAT(message([&] { read_csv_table(nan); }),
             Contains("nan.csv:2:") && Contains("column a") && Contains("finite"));
  const std::string noname = dir.write("noname.csv", "t,,b\n");
  CHECK_THAT(message([&] { read_csv_table(noname); }), Contains("noname.csv:1:") && Contains("column 2 has no name"));
  const std::string twice = dir.write("twice.csv", "t,a,a\n");
  CHECK_THAT(message([&] { read_csv_table(twice); }), Contains("twice.csv:1:") && Contains("'a' appears twice"));
  const std::string good = dir.write("good.csv", "t,a\n0,1\n");
  CHECK_THAT(message([&] { read_csv_table(good, {"zz"}); }),
             Contains("good.csv") && Contains("no column 'zz'") && Contains("t, a"));
  CHECK_THAT(message([&] { read_csv_table(good).column("q"); }), Contains("good.csv") && Contains("'q'"));
}
