// A deck file through what `pdamp check` does (src/app/main.cpp): read and build the model, select
// the contact laws, write the summary, choose the time step. InputError is the answer to bad input;
// any other exception escaping, a crash, a sanitizer report or a hang is a bug.
#include <cstddef>
#include <cstdint>
#include <sstream>

#include "contact/contact_laws.h"
#include "core/error.h"
#include "deck/deck_reader.h"
#include "fuzz_input_file.h"
#include "model/model_summary.h"
#include "solver/time_step.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = pdamp::fuzz::write_input(data, size, "deck.k");
  try {
    const pdamp::Model model = pdamp::read_deck(path);
    const pdamp::ContactLaws laws = pdamp::select_contact_laws(model);
    std::ostringstream summary;
    pdamp::write_model_summary(model, laws.summary, summary);
    const pdamp::TimeStepChoice step = pdamp::choose_time_step(model);
    (void)step;
  } catch (const pdamp::InputError&) {
  }
  return 0;
}
