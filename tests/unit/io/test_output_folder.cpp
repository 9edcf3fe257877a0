// Output folders belong to their owner (issue 12 item 1): pdamp writes into a new or empty folder,
// or one marked as an earlier pdamp run's, and never replaces or removes a file it did not write.
#include <catch2/catch.hpp>
#include <filesystem>

#include "core/error.h"
#include "io/output_folder.h"
#include "support/run_binary.h"
#include "support/temp_deck.h"

namespace fs = std::filesystem;
using pdamp::claim_output_folder;
using pdamp::InputError;
using pdamp::run_folder_layout;
using pdamp::test::read_file;
using pdamp::test::run_pdamp;
using pdamp::test::TempDir;

namespace {

// Four spheres dropping in a box on a grounded spring, every output on.
const char* kDeck =
    "*KEYWORD\n*PARAMETER\nR G, -9.81\n*NODE\n1\n*ELEMENT_MASS\n1, 1, 0.05\n*ELEMENT_SPRING_GROUND\n1, 1, 3, 2.0e4, "
    "1.0\n"
    "*BOUNDARY_SPC_NODE\n1, 0, 1, 1, 0, 1, 1, 1\n*MAT_ELASTIC\n1, 7860.0, 1.93e11, 0.29\n"
    "*MAT_RIGID\n2, 7860.0, 0.0, 0.0\n*PART\nballs\n1, 0, 1\n*PART\nwalls\n2, 0, 2\n"
    "*CAVITY_BOX\n1, 1, 2, 0, 0, 0, 0.01, 0.01, 0.02\n*PARTICLE_GENERATE\n1, 1, 4, 0.001, 7\n"
    "*CONTACT_PARTICLE\n0.3, 0.3, 1, 0.0, 2, 0.7\n*LOAD_BODY_GRAVITY\n0, 0, &G\n*CONTROL_TERMINATION\n2.0e-3\n"
    "*DATABASE_HISTORY_NODE\n1\n*DATABASE_NODOUT\n1.0e-4\n*DATABASE_GLSTAT\n1.0e-4\n*DATABASE_VTK\n1.0e-3\n"
    "*DATABASE_HDF5\n1.0e-3\n*DATABASE_RESTART\n1.0e-3\n*END\n";

bool refused_naming(const std::string& dir, bool force, const std::string& named) {
  try {
    claim_output_folder(dir, run_folder_layout(), force);
  } catch (const InputError& e) {
    return std::string(e.what()).find(named) != std::string::npos;
  }
  return false;
}

}  // namespace

TEST_CASE("output folder: a new or empty folder is claimed and marked", "[io][output_folder]") {
  TempDir dir;
  const std::string fresh = (dir / "a/b").string();
  claim_output_folder(fresh, run_folder_layout(), false);
  CHECK(fs::is_regular_file(fs::path(fresh) / pdamp::kOutputMarker));
  fs::create_directories(dir / "empty");
  claim_output_folder((dir / "empty").string(), run_folder_layout(), false);
  CHECK(fs::is_regular_file(dir / "empty" / pdamp::kOutputMarker));
  // Marked and holding only pdamp's outputs (frames, render, post-processing): claimed again.
  dir.write("empty/history.csv", "t\n");
  dir.write("empty/frames/particles_000003.vtp", "");
  dir.write("empty/render/frame_000003.png", "");
  dir.write("empty/ringdown.png", "");
  dir.write("empty/restart_000001.h5.tmp", "");
  claim_output_folder((dir / "empty").string(), run_folder_layout(), false);
}

TEST_CASE("output folder: what pdamp did not write is refused by name; --force writes beside it, never over it",
          "[io][output_folder]") {
  TempDir dir;
  const std::string mine = (dir / "mine").string();
  dir.write("mine/thesis.tex", "my thesis");
  CHECK(refused_naming(mine, false, "1 entry that pdamp did not write: thesis.tex"));
  CHECK_FALSE(fs::exists(fs::path(mine) / pdamp::kOutputMarker));  // refused: nothing written
  claim_output_folder(mine, run_folder_layout(), true);            // --force: beside it
  CHECK(read_file(fs::path(mine) / "thesis.tex") == "my thesis");

  // Unmarked, a file under an output's name is never replaced, even with --force.
  const std::string theirs = (dir / "theirs").string();
  dir.write("theirs/history.csv", "my own history");
  dir.write("theirs/results.h5", "my own results");
  CHECK(refused_naming(theirs, true, "under the names of its outputs: history.csv, results.h5"));
  CHECK_FALSE(fs::exists(fs::path(theirs) / pdamp::kOutputMarker));

  // Marked, a file of someone else's inside frames/ or a folder of theirs is named.
  const std::string run = (dir / "run").string();
  claim_output_folder(run, run_folder_layout(), false);
  dir.write("run/frames/notes.txt", "");
  dir.write("run/mine/data.csv", "");
  CHECK(refused_naming(run, false, "2 entries that pdamp did not write: frames/notes.txt, mine/"));
  // A link or a folder under an output's name is in the way, even with --force.
  fs::create_directories(dir / "run2" / "history.csv");
  CHECK(refused_naming((dir / "run2").string(), true, "run2 holds history.csv where pdamp writes its outputs"));
  // A file is not a folder.
  const std::string file = dir.write("afile", "x");
  CHECK(refused_naming(file, false, "is a file, not a folder"));
}

