#include "thicket/graphs/graph_export.hpp"

#include <array>
#include <istream>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <boost/graph/graphml.hpp>
#include <boost/graph/graphviz.hpp>

#include "field_property.hpp"

namespace thicket::graphs {
namespace {

using Vertex = ForceNetwork::vertex_descriptor;
using Edge = ForceNetwork::edge_descriptor;

std::string state_name(ContactState state) {
  switch (state) {
    case ContactState::frictionless: return "frictionless";
    case ContactState::sticking: return "sticking";
    case ContactState::sliding: return "sliding";
  }
  return "unknown";
}

ContactState state_from_name(const std::string& name) {
  if (name == "frictionless") return ContactState::frictionless;
  if (name == "sticking") return ContactState::sticking;
  if (name == "sliding") return ContactState::sliding;
  throw std::invalid_argument("contact state: expected frictionless, sticking or sliding, got '" + name + "'");
}

// The table of fields, once for writing (Network const: no writers) and for reading.
template <class Network>
class FieldTable {
 public:
  explicit FieldTable(Network& network) : network_(network) {}

  template <class Key, class Value, class Read, class Write>
  void add(const std::string& name, Read read, Write write) {
    typename detail::FieldProperty<Key, Value>::Writer writer;
    if constexpr (!std::is_const_v<Network>) writer = write;
    properties_.insert(name, boost::make_shared<detail::FieldProperty<Key, Value>>(read, writer));
  }

  template <class Key, class Member>
  void add_vec3(const std::string& prefix, Member member) {
    static constexpr std::array<const char*, 3> suffix{"_x", "_y", "_z"};
    Network* network = &network_;  // the lambdas outlive this table, not the network
    for (Eigen::Index k = 0; k < 3; ++k) {
      add<Key, double>(
          prefix + suffix[static_cast<std::size_t>(k)],
          [network, member, k](const Key& key) { return ((*network)[key].*member)(k); },
          [network, member, k](const Key& key, const double& v) { store(((*network)[key].*member)(k), v); });
    }
  }

  boost::dynamic_properties& properties() { return properties_; }

  // Writers exist only for a mutable network; for a const one they compile to nothing.
  template <class Field, class Value>
  static void store(Field& field, const Value& v) {
    if constexpr (!std::is_const_v<Field>) field = static_cast<Field>(v);
  }

 private:
  Network& network_;
  boost::dynamic_properties properties_;
};

template <class Network>
boost::dynamic_properties force_network_fields(Network& network) {
  using Table = FieldTable<Network>;
  Table table(network);
  table.template add<Vertex, long>(
      "id", [&](const Vertex& v) { return static_cast<long>(network[v].id); },
      [&](const Vertex& v, const long& id) { Table::store(network[v].id, static_cast<std::uint64_t>(id)); });
  table.template add<Vertex, double>(
      "radius", [&](const Vertex& v) { return network[v].radius; },
      [&](const Vertex& v, const double& r) { Table::store(network[v].radius, r); });
  table.template add<Vertex, int>(
      "species", [&](const Vertex& v) { return static_cast<int>(network[v].species); },
      [&](const Vertex& v, const int& s) { Table::store(network[v].species, static_cast<std::uint8_t>(s)); });
  // Plain x, y, z for the position: what layout tools (Gephi, yEd) look for.
  static constexpr std::array<const char*, 3> axis{"x", "y", "z"};
  for (Eigen::Index k = 0; k < 3; ++k) {
    table.template add<Vertex, double>(
        axis[static_cast<std::size_t>(k)], [&network, k](const Vertex& v) { return network[v].position(k); },
        [&network, k](const Vertex& v, const double& x) { Table::store(network[v].position(k), x); });
  }
  table.template add<Edge, long>(
      "from_grain", [&](const Edge& e) { return static_cast<long>(network[e].from_grain); },
      [&](const Edge& e, const long& i) { Table::store(network[e].from_grain, static_cast<std::size_t>(i)); });
  table.template add<Edge, double>(
      "normal_force", [&](const Edge& e) { return network[e].normal_force; },
      [&](const Edge& e, const double& f) { Table::store(network[e].normal_force, f); });
  table.template add<Edge, double>(
      "normal_contact_force", [&](const Edge& e) { return network[e].normal_contact_force; },
      [&](const Edge& e, const double& f) { Table::store(network[e].normal_contact_force, f); });
  table.template add_vec3<Edge>("tangential", &Contact::tangential_force);
  table.template add<Edge, double>(
      "theta", [&](const Edge& e) { return network[e].theta; },
      [&](const Edge& e, const double& t) { Table::store(network[e].theta, t); });
  table.template add<Edge, std::string>(
      "state", [&](const Edge& e) { return state_name(network[e].state); },
      [&](const Edge& e, const std::string& s) { Table::store(network[e].state, state_from_name(s)); });
  table.template add_vec3<Edge>("branch", &Contact::branch);
  for (std::size_t k = 0; k < 3; ++k) {
    table.template add<Edge, int>(
        std::string("image_") + axis[k], [&network, k](const Edge& e) { return static_cast<int>(network[e].image[k]); },
        [&network, k](const Edge& e, const int& m) { Table::store(network[e].image[k], static_cast<std::int32_t>(m)); });
  }
  return std::move(table.properties());
}

template <class Graph>
void write_graphml_of(std::ostream& out, const Graph& graph, const ForceNetwork& network) {
  const boost::dynamic_properties fields = force_network_fields(network);
  boost::write_graphml(out, graph, boost::get(boost::vertex_index, graph), fields, true);
}

template <class Graph>
void write_dot_of(std::ostream& out, const Graph& graph, const ForceNetwork& network) {
  const boost::dynamic_properties fields = force_network_fields(network);
  boost::write_graphviz_dp(out, graph, fields, "id");
}

}  // namespace

void write_force_network_graphml(std::ostream& out, const ForceNetwork& network) {
  write_graphml_of(out, network, network);
}

void write_force_network_graphml(std::ostream& out, const ForceSubnetwork& network) {
  write_graphml_of(out, network, network.m_g);
}

ForceNetwork read_force_network_graphml(std::istream& in) {
  ForceNetwork network;
  boost::dynamic_properties fields = force_network_fields(network);
  boost::read_graphml(in, network, fields);
  return network;
}

void write_force_network_dot(std::ostream& out, const ForceNetwork& network) { write_dot_of(out, network, network); }

void write_force_network_dot(std::ostream& out, const ForceSubnetwork& network) {
  write_dot_of(out, network, network.m_g);
}

}  // namespace thicket::graphs
