// A batch killed part way (kill -9) and run again takes up where it stopped (issue 12 item 7):
// every row that ended keeps its result and is not run again, the rows cut short run from their
// start, and at the end every row's outputs and the summary are the undisturbed batch's bytes.
#include <catch2/catch.hpp>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <string>

#include "support/file_text.h"
#include "support/run_binary.h"
#include "support/signal_run.h"
#include "support/temp_deck.h"

namespace fs = std::filesystem;
using pdamp::test::read_file;
using pdamp::test::run_and_signal;
using pdamp::test::run_pdamp;
using pdamp::test::TempDir;

namespace {

// Ten spheres shaken in a box, gravity G, 0.02 s: a few tenths of a second a row (the deck of
// scripts/soak.sh batch).
std::string shaken_box() { return read_file(fs::path(PDAMP_SOURCE_DIR) / "input_decks/studies/soak/shaken_box.k"); }

constexpr int kRows = 10;

std::string table() {
  std::string t = "G\n";
  for (int k = 1; k <= kRows; ++k) t += std::to_string(-500 * k) + "\n";
  return t;
}

std::string row_folder(int k) {
  char name[16];
  std::snprintf(name, sizeof name, "row_%03d", k);
  return name;
}

/// The rows that had a result file in `out` (ended before the kill).
std::set<int> ended_rows(const fs::path& out) {
  std::set<int> rows;
  for (int k = 1; k <= kRows; ++k)
    if (fs::exists(out / row_folder(k) / "batch_row.txt")) rows.insert(k);
  return rows;
}

}  // namespace

TEST_CASE("batch resume: killed twice with kill -9 and run again, no row is lost or run twice",
          "[app][batch][signal]") {
  TempDir dir;
  const std::string deck = dir.write("shaken.k", shaken_box()), params = dir.write("params.csv", table());
  const fs::path calm = dir / "calm", killed = dir / "killed";
  REQUIRE(run_pdamp("batch " + deck + " --table " + params + " -j 2 -o " + calm.string(), dir.path()).status == 0);

  const std::string batch = "batch " + deck + " --table " + params + " -j 2 -o " + killed.string();
  std::map<int, int> finished_runs;  // row -> times its run ended, over every invocation
  std::set<int> before;
  const std::regex ran("row ([0-9]+) \\(row_[0-9]+\\): ok, [0-9.e+-]+ s"),
      kept("row ([0-9]+) \\(row_[0-9]+\\): ok, kept from an earlier batch");
  auto tally = [&](const std::string& out, const std::set<int>& had_results) {
    std::set<int> kept_now;
    for (std::sregex_iterator m(out.begin(), out.end(), ran), end; m != end; ++m) ++finished_runs[std::stoi((*m)[1])];
    for (std::sregex_iterator m(out.begin(), out.end(), kept), end; m != end; ++m) kept_now.insert(std::stoi((*m)[1]));
    CHECK(kept_now == had_results);  // exactly the rows that had ended are kept
  };
  // Killed once row 3, then row 7 has ended (each invocation starts from the rows not yet ended).
  for (int wait_row : {3, 7}) {
    CHECK(run_and_signal(batch, "KILL", killed / row_folder(wait_row) / "batch_row.txt", dir.path()) == 137);
    tally(read_file(dir / "stdout.txt"), before);
    before = ended_rows(killed);
    INFO("killed after row " << wait_row << "; rows ended: " << before.size());
    CHECK(before.count(wait_row) == 1);
    CHECK(before.size() < static_cast<size_t>(kRows));
  }
  const auto last = run_pdamp(batch, dir.path());
  REQUIRE(last.status == 0);
  tally(last.out, before);
  for (int k = 1; k <= kRows; ++k) {
    INFO("row " << k);
    CHECK(finished_runs[k] == 1);
    for (const char* file : {"history.csv", "energy.csv"})
      CHECK(read_file(killed / row_folder(k) / file) == read_file(calm / row_folder(k) / file));
  }
  CHECK(read_file(killed / "summary.csv") == read_file(calm / "summary.csv"));
  CHECK_THAT(read_file(killed / "batch.log"), Catch::Contains("kept from an earlier batch into this folder"));
}

TEST_CASE("batch resume: a row whose deck or values changed runs again", "[app][batch]") {
  TempDir dir;
  const std::string deck = dir.write("shaken.k", shaken_box());
  const std::string params = dir.write("params.csv", "G\n-500\n-1000\n");
  const std::string batch = "batch " + deck + " --table " + params + " -o " + (dir / "out").string();
  REQUIRE(run_pdamp(batch, dir.path()).status == 0);
  auto r = run_pdamp(batch, dir.path());
  CHECK_THAT(r.out, Catch::Contains("row 1 (row_001): ok, kept") && Catch::Contains("row 2 (row_002): ok, kept"));
  dir.write("params.csv", "G\n-500\n-1500\n");  // row 2's value
  r = run_pdamp(batch, dir.path());
  CHECK_THAT(r.out, Catch::Contains("row 1 (row_001): ok, kept"));
  CHECK_THAT(r.out, !Catch::Contains("row 2 (row_002): ok, kept"));
  std::string other = shaken_box();
  other.replace(other.find("0.3, 0.3, 3"), 11, "0.2, 0.3, 3");  // the friction of every row
  dir.write("shaken.k", other);
  r = run_pdamp(batch, dir.path());
  CHECK_THAT(r.out, !Catch::Contains("kept"));
}
