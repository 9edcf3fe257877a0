#include "deck/keywords/keyword_families.h"

namespace pdamp {
namespace {

// The *DATABASE_* keywords that only say how often: DT in simulated time.
template <double OutputRequests::*Interval>
void set_interval(const ParsedBlock& b, ModelBuilder& m) {
  m.model().outputs.*Interval = b.head()[0].real("DT");
}

template <double OutputRequests::*Interval>
KeywordSpec interval_keyword(const std::string& name, const std::string& summary, bool lsdyna_fields) {
  KeywordSpec k{name, summary, {}, {}, true, nullptr};
  CardSpec card{{required_real("DT", "time", positive(), "simulated time between outputs")}};
  if (lsdyna_fields)
    for (const char* f : {"BINARY", "LCUR", "IOOPT"}) card.fields.push_back(ignored_field(f, FieldKind::Integer));
  k.head = {card};
  k.handler = set_interval<Interval>;
  return k;
}

}  // namespace

KeywordSpec database_history_node_keyword() {
  KeywordSpec k{"DATABASE_HISTORY_NODE", "nodes written to history.csv (8 ids per line)", {}, {}, false, nullptr};
  CardSpec card;
  for (int i = 1; i <= 8; ++i)
    card.fields.push_back(optional_int("ID" + std::to_string(i), 0, non_negative(), "node id (0 or blank: none)"));
  k.repeat = {card};
  k.handler = [](const ParsedBlock& b, ModelBuilder& m) {
    OutputRequests& o = m.model().outputs;
    if (o.history_nodes.empty()) o.history_where = b.where();
    for (const auto& group : b.groups())
      for (int i = 1; i <= 8; ++i) {
        const std::string field = "ID" + std::to_string(i);
        const int id = group[0].integer(field);
        if (id == 0) continue;
        m.claim(IdSpace::HistoryNode, id, group[0], field);
        o.history_nodes.push_back({id, field, group[0].where()});
      }
  };
  return k;
}

KeywordSpec database_nodout_keyword() {
  return interval_keyword<&OutputRequests::history_interval>("DATABASE_NODOUT", "how often history.csv is written",
                                                             true);
}

KeywordSpec database_glstat_keyword() {
  return interval_keyword<&OutputRequests::energy_interval>("DATABASE_GLSTAT", "how often energy.csv is written", true);
}

KeywordSpec database_vtk_keyword() {
  return interval_keyword<&OutputRequests::vtk_interval>("DATABASE_VTK", "VTK frames of particles and cavities (pdamp)",
                                                         false);
}

KeywordSpec database_hdf5_keyword() {
  return interval_keyword<&OutputRequests::hdf5_interval>(
      "DATABASE_HDF5", "histories, energies and frames in results.h5 (pdamp)", false);
}

KeywordSpec database_restart_keyword() {
  return interval_keyword<&OutputRequests::restart_interval>("DATABASE_RESTART",
                                                             "restart files with the complete state (pdamp)", false);
}

}  // namespace pdamp