TEST_CASE("output folder: pdamp run refuses a folder of the user's (exit 2, every file untouched); --force keeps them",
          "[io][output_folder][app]") {
  TempDir dir;
  const std::string deck = dir.write("drop.k", kDeck);
  const fs::path mydir = dir / "mydir";
  dir.write("mydir/thesis.tex", "chapter 1");
  dir.write("mydir/history.csv", "my history");
  dir.write("mydir/results.h5", "my results");
  dir.write("mydir/frames/particles_000001.vtp", "my frame");
  const std::string run = "run " + deck + " -o " + mydir.string();
  for (const std::string force : {"", " --force"}) {
    const auto r = run_pdamp(run + force, dir.path());
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Contains("frames/particles_000001.vtp, history.csv, results.h5") &&
                          Catch::Contains("pdamp never replaces them, even with --force"));
    CHECK(read_file(mydir / "history.csv") == "my history");
    CHECK(read_file(mydir / "results.h5") == "my results");
    CHECK(read_file(mydir / "frames/particles_000001.vtp") == "my frame");
    CHECK_FALSE(fs::exists(mydir / "pdamp.log"));
    CHECK_FALSE(fs::exists(mydir / pdamp::kOutputMarker));
  }
  fs::rename(mydir / "history.csv", dir / "history.csv");
  fs::rename(mydir / "results.h5", dir / "results.h5");
  fs::rename(mydir / "frames/particles_000001.vtp", dir / "frame.vtp");
  auto r = run_pdamp(run, dir.path());
  CHECK(r.status == 2);
  CHECK_THAT(r.err,
             Catch::Contains("holds 1 entry that pdamp did not write: thesis.tex") && Catch::Contains("--force"));
  r = run_pdamp(run + " --force", dir.path());
  REQUIRE(r.status == 0);
  CHECK(read_file(mydir / "thesis.tex") == "chapter 1");
  CHECK(fs::exists(mydir / "history.csv"));
  CHECK(fs::exists(mydir / "frames/particles_000002.vtp"));
  // The folder is now pdamp's: a second run into it needs --force only for the thesis.
  CHECK(run_pdamp(run, dir.path()).status == 2);
  fs::rename(mydir / "thesis.tex", dir / "thesis.tex");
  r = run_pdamp(run, dir.path());
  CHECK(r.status == 0);
  CHECK(read_file(dir / "thesis.tex") == "chapter 1");
}

TEST_CASE("output folder: pdamp batch refuses a folder of the user's before any row runs", "[io][output_folder][app]") {
  TempDir dir;
  const std::string deck = dir.write("drop.k", kDeck);
  const std::string table = dir.write("params.csv", "name, G\nfirst, -9.81\nsecond, -1.62\n");
  dir.write("out/first/history.csv", "my history");
  const std::string batch = "batch " + deck + " --table " + table + " -o " + (dir / "out").string();
  auto r = run_pdamp(batch + " --force", dir.path());
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("first/history.csv"));
  CHECK(read_file(dir / "out/first/history.csv") == "my history");
  CHECK_FALSE(fs::exists(dir / "out/second"));
  fs::remove(dir / "out/first/history.csv");
  r = run_pdamp(batch, dir.path());
  CHECK(r.status == 0);
  CHECK(fs::is_regular_file(dir / "out/first" / pdamp::kOutputMarker));
  CHECK(fs::is_regular_file(dir / "out" / pdamp::kOutputMarker));
  CHECK(run_pdamp(batch, dir.path()).status == 0);  // again: every file there is pdamp's
}
