// `pdamp run` end to end: the outputs it writes, the same bytes on every run, and a failing run
// that stops with exit status 1, a clear message, and what it had written kept.
#include <catch2/catch.hpp>
#include <filesystem>

#include "support/run_binary.h"
#include "support/temp_deck.h"

namespace fs = std::filesystem;
using pdamp::test::read_file;
using pdamp::test::run_pdamp;
using pdamp::test::TempDir;

namespace {

// Ten spheres dropped into a box on a massive spring: particles, structure and both CSV outputs.
std::string drop_deck(const std::string& timestep, const std::string& gravity = "-9.81") {
  return "*KEYWORD\n*TITLE\ndrop\n*NODE\n1\n*ELEMENT_MASS\n1, 1, 0.05\n*ELEMENT_SPRING_GROUND\n1, 1, 3, 2.0e4, 1.0\n"
         "*BOUNDARY_SPC_NODE\n1, 0, 1, 1, 0, 1, 1, 1\n*MAT_ELASTIC\n1, 7860.0, 1.93e11, 0.29\n"
         "*MAT_RIGID\n2, 7860.0, 0.0, 0.0\n*PART\nballs\n1, 0, 1\n*PART\nwalls\n2, 0, 2\n"
         "*CAVITY_BOX\n1, 1, 2, 0, 0, 0, 0.01, 0.01, 0.02\n*PARTICLE_GENERATE\n1, 1, 10, 0.001, 7\n"
         "*CONTACT_PARTICLE\n0.3, 0.3, 1, 0.0, 2, 0.7\n*LOAD_BODY_GRAVITY\n0, 0, " +
         gravity +
         "\n"
         "*CONTROL_TERMINATION\n0.01\n*CONTROL_TIMESTEP\n" +
         timestep +
         "\n*DATABASE_HISTORY_NODE\n1, 2\n"
         "*DATABASE_NODOUT\n1.0e-4\n*DATABASE_GLSTAT\n1.0e-4\n*END\n";
}

}  // namespace

TEST_CASE("run: writes history.csv, energy.csv and pdamp.log beside the deck", "[app][run]") {
  TempDir dir;
  const std::string deck = dir.write("drop.k", drop_deck("0.0"));
  const auto r = run_pdamp("run " + deck, dir.path());
  REQUIRE(r.status == 0);
  const fs::path out = dir.path() / "drop";  // the deck's name without extension, beside it
  const std::string history = read_file(out / "history.csv");
  CHECK(history.rfind("t,1.ux,1.uy,1.uz,1.vx,1.vy,1.vz,1.ax,1.ay,1.az,1.rx,1.ry,1.rz,2.ux,", 0) == 0);
  CHECK(std::count(history.begin(), history.end(), '\n') == 102);  // header, t = 0 and 100 outputs
  const std::string energy = read_file(out / "energy.csv");
  CHECK(energy.rfind("t,ke_particles,ke_structure,pe_springs,pe_contact,pe_body,w_external,e_dashpot,"
                     "e_pp_normal,e_pp_friction,e_pw_normal,e_pw_friction,e_balance\n",
                     0) == 0);
  const std::string log = read_file(out / "pdamp.log");
  CHECK_THAT(log, Catch::Contains("Time step:") && Catch::Contains("particle-steps per second") &&
                      Catch::Contains("e_balance") && Catch::Contains("contact forces"));
  // One progress line in the log every 10 %.
  size_t progress_lines = 0;
  for (size_t at = log.find("Progress:"); at != std::string::npos; at = log.find("Progress:", at + 1)) ++progress_lines;
  CHECK(progress_lines == 9);
}

TEST_CASE("run: the same deck gives the same bytes, for any thread count", "[app][run]") {
  TempDir dir;
  const std::string deck = dir.write("drop.k", drop_deck("0.0"));
  REQUIRE(run_pdamp("run " + deck + " -o " + (dir.path() / "a").string(), dir.path()).status == 0);
  REQUIRE(run_pdamp("run " + deck + " -o " + (dir.path() / "b").string() + " --threads 2", dir.path()).status == 0);
  for (const char* file : {"history.csv", "energy.csv"}) {
    INFO(file);
    const std::string a = read_file(dir.path() / "a" / file), b = read_file(dir.path() / "b" / file);
    CHECK(!a.empty());
    CHECK(a == b);
  }
}

TEST_CASE("run: a failing run exits 1, says why, and keeps what it wrote", "[app][run]") {
  TempDir dir;
  // Spheres falling at 1000 g with a step hundreds of times too large: the overlap check stops the run.
  const std::string deck = dir.write("drop.k", drop_deck("3.0e-4", "-9810.0"));
  const auto r = run_pdamp("run " + deck, dir.path());
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Catch::Contains("run failed") && Catch::Contains("t = ") && Catch::Contains("particle") &&
                        Catch::Contains("time step is too large"));
  const fs::path out = dir.path() / "drop";
  CHECK(read_file(out / "history.csv").size() > 100);
  CHECK_THAT(read_file(out / "pdamp.log"), Catch::Contains("Run failed"));
}

TEST_CASE("run: bad arguments exit 2 and write nothing", "[app][run]") {
  TempDir dir;
  const std::string deck = dir.write("drop.k", drop_deck("0.0"));
  CHECK(run_pdamp("run " + deck + " --threads zero", dir.path()).status == 2);
  CHECK(run_pdamp("run " + deck + " --bogus 1", dir.path()).status == 2);
  CHECK(run_pdamp("run", dir.path()).status == 2);
  CHECK_FALSE(fs::exists(dir.path() / "drop"));
}
