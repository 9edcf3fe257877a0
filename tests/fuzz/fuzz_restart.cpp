// A restart file through read_restart (src/io/restart_writer.h), as `pdamp run --restart FILE`
// reads it. The bytes are an HDF5 file, so much of what this reaches is libhdf5 itself; the seeds
// are real restart files (scripts/fuzz.sh writes them with a short run). InputError is the answer
// to a file that is not a pdamp restart file.
#include <cstddef>
#include <cstdint>

#include "core/error.h"
#include "fuzz_input_file.h"
#include "io/restart_writer.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = pdamp::fuzz::write_input(data, size, "restart_000000.h5");
  try {
    const pdamp::RestartData restart = pdamp::read_restart(path);
    (void)restart;
  } catch (const pdamp::InputError&) {
  }
  return 0;
}
