#include "app/batch_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/error.h"
#include "io/csv_writers.h"
#include "post/csv_table.h"
#include "post/ringdown.h"

namespace pdamp {
namespace {

const char* const kDofs[3] = {"ux", "uy", "uz"};
// e_dissipated: every mechanism (dashpots, particle-particle, particle-wall) over the run;
// e_dissipated_second_half: the same from t_end/2 to t_end (energy.csv), i.e. past a start-up
// (particles settling onto a wall under a suddenly applied load) that can dwarf the damping.
const char* const kEnergyColumns[9] = {"w_external",    "e_dashpot",    "e_pp_normal",
                                       "e_pp_friction", "e_pw_normal",  "e_pw_friction",
                                       "e_balance",     "e_dissipated", "e_dissipated_second_half"};

// RFC 4180: a cell with a comma, a quote or a line break is quoted, its quotes doubled.
std::string cell(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string q = "\"";
  for (const char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string number(const std::optional<double>& v) { return v ? csv_number(*v) : std::string(); }

// Length-prefixed tokens: `LENGTH:BYTES`, so any text survives.
class TokenWriter {
 public:
  void text(const std::string& s) { out_ += std::to_string(s.size()) + ":" + s; }
  void integer(long long v) { text(std::to_string(v)); }
  void real(double v) { text(csv_number(v)); }
  void optional_real(const std::optional<double>& v) { text(v ? csv_number(*v) : std::string()); }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

class TokenReader {
 public:
  explicit TokenReader(const std::string& bytes) : in_(bytes) {}
  bool done() const { return at_ >= in_.size(); }
  std::string text() {
    const std::size_t colon = in_.find(':', at_);
    if (colon == std::string::npos) throw std::runtime_error("batch results: malformed token");
    const std::size_t length = std::stoull(in_.substr(at_, colon - at_));
    if (colon + 1 + length > in_.size()) throw std::runtime_error("batch results: truncated token");
    std::string s = in_.substr(colon + 1, length);
    at_ = colon + 1 + length;
    return s;
  }
  long long integer() { return std::stoll(text()); }
  double real() { return std::strtod(text().c_str(), nullptr); }
  std::optional<double> optional_real() {
    const std::string s = text();
    if (s.empty()) return std::nullopt;
    return std::strtod(s.c_str(), nullptr);
  }

 private:
  const std::string& in_;
  std::size_t at_ = 0;
};

}  // namespace

const char* status_text(RowStatus status) {
  switch (status) {
    case RowStatus::Ok:
      return "ok";
    case RowStatus::Failed:
      return "failed";
    case RowStatus::InputError:
      return "input error";
    case RowStatus::Interrupted:
      return "interrupted";
    case RowStatus::NotRun:
      return "not run";
  }
  return "not run";
}

void BatchRowResult::set_energies(const EnergyLedger& e) {
  energies = {e.w_external,  e.e_dashpot,
              e.e_pp_normal, e.e_pp_friction,
              e.e_pw_normal, e.e_pw_friction,
              e.balance(),   e.e_dashpot + e.e_pp_normal + e.e_pp_friction + e.e_pw_normal + e.e_pw_friction};
}

void add_second_half_dissipation(const std::string& row_dir, BatchRowResult& result) {
  if (result.energies.size() != 8 || !result.end_time) return;
  const std::string path = row_dir + "/energy.csv";
  double value = std::numeric_limits<double>::quiet_NaN();
  if (std::filesystem::exists(path)) {
    try {
      const char* const mechanisms[5] = {"e_dashpot", "e_pp_normal", "e_pp_friction", "e_pw_normal", "e_pw_friction"};
      std::vector<std::string> wanted{"t"};
      for (const char* m : mechanisms) wanted.emplace_back(m);
      const post::CsvTable energy = post::read_csv_table(path, wanted);
      const std::vector<double>& t = energy.column("t");
      // The first output at or past half the run.
      const auto half = std::lower_bound(t.begin(), t.end(), 0.5 * *result.end_time);
      if (half != t.end()) {
        const std::size_t k = static_cast<std::size_t>(half - t.begin());
        double at_half = 0.0;
        for (const char* m : mechanisms) at_half += energy.column(m)[k];
        value = result.energies[7] - at_half;
      }
    } catch (const InputError&) {
      // Left empty: the summary's other columns still stand.
    }
  }
  result.energies.push_back(value);
}

std::vector<int> summary_nodes(const std::vector<BatchRowFacts>& facts) {
  std::vector<int> nodes;
  for (const BatchRowFacts& f : facts)
    for (const int n : f.history_nodes)
      if (std::find(nodes.begin(), nodes.end(), n) == nodes.end()) nodes.push_back(n);
  return nodes;
}

void analyse_row_history(const BatchRowFacts& facts, const std::vector<int>& nodes, const std::string& row_dir,
                         BatchRowResult& result) {
  result.peaks.assign(3 * nodes.size(), std::nullopt);
  result.zeta.reset();
  result.frequency.reset();
  const bool finished = result.status == RowStatus::Ok;
  if (!facts.history_written) {
    result.ringdown = "no history.csv (the deck has no *DATABASE_HISTORY_NODE with *DATABASE_NODOUT)";
    return;
  }
  const std::string path = row_dir + "/history.csv";
  if (!std::filesystem::exists(path)) {
    result.ringdown = "no history.csv";
    return;
  }
  std::vector<std::string> wanted{"t"};
  for (const int n : facts.history_nodes)
    for (const char* dof : kDofs) wanted.push_back(std::to_string(n) + "." + dof);
  post::CsvTable history;
  try {
    history = post::read_csv_table(path, wanted);
  } catch (const InputError& e) {
    result.ringdown = std::string("history.csv unreadable: ") + e.what();
    return;
  }
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    if (std::find(facts.history_nodes.begin(), facts.history_nodes.end(), nodes[k]) == facts.history_nodes.end())
      continue;
    for (int d = 0; d < 3; ++d) {
      double peak = 0.0;
      for (const double u : history.column(std::to_string(nodes[k]) + "." + kDofs[d]))
        peak = std::max(peak, std::abs(u));
      result.peaks[3 * k + static_cast<std::size_t>(d)] = peak;
    }
  }

  if (!finished) {
    result.ringdown = "not analysed: the run did not finish";
    return;
  }
  if (!facts.forcing.empty()) {
    result.ringdown = "not a free decay (" + facts.forcing + ")";
    return;
  }
  // The first history node's displacement DOF that moves most (the first of equals).
  const int node = facts.history_nodes.front();
  const std::size_t k = static_cast<std::size_t>(std::find(nodes.begin(), nodes.end(), node) - nodes.begin());
  int dof = 0;
  for (int d = 1; d < 3; ++d)
    if (*result.peaks[3 * k + static_cast<std::size_t>(d)] > *result.peaks[3 * k + static_cast<std::size_t>(dof)])
      dof = d;
  const std::string column = std::to_string(node) + "." + kDofs[dof];
  if (!(*result.peaks[3 * k + static_cast<std::size_t>(dof)] > 0.0)) {
    result.ringdown = "node " + std::to_string(node) + " does not move";
    return;
  }
  try {
    post::RingdownOptions options;
    if (facts.free_after > 0.0) options.start_time = facts.free_after;  // from the release
    const post::RingdownResult r = post::analyse_ringdown(history.column("t"), history.column(column), options);
    if (!std::isfinite(r.zeta) || !std::isfinite(r.frequency)) {
      result.ringdown = column + ": the analysis gave no finite damping";
      return;
    }
    result.zeta = r.zeta;
    result.frequency = r.frequency;
    result.ringdown = column;
  } catch (const InputError& e) {
    result.ringdown = column + ": " + e.what();
  }
}

std::string serialize_results(const std::vector<BatchRowResult>& results) {
  TokenWriter w;
  for (const BatchRowResult& r : results) {
    w.integer(static_cast<long long>(r.row));
    w.integer(static_cast<long long>(r.status));
    w.text(r.message);
    w.integer(r.stop_signal);
    w.text(r.steps ? std::to_string(*r.steps) : std::string());
    w.optional_real(r.end_time);
    w.integer(static_cast<long long>(r.peaks.size()));
    for (const auto& p : r.peaks) w.optional_real(p);
    w.optional_real(r.zeta);
    w.optional_real(r.frequency);
    w.text(r.ringdown);
    w.integer(static_cast<long long>(r.energies.size()));
    for (const double e : r.energies) w.real(e);
    w.real(r.wall_seconds);
    w.integer(r.rank);
    w.integer(r.kept ? 1 : 0);
  }
  return w.bytes();
}

std::vector<BatchRowResult> deserialize_results(const std::string& bytes) {
  TokenReader in(bytes);
  std::vector<BatchRowResult> results;
  while (!in.done()) {
    BatchRowResult r;
    r.row = static_cast<std::size_t>(in.integer());
    r.status = static_cast<RowStatus>(in.integer());
    r.message = in.text();
    r.stop_signal = static_cast<int>(in.integer());
    const std::string steps = in.text();
    if (!steps.empty()) r.steps = std::stoll(steps);
    r.end_time = in.optional_real();
    r.peaks.resize(static_cast<std::size_t>(in.integer()));
    for (auto& p : r.peaks) p = in.optional_real();
    r.zeta = in.optional_real();
    r.frequency = in.optional_real();
    r.ringdown = in.text();
    r.energies.resize(static_cast<std::size_t>(in.integer()));
    for (double& e : r.energies) e = in.real();
    r.wall_seconds = in.real();
    r.rank = static_cast<int>(in.integer());
    r.kept = in.integer() != 0;
    results.push_back(std::move(r));
  }
  return results;
}

std::string summary_csv(const BatchTable& table, const std::vector<int>& nodes,
                        const std::vector<BatchRowResult>& results) {
  std::ostringstream o;
  o << "row,name";
  for (const std::string& p : table.parameters) o << "," << cell(p);
  o << ",status,message,steps,end_time";
  for (const int n : nodes)
    for (const char* dof : kDofs) o << "," << n << ".peak_" << dof;
  o << ",zeta,frequency,ringdown";
  for (const char* e : kEnergyColumns) o << "," << e;
  o << "\n";
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    const BatchRow& row = table.rows[k];
    const BatchRowResult& r = results.at(k);
    o << k + 1 << "," << cell(row.folder);
    for (const std::string& v : row.values) o << "," << cell(v);
    o << "," << status_text(r.status) << "," << cell(r.message) << ","
      << (r.steps ? std::to_string(*r.steps) : std::string()) << "," << number(r.end_time);
    for (std::size_t p = 0; p < 3 * nodes.size(); ++p) o << "," << (p < r.peaks.size() ? number(r.peaks[p]) : "");
    o << "," << number(r.zeta) << "," << number(r.frequency) << "," << cell(r.ringdown);
    for (std::size_t e = 0; e < 9; ++e)
      o << "," << (e < r.energies.size() && std::isfinite(r.energies[e]) ? csv_number(r.energies[e]) : "");
    o << "\n";
  }
  return o.str();
}

}  // namespace pdamp
