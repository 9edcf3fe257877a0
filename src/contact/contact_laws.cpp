#include "contact/contact_laws.h"

#include "contact/laws/registered_laws.h"
#include "contact/threaded_kernel.h"
#include "core/error.h"

namespace pdamp {
namespace {

template <class Law>
LawInfo info_of() {
  LawInfo info;
  info.model = Law::kModel;
  info.name = Law::kName;
  for (const char* n : Law::kHistoryNames) info.history_names.push_back(n);
  return info;
}

template <class N, class T>
ContactLaws laws_of(const Model& model) {
  using Kernel = ForceKernel<N, T>;
  ContactLaws laws;
  laws.normal = info_of<N>();
  laws.tangential = info_of<T>();
  laws.pairs = &Kernel::pairs;
  laws.walls = &Kernel::walls;
  laws.threaded = &ThreadedKernel<N, T>::pass;
  laws.stride = Kernel::kStride;
  laws.slot_names = kernel_slot_names();
  for (const std::string& n : laws.normal.history_names) laws.slot_names.push_back("normal law: " + n);
  for (const std::string& n : laws.tangential.history_names) laws.slot_names.push_back("tangential law: " + n);
  laws.description = std::string(N::kName) + ", " + T::kName;
  laws.summary = "  tangential: " + T::describe(model.contact) + "\n  normal: " + N::describe(model.contact) + "\n";
  laws.resolve_normal = &N::resolve;
  laws.resolve_tangential = &T::resolve;
  laws.contact_time = &N::contact_time;
  laws.step_limit = &T::step_limit;
  return laws;
}

template <class N, class... Ts>
bool select_tangential(const Model& model, LawList<Ts...>, ContactLaws& out) {
  return ((Ts::kModel == model.contact.tangential_model ? (out = laws_of<N, Ts>(model), true) : false) || ...);
}

template <class... Ns>
bool select_normal(const Model& model, LawList<Ns...>, ContactLaws& out, bool& normal_found) {
  return ((Ns::kModel == model.contact.normal_model && Ns::applies(model)
               ? (normal_found = true, select_tangential<Ns>(model, TangentialLaws{}, out))
               : false) ||
          ...);
}

template <class... Laws>
std::vector<LawInfo> infos(LawList<Laws...>) {
  return {info_of<Laws>()...};
}

template <class... Laws>
void validate_all(const Model& model, int chosen, LawList<Laws...>) {
  // Every row of the chosen number checks the deck (NMODEL 1's Hertz and Lee-Radok both).
  ((Laws::kModel == chosen ? Laws::validate(model) : void()), ...);
}

std::string known(const std::vector<LawInfo>& laws) {
  // Laws of one number (NMODEL 1: Hertz or Lee-Radok, by the materials) are listed together.
  std::string text;
  for (size_t k = 0; k < laws.size(); ++k) {
    if (k > 0 && laws[k].model == laws[k - 1].model) continue;
    std::string names;
    for (const LawInfo& l : laws)
      if (l.model == laws[k].model) names += (names.empty() ? "" : " or ") + l.name;
    text += (text.empty() ? "" : ", ") + std::to_string(laws[k].model) + " (" + names + ")";
  }
  return text;
}

}  // namespace

std::vector<LawInfo> registered_normal_laws() { return infos(NormalLaws{}); }
std::vector<LawInfo> registered_tangential_laws() { return infos(TangentialLaws{}); }

ContactLaws select_contact_laws(const Model& model) {
  const ContactSettings& s = model.contact;
  ContactLaws laws;
  bool normal_found = false;
  if (!select_normal(model, NormalLaws{}, laws, normal_found)) {
    if (!normal_found)
      throw InputError(s.where, "CONTACT_PARTICLE", "NMODEL",
                       "NMODEL " + std::to_string(s.normal_model) + " is not a normal contact law; the laws are " +
                           known(registered_normal_laws()));
    throw InputError(s.where, "CONTACT_PARTICLE", "TMODEL",
                     "TMODEL " + std::to_string(s.tangential_model) +
                         " is not a tangential contact law; the laws are " + known(registered_tangential_laws()));
  }
  validate_all(model, s.tangential_model, TangentialLaws{});
  validate_all(model, s.normal_model, NormalLaws{});
  return laws;
}

}  // namespace pdamp
