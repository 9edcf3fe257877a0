// The measured FRF of `pdamp frf --measured FILE` (src/app/frf_command.cpp reads it with
// post::read_csv_table and the columns freq and amplitude), and the same file read whole, as
// `pdamp plot` and the ring-down read their CSV files. InputError is the answer to a bad file.
#include <cstddef>
#include <cstdint>

#include "core/error.h"
#include "fuzz_input_file.h"
#include "post/csv_table.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = pdamp::fuzz::write_input(data, size, "measured.csv");
  try {
    const pdamp::post::CsvTable measured = pdamp::post::read_csv_table(path, {"freq", "amplitude"});
    if (measured.column("freq").size() != measured.rows()) __builtin_trap();
  } catch (const pdamp::InputError&) {
  }
  try {
    const pdamp::post::CsvTable all = pdamp::post::read_csv_table(path);
    for (const auto& column : all.columns)
      if (column.size() != all.rows()) __builtin_trap();  // every column read, all of one length
  } catch (const pdamp::InputError&) {
  }
  return 0;
}
