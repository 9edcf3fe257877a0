#pragma once
// Materials and parts. The material decides the normal contact law (paper eq. 3-5):
// elastic -> incremental Hertz, three-parameter Maxwell -> incremental modified Lee-Radok.
#include <string>

#include "core/source_location.h"

namespace pdamp {

enum class MaterialKind { Elastic, ViscoelasticMaxwell3, Rigid };

struct Material {
  int id = 0;
  MaterialKind kind = MaterialKind::Elastic;
  double density = 0.0;         // mass/length^3
  double youngs_modulus = 0.0;  // force/length^2; for Maxwell3 the instantaneous modulus E0; rigid: 0 = rigid contact
  double poisson_ratio = 0.0;
  double long_term_modulus = 0.0;  // Maxwell3 EINF, force/length^2
  double relaxation_time = 0.0;    // Maxwell3 TAU, time
  SourceLocation where;

  /// The values written on the card, kept when *MAT_ADD_TEMPERATURE_CURVES replaced some of them by
  /// their values at the run temperature (for the summary).
  struct CardValues {
    double youngs_modulus = 0.0, long_term_modulus = 0.0, relaxation_time = 0.0, poisson_ratio = 0.0;
  };
  bool at_temperature = false;  // true: some values above come from temperature curves
  CardValues card;

  const char* kind_name() const;
  /// The keyword that defined it: "MAT_ELASTIC", "MAT_VISCOELASTIC_MAXWELL3" or "MAT_RIGID".
  const char* keyword() const;
};

/// *MAT_ADD_TEMPERATURE_CURVES (pdamp): curves (abscissa temperature, ordinate the property) that
/// give a material's properties at the run temperature of *CONTROL_TEMPERATURE; 0 = the card's value.
struct MaterialTemperatureCurves {
  int material = 0;
  int modulus = 0;            // LCE: E (E0 for *MAT_VISCOELASTIC_MAXWELL3)
  int long_term_modulus = 0;  // LCEINF (Maxwell3 only)
  int relaxation_time = 0;    // LCTAU (Maxwell3 only)
  int poisson_ratio = 0;      // LCPR
  SourceLocation where;
};

struct Part {
  int id = 0;
  std::string heading;
  int section = 0;  // unused (LS-DYNA's SECID)
  int material = 0;
  SourceLocation where;
};

}  // namespace pdamp
