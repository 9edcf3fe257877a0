// Every deck shipped under input_decks/ reads, validates and builds its model: the examples of
// the keyword manual and the paper's decks stay valid as the reader changes.
#include <algorithm>
#include <catch2/catch.hpp>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "deck/deck_reader.h"

namespace fs = std::filesystem;

namespace {

const fs::path kDeckRoot = fs::path(PDAMP_SOURCE_DIR) / "input_decks";

// Files that are only ever included by another deck, and so are not decks of their own.
bool is_included_file(const fs::path& path) {
  const fs::path relative = path.lexically_relative(kDeckRoot);
  for (const fs::path& part : relative.parent_path())
    if (part == "include") return true;
  return relative == fs::path("table1") / "beam_and_cavity.k";
}

std::vector<fs::path> shipped_decks() {
  std::vector<fs::path> decks;
  if (!fs::is_directory(kDeckRoot)) return decks;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(kDeckRoot)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".k") continue;
    if (is_included_file(entry.path())) continue;
    decks.push_back(entry.path());
  }
  std::sort(decks.begin(), decks.end());
  return decks;
}

}  // namespace

TEST_CASE("every shipped deck reads without an error", "[deck][decks]") {
  const std::vector<fs::path> decks = shipped_decks();
  INFO("decks under " << kDeckRoot.string());
  REQUIRE_FALSE(decks.empty());
  for (const fs::path& deck : decks) {
    try {
      pdamp::read_deck(deck.string());
      SUCCEED(deck.string());
    } catch (const std::exception& e) {
      FAIL_CHECK(deck.string() << " does not read: " << e.what());
    }
  }
}

TEST_CASE("included files are told apart from decks", "[deck][decks]") {
  CHECK(is_included_file(kDeckRoot / "examples" / "include" / "host_structure.k"));
  CHECK(is_included_file(kDeckRoot / "table1" / "beam_and_cavity.k"));
  CHECK_FALSE(is_included_file(kDeckRoot / "table1" / "table1.k"));
  CHECK_FALSE(is_included_file(kDeckRoot / "examples" / "structure.k"));
}
