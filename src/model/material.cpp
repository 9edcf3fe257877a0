#include "model/material.h"

namespace pdamp {

const char* Material::kind_name() const {
  switch (kind) {
    case MaterialKind::Elastic:
      return "elastic (Hertz)";
    case MaterialKind::ViscoelasticMaxwell3:
      return "viscoelastic Maxwell-3 (Lee-Radok)";
    case MaterialKind::Rigid:
      return "rigid";
  }
  return "?";
}

const char* Material::keyword() const {
  switch (kind) {
    case MaterialKind::Elastic:
      return "MAT_ELASTIC";
    case MaterialKind::ViscoelasticMaxwell3:
      return "MAT_VISCOELASTIC_MAXWELL3";
    case MaterialKind::Rigid:
      return "MAT_RIGID";
  }
  return "?";
}

}  // namespace pdamp
