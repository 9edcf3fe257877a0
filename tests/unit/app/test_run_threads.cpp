// Threads give the same bytes: each deck runs at 1, 2 and 3 threads with every phase threaded
// (--thread-every-phase, so small decks take the threaded paths too, and the thread count is not
// capped at the cores: 3 threads on a 2-core machine is a team that does not divide the work
// evenly), and every output file but the log (timings) and results.h5 (HDF5 stamps its objects
// with times) must match byte for byte. Runs are a few thousand steps: oversubscribed threads
// wait for the scheduler at every step.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "support/file_text.h"
#include "support/run_binary.h"
#include "support/shell_quote.h"
#include "support/temp_deck.h"

namespace {

namespace fs = std::filesystem;
using pdamp::test::quoted;

/// Every file under `dir` but the log and results.h5, by path relative to it, sorted.
std::vector<fs::path> compared_files(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = entry.path().filename().string();
    if (name == "pdamp.log" || name == "results.h5") continue;
    files.push_back(fs::relative(entry.path(), dir));
  }
  std::sort(files.begin(), files.end());
  return files;
}

void check_same_bytes_for_thread_counts(const std::string& deck, const std::string& defines) {
  pdamp::test::TempDir dir;
  const fs::path source = fs::path(PDAMP_SOURCE_DIR) / deck;
  std::vector<fs::path> outputs;
  for (int threads : {1, 2, 3}) {
    const fs::path out = dir / ("threads_" + std::to_string(threads));
    const auto r =
        pdamp::test::run_pdamp("run " + quoted(source.string()) + " " + defines + " -o " + quoted(out.string()) +
                                   " --threads " + std::to_string(threads) + " --thread-every-phase",
                               dir.path());
    INFO(deck << " at " << threads << " threads: " << r.err);
    REQUIRE(r.status == 0);
    const std::string log = pdamp::test::read_file(out / "pdamp.log");
    CHECK(log.find("Threads: " + std::to_string(threads) + " asked") != std::string::npos);
    outputs.push_back(out);
  }
  const std::vector<fs::path> files = compared_files(outputs[0]);
  REQUIRE(files.size() >= 2);
  for (size_t t = 1; t < outputs.size(); ++t) {
    INFO(deck << ": " << outputs[t]);
    CHECK(compared_files(outputs[t]) == files);
    for (const fs::path& f : files) {
      INFO(f.string());
      CHECK(pdamp::test::read_file(outputs[t] / f) == pdamp::test::read_file(outputs[0] / f));
    }
  }
}

}  // namespace

TEST_CASE("threads: a dense settled bed of 1000 spheres, outputs byte-identical at 1, 2 and 3 threads", "[threads]") {
  check_same_bytes_for_thread_counts("tests/regression/decks/threads_settled_bed.k", "");
}

TEST_CASE("threads: the Table 1 damper (settle, release, ring-down), byte-identical at 1, 2 and 3 threads",
          "[threads]") {
  check_same_bytes_for_thread_counts("input_decks/table1/table1.k", "-D T_END=6e-4 -D T_SETTLE=3e-4");
}

TEST_CASE("threads: three cavity kinds (box, cylinder, faceted shell), byte-identical at 1, 2 and 3 threads",
          "[threads]") {
  check_same_bytes_for_thread_counts("tests/regression/decks/cavities_outputs.k", "-D T_END=1.5e-3");
}

TEST_CASE("threads: a centrifugal blade with Coriolis, byte-identical at 1, 2 and 3 threads", "[threads]") {
  check_same_bytes_for_thread_counts("input_decks/paper/centrifugal_blade.k", "-D T_END=3e-4 -D CORIOLIS=1");
}
