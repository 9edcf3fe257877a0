// The contact-law registry: every NMODEL/TMODEL pair it lists is selectable, its history layout is
// named slot by slot, and a deck asking for a law that does not exist, or leaving out what a law
// needs, is refused naming the field.
#include <catch2/catch.hpp>
#include <string>

#include "contact/contact_laws.h"
#include "contact/laws/lee_radok.h"
#include "contact/laws/mindlin.h"
#include "core/error.h"

using namespace pdamp;

namespace {

Model model_with(int nmodel, int tmodel) {
  Model m;
  Material steel;
  steel.id = 1;
  steel.youngs_modulus = 2e11;
  steel.poisson_ratio = 0.3;
  m.materials = {steel};
  m.contact.normal_model = nmodel;
  m.contact.tangential_model = tmodel;
  m.contact.restitution_given = true;
  m.contact.restitution = 0.8;
  m.contact.viscous_friction = 1.0;
  m.contact.normal_stiffness = 1e6;
  m.contact.where = SourceLocation{"deck.k", 12};
  return m;
}

std::string error_of(const Model& m) {
  try {
    select_contact_laws(m);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("contact laws: every registered pair is selectable, with one name per history slot", "[laws][registry]") {
  int pairs = 0;
  for (const LawInfo& n : registered_normal_laws())
    for (const LawInfo& t : registered_tangential_laws()) {
      const ContactLaws laws = select_contact_laws(model_with(n.model, t.model));
      CHECK(laws.normal.model == n.model);
      CHECK(laws.tangential.name == t.name);
      CHECK(laws.stride == HistorySlot::kCount + static_cast<int>(laws.normal.history_names.size()) +
                               static_cast<int>(laws.tangential.history_names.size()));
      CHECK(laws.slot_names.size() == static_cast<size_t>(laws.stride));
      CHECK(laws.pairs != nullptr);
      CHECK(laws.walls != nullptr);
      ++pairs;
    }
  CHECK(pairs == 12);  // Hertz, Lee-Radok, restitution-damped Hertz, linear spring x 3 tangential laws
}

TEST_CASE("contact laws: NMODEL 1 is Lee-Radok when a material is viscoelastic, else Hertz", "[laws][registry]") {
  Model m = model_with(1, 3);
  CHECK(select_contact_laws(m).normal.name == "Hertz");
  m.materials[0].kind = MaterialKind::ViscoelasticMaxwell3;
  m.materials[0].long_term_modulus = 1e11;
  m.materials[0].relaxation_time = 1e-6;
  const ContactLaws laws = select_contact_laws(m);
  CHECK(laws.normal.name == LeeRadokNormal::kName);
  CHECK(laws.tangential.name == MindlinTangential::kName);
  CHECK(laws.stride == 8 + 2 + 3);
  CHECK(laws.slot_names[8] == "normal law: delta^3/2 at the last step");
  CHECK(laws.slot_names[12] == "tangential law: shear displacement z");
}

TEST_CASE("contact laws: an unknown law or a missing coefficient names the deck field", "[laws][registry][errors]") {
  const std::string unknown_n = error_of(model_with(9, 1));
  CHECK(unknown_n.find("deck.k:12") != std::string::npos);
  CHECK(unknown_n.find("NMODEL") != std::string::npos);
  CHECK(unknown_n.find("3 (linear spring)") != std::string::npos);
  const std::string unknown_t = error_of(model_with(1, 4));
  CHECK(unknown_t.find("TMODEL") != std::string::npos);
  CHECK(unknown_t.find("3 (Mindlin spring with Coulomb limit)") != std::string::npos);

  Model no_cor = model_with(2, 1);
  no_cor.contact.restitution_given = false;
  CHECK(error_of(no_cor).find("COR") != std::string::npos);
  Model no_kn = model_with(3, 1);
  no_kn.contact.normal_stiffness = 0.0;
  CHECK(error_of(no_kn).find("KN") != std::string::npos);
  Model no_gamt = model_with(1, 2);
  no_gamt.contact.viscous_friction = 0.0;
  CHECK(error_of(no_gamt).find("GAMT") != std::string::npos);
  CHECK(error_of(model_with(3, 2)).empty());
}
