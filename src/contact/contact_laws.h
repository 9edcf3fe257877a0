#pragma once
// The contact laws of a run, chosen once from NMODEL and TMODEL (laws/registered_laws.h): the
// compiled force passes, how each law completes the pair coefficients, its contact time for the
// time step, its step limit, its history slots with names and its description.
#include <string>
#include <vector>

#include "contact/force_kernel.h"
#include "contact/laws/material_pair.h"
#include "contact/pass_buffers.h"
#include "model/model.h"

namespace pdamp {

using PairPass = void (*)(ParticleState&, std::vector<PairEntry>&, ContactStore&, const ContactContext&, ContactWork&,
                          ContactWatch&);
using WallPass = void (*)(ParticleState&, std::vector<WallEntry>&, ContactStore&, const ContactContext&, ContactWork&,
                          ContactWatch&);
/// Pairs and walls on several threads, bit for bit the serial passes' results (threaded_kernel.h).
using ThreadedPass = void (*)(ParticleState&, NeighbourLists&, ContactStore&, const ContactContext&, ContactWork&,
                              ContactWatch&, PassBuffers&);

/// One registered law, as the run and the manual see it.
struct LawInfo {
  int model = 0;     ///< NMODEL or TMODEL
  std::string name;  ///< for the log
  std::vector<std::string> history_names;
};

struct ContactLaws {
  LawInfo normal, tangential;
  PairPass pairs = nullptr;
  WallPass walls = nullptr;
  ThreadedPass threaded = nullptr;
  int stride = 0;                       ///< history doubles per contact
  std::vector<std::string> slot_names;  ///< one per history double: the kernel's, then the laws'
  std::string description;              ///< "normal, tangential", for the log
  std::string summary;                  ///< the summary's lines for the two laws

  /// Completes the coefficients both laws need beyond the materials' (at step dt).
  void (*resolve_normal)(MaterialPair&, const ContactSettings&, double dt) = nullptr;
  void (*resolve_tangential)(MaterialPair&, const ContactSettings&, double dt) = nullptr;
  /// Duration of an impact at speed v of effective mass m* and radius R*.
  double (*contact_time)(double m_eff, double r_eff, const MaterialPair& pair, double v) = nullptr;
  /// The largest step the tangential law allows (infinity when it sets none).
  double (*step_limit)(const Model& model) = nullptr;
};

/// The laws the deck asks for, validated. Throws InputError naming *CONTACT_PARTICLE's field when
/// NMODEL or TMODEL names no law, or a law misses a coefficient it needs.
ContactLaws select_contact_laws(const Model& model);

/// Every registered law (for messages and the keyword manual).
std::vector<LawInfo> registered_normal_laws();
std::vector<LawInfo> registered_tangential_laws();

}  // namespace pdamp
