#pragma once

#include <span>
#include <utility>
#include <vector>

#include "domain/geometry.hpp"

namespace roomwise::planner {

/// An undirected graph of collision-free straight edges between points of the map frame,
/// immutable once built (so concurrent searches need no lock). No OMPL types: the Planner fills
/// it from OMPL's PRM* graph.
class Roadmap {
public:
    struct Edge {
        int to = 0;
        double length_m = 0.0;
    };
    /// A search start: a vertex and the cost of reaching it from the real start.
    struct Source {
        int vertex = 0;
        double cost_m = 0.0;
    };
    /// Shortest distances from the sources; parent -1 at a source or an unreached vertex.
    struct Tree {
        std::vector<double> dist_m;
        std::vector<int> parent;
        std::vector<int> settled;  ///< reached vertices in the order Dijkstra settled them
    };

    int add_vertex(domain::Point2 p);
    void add_edge(int a, int b);
    [[nodiscard]] bool has_edge(int a, int b) const;

    [[nodiscard]] std::size_t vertex_count() const { return points_.size(); }
    [[nodiscard]] std::size_t edge_count() const { return edge_count_; }
    [[nodiscard]] domain::Point2 point(int v) const { return points_[static_cast<std::size_t>(v)]; }
    [[nodiscard]] std::span<const Edge> edges(int v) const { return adj_[static_cast<std::size_t>(v)]; }

    /// The connected component of `v` (equal for two vertices iff a path joins them), kept by
    /// union-find as edges are added: a reachability check needs no search.
    [[nodiscard]] int component(int v) const;

    /// Up to `k` vertices nearest to `p`, nearest first.
    [[nodiscard]] std::vector<int> nearest(domain::Point2 p, std::size_t k) const;

    /// Multi-source Dijkstra over the whole graph (one search answers every target).
    [[nodiscard]] Tree shortest_paths(std::span<const Source> sources) const;

    /// Packs the edges into flat arrays (the same edges in the same order) for faster
    /// searches; call after the last add_edge. A later add_vertex or add_edge unpacks them,
    /// and searches read the lists again: the trees are the same either way.
    void pack();

    /// Vertices from a source to `v` along `tree` (source first).
    [[nodiscard]] std::vector<int> path_to(const Tree& tree, int v) const;

private:
    std::vector<domain::Point2> points_;
    std::vector<std::vector<Edge>> adj_;
    std::size_t edge_count_ = 0;
    // pack(): the edges of vertex v are to_[first_[v] .. first_[v + 1]), with their lengths.
    std::vector<std::size_t> first_;
    std::vector<int> to_;
    std::vector<double> length_;
    std::vector<int> uf_parent_;  ///< union-find over the vertices (union by size)
    std::vector<int> uf_size_;
};

}  // namespace roomwise::planner
