#pragma once
// history.csv and energy.csv (deck.md section 4).
#include <fstream>
#include <memory>
#include <string>

#include "io/output_writer.h"

namespace pdamp {

class Model;

/// `t`, then per history node N: N.ux N.uy N.uz N.vx N.vy N.vz N.ax N.ay N.az, and N.rx N.ry N.rz
/// for a node that carries a cavity (the particles' total force on its cavities).
/// `resume_rows` >= 0 on a restart: keep the header and that many rows of the existing file, then append.
std::unique_ptr<OutputWriter> make_history_writer(const Model& model, const std::string& path,
                                                  long long resume_rows = -1);

/// `t, ke_particles, ke_structure, pe_springs, pe_contact, pe_body, w_external, e_dashpot,
/// e_pp_normal, e_pp_friction, e_pw_normal, e_pw_friction, e_balance`.
std::unique_ptr<OutputWriter> make_energy_writer(const Model& model, const std::string& path,
                                                 long long resume_rows = -1);

/// Numbers in CSV: shortest text that reads back as the same double, so files are exact and
/// byte-identical between runs.
std::string csv_number(double value);

}  // namespace pdamp
