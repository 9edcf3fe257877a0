#include "parallel/cavity_partition.h"

#include <metis.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <set>

#include "core/error.h"

namespace pdamp {
namespace {

/// The partition graph: a vertex per structural node (weight 1: its share of the structure's work)
/// and per cavity (its work), an edge per spring between two nodes and per cavity to its master.
struct PartitionGraph {
  std::vector<std::vector<std::pair<int, int>>> adjacent;  // (vertex, links) both ways
  std::vector<double> weight;
  size_t cavities = 0;  // cavity c is vertex c; node k is vertex cavities + k
  long long edges = 0;
  std::map<int, int> vertex_of_node;  // by node id

  void link(int a, int b) {
    if (a == b) return;
    for (int end = 0; end < 2; ++end) {
      auto& list = adjacent[static_cast<size_t>(end == 0 ? a : b)];
      const int other = end == 0 ? b : a;
      auto it = std::find_if(list.begin(), list.end(), [&](const auto& e) { return e.first == other; });
      if (it == list.end())
        list.push_back({other, 1});
      else
        ++it->second;
    }
    ++edges;
  }
};

PartitionGraph partition_graph(const Model& model, const std::vector<double>& cavity_weight) {
  PartitionGraph g;
  g.cavities = model.cavities.size();
  std::set<int> particle_nodes;  // particle centres are not structure
  for (const ParticleSphere& s : model.particles) particle_nodes.insert(s.node);
  std::map<int, int>& vertex_of_node = g.vertex_of_node;
  for (const Node& n : model.nodes)
    if (!particle_nodes.count(n.id) && !vertex_of_node.count(n.id))
      vertex_of_node[n.id] = static_cast<int>(g.cavities + vertex_of_node.size());
  g.adjacent.resize(g.cavities + vertex_of_node.size());
  g.weight.assign(g.adjacent.size(), 1.0);
  for (size_t c = 0; c < g.cavities; ++c) {
    g.weight[c] = cavity_weight[c];
    const auto master = vertex_of_node.find(model.cavities[c].master_node);
    if (master != vertex_of_node.end()) g.link(static_cast<int>(c), master->second);
  }
  for (const SpringElement& s : model.springs) {
    const auto a = vertex_of_node.find(s.node1), b = vertex_of_node.find(s.node2);
    if (a != vertex_of_node.end() && b != vertex_of_node.end()) g.link(a->second, b->second);
  }
  return g;
}

}  // namespace

double CavityPartition::imbalance() const {
  if (rank_weight.empty()) return 1.0;
  const double total = std::accumulate(rank_weight.begin(), rank_weight.end(), 0.0);
  if (total <= 0.0) return 1.0;
  return *std::max_element(rank_weight.begin(), rank_weight.end()) / (total / static_cast<double>(rank_weight.size()));
}

std::vector<double> rank_weights(const std::vector<int>& owner, const std::vector<double>& weight, int ranks) {
  std::vector<double> per_rank(static_cast<size_t>(std::max(ranks, 1)), 0.0);
  for (size_t c = 0; c < owner.size(); ++c) {
    if (owner[c] != kSplitCavity) {
      per_rank[static_cast<size_t>(owner[c])] += weight[c];
      continue;
    }
    for (double& w : per_rank) w += weight[c] / static_cast<double>(per_rank.size());
  }
  return per_rank;
}

std::vector<double> cavity_weights(const Model& model, const std::vector<long long>& entries) {
  std::map<int, size_t> index;
  for (size_t c = 0; c < model.cavities.size(); ++c) index[model.cavities[c].id] = c;
  std::vector<double> weight(model.cavities.size(), 0.0);
  for (const ParticleSphere& s : model.particles) weight[index.at(s.cavity)] += 1.0;
  for (size_t c = 0; c < entries.size() && c < weight.size(); ++c) weight[c] += static_cast<double>(entries[c]);
  // An empty cavity still costs its walls' bookkeeping: never a zero weight (METIS needs > 0).
  for (double& w : weight) w = std::max(w, 1.0);
  return weight;
}

CavityPartition partition_cavities(const Model& model, int ranks, const std::vector<double>& weight) {
  const int n = static_cast<int>(model.cavities.size());
  CavityPartition p;
  p.owner.assign(static_cast<size_t>(n), 0);
  p.rank_weight.assign(static_cast<size_t>(std::max(ranks, 1)), 0.0);
  // A cavity heavier than kSplitShares of one rank's fair share cannot be balanced whole: it is
  // split in space over every rank (solver/cavity_slabs.h). The others are placed whole.
  const double total = std::accumulate(weight.begin(), weight.end(), 0.0);
  std::vector<int> whole;
  std::string split_ids;
  for (int c = 0; c < n; ++c) {
    if (ranks > 1 && weight[static_cast<size_t>(c)] > kSplitShares * total / ranks) {
      p.owner[static_cast<size_t>(c)] = kSplitCavity;
      split_ids += (split_ids.empty() ? "" : ", ") + std::to_string(model.cavities[static_cast<size_t>(c)].id);
    } else {
      whole.push_back(c);
    }
  }
  std::vector<double> graph_weight = weight;
  for (int c = 0; c < n; ++c)
    if (p.owner[static_cast<size_t>(c)] == kSplitCavity) graph_weight[static_cast<size_t>(c)] = 1.0;
  const PartitionGraph g = partition_graph(model, graph_weight);
  std::vector<int> part(g.adjacent.size(), 0);
  const int whole_count = static_cast<int>(whole.size());
  bool metis = false;
  if (ranks <= 1) {
    p.method = "one rank";
  } else if (whole_count <= ranks) {
    for (int q = 0; q < whole_count; ++q) part[static_cast<size_t>(whole[static_cast<size_t>(q)])] = q;
    p.method = whole_count == 0 ? std::string("no whole cavity")
                                : "one cavity per rank (" + std::to_string(whole_count) + " cavities, " +
                                      std::to_string(ranks) + " ranks)";
  } else {
    std::vector<idx_t> xadj{0}, adjncy, adjwgt, vwgt;
    for (size_t v = 0; v < g.adjacent.size(); ++v) {
      for (const auto& [other, links] : g.adjacent[v]) {
        adjncy.push_back(other);
        adjwgt.push_back(links);
      }
      xadj.push_back(static_cast<idx_t>(adjncy.size()));
      // METIS's weights are integers: the work in units that keep 1e9 in range.
      vwgt.push_back(static_cast<idx_t>(std::clamp(g.weight[v], 1.0, 1e9)));
    }
    idx_t vertices = static_cast<idx_t>(g.adjacent.size()), constraints = 1, parts = ranks, cut = 0;
    std::vector<idx_t> metis_part(g.adjacent.size(), 0);
    idx_t options[METIS_NOPTIONS];
    METIS_SetDefaultOptions(options);
    options[METIS_OPTION_SEED] = 1;  // the same partition every run
    const int status = METIS_PartGraphKway(
        &vertices, &constraints, xadj.data(), adjncy.empty() ? nullptr : adjncy.data(), vwgt.data(), nullptr,
        adjwgt.empty() ? nullptr : adjwgt.data(), &parts, nullptr, nullptr, options, &cut, metis_part.data());
    if (status != METIS_OK)
      throw RunError("METIS could not split " + std::to_string(n) + " cavities among " + std::to_string(ranks) +
                     " ranks (status " + std::to_string(status) + ")");
    for (size_t v = 0; v < part.size(); ++v) part[v] = static_cast<int>(metis_part[v]);
    metis = true;
    p.method = "METIS k-way on the graph of " + std::to_string(whole_count) + " cavities, " +
               std::to_string(g.adjacent.size() - g.cavities) + " structural nodes and " + std::to_string(g.edges) +
               " links (springs, cavity to master node)";
  }
  if (!split_ids.empty())
    p.method += "; cavity " + split_ids + " split in space over all " + std::to_string(ranks) +
                " ranks (slabs of whole cell layers, cut by work at every list build)";
  for (size_t c = 0; c < static_cast<size_t>(n); ++c) {
    if (p.owner[c] == kSplitCavity)
      part[c] = -1;
    else
      p.owner[c] = part[c];
  }
  p.rank_weight = rank_weights(p.owner, weight, ranks);
  // The structural nodes: METIS's part, or without it the rank of a whole cavity they carry (else 0).
  if (!metis)
    for (size_t v = g.cavities; v < part.size(); ++v) part[v] = 0;
  for (int c = n - 1; c >= 0 && !metis; --c) {  // the first cavity on a node wins
    const auto master = g.vertex_of_node.find(model.cavities[static_cast<size_t>(c)].master_node);
    if (master != g.vertex_of_node.end() && p.owner[static_cast<size_t>(c)] != kSplitCavity)
      part[static_cast<size_t>(master->second)] = p.owner[static_cast<size_t>(c)];
  }
  if (ranks > 1 && g.vertex_of_node.size() >= kSplitStructureFrom)
    for (const auto& [id, vertex] : g.vertex_of_node) p.node_owner[id] = part[static_cast<size_t>(vertex)];
  for (size_t v = 0; v < g.adjacent.size(); ++v)
    for (const auto& [other, links] : g.adjacent[v])
      if (static_cast<size_t>(other) > v && part[v] >= 0 && part[static_cast<size_t>(other)] >= 0 &&
          part[v] != part[static_cast<size_t>(other)])
        p.cut_links += links;
  return p;
}

}  // namespace pdamp
