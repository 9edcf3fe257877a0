#pragma once
// The registry's rows: every contact law pdamp has. Adding a law is its file (law_traits.h says what
// it declares) and its name in one of these lists; the force kernel is compiled for every pair of a
// normal and a tangential law, and contact_laws.cpp picks one pair per run from NMODEL and TMODEL.
#include "contact/laws/coulomb.h"
#include "contact/laws/hertz.h"
#include "contact/laws/hertz_restitution.h"
#include "contact/laws/law_traits.h"
#include "contact/laws/lee_radok.h"
#include "contact/laws/linear_spring.h"
#include "contact/laws/mindlin.h"
#include "contact/laws/viscous_coulomb.h"

namespace pdamp {

/// Normal laws, matched in this order: the first whose kModel is NMODEL and that applies() wins.
using NormalLaws = LawList<HertzNormal, LeeRadokNormal, HertzRestitutionNormal, LinearSpringNormal>;

/// Tangential laws, by TMODEL.
using TangentialLaws = LawList<CoulombTangential, ViscousCoulombTangential, MindlinTangential>;

}  // namespace pdamp
