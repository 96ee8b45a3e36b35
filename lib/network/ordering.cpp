#include "network/ordering.hpp"

#include <metis.h>

#include <algorithm>
#include <numeric>

#include "core/error.hpp"
#include "core/rng.hpp"

namespace sf {

NodeOrdering parse_node_ordering(const std::string &name)
{
  if (name == "natural") return NodeOrdering::Natural;
  if (name == "nd") return NodeOrdering::NestedDissection;
  if (name == "random") return NodeOrdering::Random;
  throw InputError("unknown node ordering '" + name + "' (choose natural, nd or random)");
}

const char *node_ordering_name(NodeOrdering o)
{
  switch (o) {
  case NodeOrdering::Natural: return "natural";
  case NodeOrdering::NestedDissection: return "nd";
  case NodeOrdering::Random: return "random";
  }
  return "?";
}

static std::vector<int> nested_dissection(const FiberNetwork &net)
{
  const int n = net.num_nodes();
  std::vector<std::vector<idx_t>> adj(n);
  auto link = [&](int a, int b) {
    adj[a].push_back(b);
    adj[b].push_back(a);
  };
  for (const auto &b : net.bonds) link(b[0], b[1]);
  for (const auto &t : net.triplets) link(t[0], t[2]);
  std::vector<idx_t> xadj(n + 1, 0), adjncy;
  for (int i = 0; i < n; ++i) {
    auto &a = adj[i];
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
    adjncy.insert(adjncy.end(), a.begin(), a.end());
    xadj[i + 1] = static_cast<idx_t>(adjncy.size());
  }
  idx_t nv = n;
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = 1; // METIS is deterministic for a fixed seed
  std::vector<idx_t> perm(n), iperm(n);
  if (adjncy.empty()) {
    std::iota(iperm.begin(), iperm.end(), 0);
  } else if (METIS_NodeND(&nv, xadj.data(), adjncy.data(), nullptr, options, perm.data(), iperm.data()) != METIS_OK) {
    throw InputError("METIS_NodeND failed on the fiber network graph");
  }
  return std::vector<int>(iperm.begin(), iperm.end()); // iperm[old] = new position
}

std::vector<int> node_ordering(const FiberNetwork &net, NodeOrdering kind, std::uint64_t seed)
{
  std::vector<int> order(net.num_nodes());
  std::iota(order.begin(), order.end(), 0);
  switch (kind) {
  case NodeOrdering::Natural: return order;
  case NodeOrdering::NestedDissection: return nested_dissection(net);
  case NodeOrdering::Random: {
    Rng rng(seed, 0xabcdef);
    rng.shuffle(order.data(), order.size());
    return order;
  }
  }
  return order;
}

} // namespace sf
