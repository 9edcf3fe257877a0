// core/error.h: InputError's what() is `file:line: *KEYWORD: field NAME: message`, leaving out the
// parts that are empty, with each part kept for the caller; RunError is a separate kind (the
// command line maps InputError to exit status 2 and RunError to 1).
#include <catch2/catch.hpp>
#include <stdexcept>
#include <string>

#include "core/error.h"

using pdamp::InputError;
using pdamp::RunError;
using pdamp::SourceLocation;

TEST_CASE("error: InputError composes file, line, keyword and field before the message", "[core][error]") {
  const InputError e(SourceLocation{"decks/box.k", 12}, "NODE", "NID", "must be > 0");
  CHECK(std::string(e.what()) == "decks/box.k:12: *NODE: field NID: must be > 0");
  CHECK(e.where().file == "decks/box.k");
  CHECK(e.where().line == 12);
  CHECK(e.keyword() == "NODE");
  CHECK(e.field() == "NID");
  CHECK(e.message() == "must be > 0");
}

TEST_CASE("error: InputError leaves out the parts that are empty", "[core][error]") {
  CHECK(std::string(InputError({"box.k", 3}, "", "NID", "m").what()) == "box.k:3: field NID: m");
  CHECK(std::string(InputError({"box.k", 3}, "PART", "", "m").what()) == "box.k:3: *PART: m");
  CHECK(std::string(InputError({"", 0}, "PART", "PID", "m").what()) == "*PART: field PID: m");
  CHECK(std::string(InputError({"", 0}, "", "", "just this").what()) == "just this");
  const InputError plain("--node 0: expected a node id > 0");
  CHECK(std::string(plain.what()) == "--node 0: expected a node id > 0");
  CHECK(plain.message() == "--node 0: expected a node id > 0");
  CHECK(plain.where().file.empty());
  CHECK(plain.where().line == 0);
  CHECK(plain.keyword().empty());
  CHECK(plain.field().empty());
}

TEST_CASE("error: InputError and RunError are runtime errors of different kinds", "[core][error]") {
  const RunError run("the time step is too large");
  CHECK(std::string(run.what()) == "the time step is too large");
  const std::runtime_error& as_runtime = run;
  CHECK(dynamic_cast<const InputError*>(&as_runtime) == nullptr);
  const InputError input("bad");
  const std::runtime_error& input_as_runtime = input;
  CHECK(dynamic_cast<const RunError*>(&input_as_runtime) == nullptr);
  CHECK_THROWS_AS(throw InputError("x"), std::runtime_error);
  CHECK_THROWS_AS(throw RunError("x"), std::runtime_error);
}
