// The parameter table of `pdamp batch DECK --table FILE` (src/app/batch_table.cpp, compiled in
// here): read_batch_table, then validate_batch_table against a small fixed deck with the
// parameters RADIUS and NPART, which reads the deck once per row with its values as -D overrides.
// InputError is the answer to a bad table.
#include <cstddef>
#include <cstdint>
#include <fstream>

#include "app/batch_table.h"
#include "core/error.h"
#include "fuzz_input_file.h"

namespace {

// tests/data/errors/parameters_valid.k: spheres generated into a box, NPART of RADIUS.
const char* const kDeck = R"(*KEYWORD
*PARAMETER
R RADIUS  , 0.2
I NPART   , 3
*NODE
       1             0.0             0.0             0.0
*ELEMENT_MASS
       1       1             1.0
*MAT_RIGID
         1       1.0
*MAT_ELASTIC
         2      7.86   1.93e12      0.29
*PART
wall
         1         0         1
spheres
         2         0         2
*CAVITY_BOX
1, 1, 1, -1.0, -1.0, -1.0, 1.0, 1.0, 1.0
*PARTICLE_GENERATE
         2         1    &NPART   &RADIUS         7
*CONTROL_TERMINATION
       1.0
*END
)";

// Each row reads the deck: a few rows are enough to reach every check, and keep an input cheap.
constexpr size_t kMaxValidatedRows = 4;

const std::string& deck_path() {
  static const std::string path = [] {
    const std::string p = pdamp::fuzz::input_folder() + "/deck.k";
    std::ofstream(p) << kDeck;
    return p;
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& deck = deck_path();
  const std::string path = pdamp::fuzz::write_input(data, size, "table.csv");
  try {
    const pdamp::BatchTable table = pdamp::read_batch_table(path);
    if (table.rows.size() <= kMaxValidatedRows) pdamp::validate_batch_table(table, deck, 1);
  } catch (const pdamp::InputError&) {
  }
  return 0;
}
