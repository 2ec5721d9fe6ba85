#include "perception/backflow/grid_cut.h"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace packbot::perception {
namespace {

using Traits = boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS>;
using Graph = boost::adjacency_list<
    boost::vecS, boost::vecS, boost::directedS,
    boost::property<boost::vertex_index_t, long,
                    boost::property<boost::vertex_color_t, boost::default_color_type,
                                    boost::property<boost::vertex_distance_t, long,
                                                    boost::property<boost::vertex_predecessor_t, Traits::edge_descriptor>>>>,
    boost::property<boost::edge_capacity_t, double,
                    boost::property<boost::edge_residual_capacity_t, double,
                                    boost::property<boost::edge_reverse_t, Traits::edge_descriptor>>>>;

class GraphBuilder {
 public:
  explicit GraphBuilder(Graph& g) : g_(g), capacity_(boost::get(boost::edge_capacity, g)), reverse_(boost::get(boost::edge_reverse, g)) {}

  // Two directed edges a->b (capacity ab) and b->a (capacity ba), each the other's reverse.
  void Add(Traits::vertex_descriptor a, Traits::vertex_descriptor b, double ab, double ba) {
    const Traits::edge_descriptor e = boost::add_edge(a, b, g_).first;
    const Traits::edge_descriptor r = boost::add_edge(b, a, g_).first;
    capacity_[e] = ab;
    capacity_[r] = ba;
    reverse_[e] = r;
    reverse_[r] = e;
  }

 private:
  Graph& g_;
  boost::property_map<Graph, boost::edge_capacity_t>::type capacity_;
  boost::property_map<Graph, boost::edge_reverse_t>::type reverse_;
};

void CheckSize(const std::string& name, size_t size, size_t n) {
  if (size != n) {
    throw std::invalid_argument("SolveGridCut: " + name + " has " + std::to_string(size) + " values for " +
                                std::to_string(n) + " pixels");
  }
}

void CheckValues(const std::string& name, const std::vector<float>& values) {
  for (float v : values) {
    if (!(std::isfinite(v) && v >= 0.0f)) throw std::invalid_argument("SolveGridCut: " + name + " must be finite and >= 0");
  }
}

}  // namespace

std::vector<std::uint8_t> SolveGridCut(const GridCut& p) {
  if (p.width_px < 0 || p.height_px < 0) throw std::invalid_argument("SolveGridCut: negative size");
  const int w = p.width_px, h = p.height_px;
  const size_t n = static_cast<size_t>(w) * h;
  CheckSize("active", p.active.size(), n);
  CheckSize("cost_foreground", p.cost_foreground.size(), n);
  CheckSize("cost_background", p.cost_background.size(), n);
  CheckSize("weight_right", p.weight_right.size(), n);
  CheckSize("weight_down", p.weight_down.size(), n);
  CheckSize("weight_down_right", p.weight_down_right.size(), n);
  CheckSize("weight_down_left", p.weight_down_left.size(), n);
  for (const auto* v : {&p.cost_foreground, &p.cost_background, &p.weight_right, &p.weight_down, &p.weight_down_right,
                        &p.weight_down_left}) {
    CheckValues("costs and weights", *v);
  }
  // Graph vertices: the active pixels, then the source (foreground) and the sink.
  std::vector<long> vertex(n, -1);
  long count = 0;
  for (size_t i = 0; i < n; ++i) {
    if (p.active[i]) vertex[i] = count++;
  }
  std::vector<std::uint8_t> labels(n, 0);
  if (count == 0) return labels;
  std::vector<double> to_sink(n, 0.0);  // extra foreground cost from fixed neighbours
  Graph g(static_cast<size_t>(count) + 2);
  const auto source = static_cast<Traits::vertex_descriptor>(count);
  const auto sink = static_cast<Traits::vertex_descriptor>(count + 1);
  GraphBuilder builder(g);
  auto link = [&](size_t a, size_t b, float weight) {
    if (weight <= 0.0f) return;
    const bool ia = p.active[a] != 0, ib = p.active[b] != 0;
    if (ia && ib) {
      builder.Add(static_cast<Traits::vertex_descriptor>(vertex[a]), static_cast<Traits::vertex_descriptor>(vertex[b]),
                  weight, weight);
    } else if (ia) {
      to_sink[a] += weight;
    } else if (ib) {
      to_sink[b] += weight;
    }
  };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      if (x + 1 < w) link(i, i + 1, p.weight_right[i]);
      if (y + 1 < h) link(i, i + static_cast<size_t>(w), p.weight_down[i]);
      if (x + 1 < w && y + 1 < h) link(i, i + static_cast<size_t>(w) + 1, p.weight_down_right[i]);
      if (x > 0 && y + 1 < h) link(i, i + static_cast<size_t>(w) - 1, p.weight_down_left[i]);
    }
  }
  for (size_t i = 0; i < n; ++i) {
    if (!p.active[i]) continue;
    // Cutting source->v puts v with the sink (background) and costs its background cost;
    // cutting v->sink labels it foreground.
    const auto v = static_cast<Traits::vertex_descriptor>(vertex[i]);
    const double fg = p.cost_foreground[i] + to_sink[i], bg = p.cost_background[i];
    if (bg > 0.0) builder.Add(source, v, bg, 0.0);
    if (fg > 0.0) builder.Add(v, sink, fg, 0.0);
  }
  boost::boykov_kolmogorov_max_flow(g, source, sink);
  const auto colour = boost::get(boost::vertex_color, g);
  const auto source_colour = boost::get(colour, source);
  for (size_t i = 0; i < n; ++i) {
    if (p.active[i]) labels[i] = boost::get(colour, static_cast<Traits::vertex_descriptor>(vertex[i])) == source_colour;
  }
  return labels;
}

}  // namespace packbot::perception
