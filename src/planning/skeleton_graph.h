// The thinned image of a drawing as a graph (METHOD.md §4.1), and its trace
// into strokes that draw every piece of line exactly once: pixels of degree
// other than two (under m-adjacency, so that a staircase is a simple path
// and not a chain of triangles) are nodes, clustered when they touch; the
// runs of degree-two pixels between them are edges.
//
// The trace is a sequence of phases, each a method, called in this order:
//   SkeletonGraph graph(skeleton);       // nodes and pixel chains
//   graph.mergeJunctions(merge_length);  // a crossing split by thinning is one junction
//   graph.pruneSpurs(spur_length);       // short free branches at junctions dropped
//   graph.joinPassThroughNodes();        // a node with two branches left joins them
//   graph.pairBranches(reach);           // branches at a junction paired, straightest first
//   strokes = graph.strokes(speck);      // chains through the pairs, specks dropped
// A phase may be left out: the later ones then see the graph as it is.
#pragma once

#include <Eigen/Core>
#include <array>
#include <map>
#include <opencv2/core.hpp>
#include <optional>
#include <utility>
#include <vector>

namespace baxter {

class SkeletonGraph {
 public:
  struct Edge {
    // Indices into the image (y * width + x), from node[0] to node[1]; empty
    // on an edge joined from others.
    std::vector<int> pixels;
    // The pixel centres (x right, y down), from node[0] to node[1], and the
    // length of that path, px.
    std::vector<Eigen::Vector2d> path;
    double length = 0.0;
    std::array<int, 2> node{-1, -1};
    bool alive = true;    // false once merged into a junction, pruned or joined into another edge
    bool closed = false;  // a loop, with no node on it or only the one its ends meet at
  };

  // One end of an edge at a node.
  struct EdgeEnd {
    int edge = -1;
    int end = 0;  // 0: the edge's first pixel, 1: its last
    bool operator==(const EdgeEnd& other) const { return edge == other.edge && end == other.end; }
  };

  // The graph of a thinned image: 8-bit, one channel, continuous, non-zero
  // pixels the skeleton, its one-pixel border clear (the trace never looks
  // outside the image). Throws std::invalid_argument otherwise.
  explicit SkeletonGraph(const cv::Mat& skeleton);

  // Thinning splits a crossing of thick lines into two junctions joined by
  // a short bridge: junctions (three branches or more) joined by an edge of
  // at most merge_length become one node and the bridge goes; then any
  // open edge from a node back to itself of at most 2 merge_length + 2 (a
  // tiny loop inside a junction) goes too.
  void mergeJunctions(double merge_length);

  // Spurs: branches shorter than spur_length from a free end to a junction,
  // dropped shortest first while the junction keeps two branches (so that a
  // small star keeps its longest line); up to three passes.
  void pruneSpurs(double spur_length);

  // Nodes with two branches left join their two edges into one new edge
  // (alive, without pixels); an edge whose ends both meet at such a node
  // becomes a closed loop. Builds the branch lists of the nodes (incident)
  // and keeps them up to date as it joins.
  void joinPassThroughNodes();

  // At each junction (three branches or more) the branch ends are paired by
  // their straightest continuation, each branch's direction taken over
  // direction_reach pixels from the node.
  void pairBranches(int direction_reach);

  // The strokes: chains from every free end along edges and through paired
  // ends, then the loops through junctions, then the plain loops; a chain
  // passes through the centre of each junction it meets. Chains shorter
  // than speck_length are dropped; a closed chain ends at its start.
  std::vector<std::vector<Eigen::Vector2d>> strokes(double speck_length) const;

  // Every edge ever made, alive or not, in the order made.
  const std::vector<Edge>& edges() const { return edges_; }
  // The nodes as first found, merged or not.
  int nodeCount() const { return static_cast<int>(node_root_.size()); }
  // A node after merges.
  int root(int node) const;
  // The pixels of one node as first found (before merges).
  const std::vector<int>& nodePixels(int node) const { return node_pixels_[node]; }
  Eigen::Vector2d position(int pixel) const { return Eigen::Vector2d(pixel % width_, pixel / width_); }
  // The branches of each node (after merges): alive open edges, one for
  // each of their ends at it.
  std::vector<int> degrees() const;
  // The branch ends at a node (after merges; a node merged into another has
  // none), as joinPassThroughNodes or pairBranches left them: empty before.
  const std::vector<EdgeEnd>& incident(int node) const { return incident_[node]; }
  // The end an edge end continues into at a junction, after pairBranches.
  std::optional<EdgeEnd> partner(const EdgeEnd& end) const;
  // The centre of each node (after merges): its pixels averaged.
  std::vector<Eigen::Vector2d> nodeCentres() const;

 private:
  bool set(int p) const { return image_.data[p] != 0; }
  int mNeighbours(int p, int* out) const;
  void clusterNodes();
  void traceEdges();
  std::vector<std::vector<EdgeEnd>> branchLists() const;
  Eigen::Vector2d leavingDirection(const EdgeEnd& end, int direction_reach) const;

  cv::Mat image_;
  int width_;
  std::vector<int> pixels_;
  std::vector<int> node_of_;
  std::vector<uchar> degree_;
  std::vector<std::vector<int>> node_pixels_;
  mutable std::vector<int> node_root_;  // union-find, compressed as it is read
  std::vector<Edge> edges_;
  std::vector<std::vector<EdgeEnd>> incident_;
  bool incident_current_ = false;  // incident_ matches the edges
  std::map<std::pair<int, int>, EdgeEnd> partner_;
};

}  // namespace baxter
