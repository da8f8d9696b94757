#include "planning/skeleton_graph.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace baxter {
namespace {

double pathLength(const std::vector<Eigen::Vector2d>& path) {
  double length = 0;
  for (size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

std::pair<int, int> key(const SkeletonGraph::EdgeEnd& end) { return std::make_pair(end.edge, end.end); }

// Whether the outermost rows and columns of an image are all zero.
bool borderClear(const cv::Mat& image) {
  if (image.rows == 0 || image.cols == 0) return true;
  if (cv::countNonZero(image.row(0)) || cv::countNonZero(image.row(image.rows - 1))) return false;
  return !cv::countNonZero(image.col(0)) && !cv::countNonZero(image.col(image.cols - 1));
}

}  // namespace

SkeletonGraph::SkeletonGraph(const cv::Mat& skeleton) : image_(skeleton), width_(skeleton.cols) {
  if (image_.type() != CV_8UC1 || (!image_.empty() && !image_.isContinuous())) {
    throw std::invalid_argument("SkeletonGraph: the skeleton must be a continuous 8-bit one-channel image");
  }
  if (!borderClear(image_)) {
    throw std::invalid_argument("SkeletonGraph: the skeleton's one-pixel border must be clear");
  }
  for (int y = 1; y < image_.rows - 1; ++y) {
    const uchar* row = image_.ptr<uchar>(y);
    for (int x = 1; x < image_.cols - 1; ++x) {
      if (row[x]) pixels_.push_back(y * width_ + x);
    }
  }
  node_of_.assign(image_.total(), -1);
  degree_.assign(image_.total(), 0);
  int neighbours[8];
  for (int p : pixels_) degree_[p] = static_cast<uchar>(mNeighbours(p, neighbours));
  clusterNodes();
  traceEdges();
  for (Edge& edge : edges_) {
    for (int p : edge.pixels) edge.path.push_back(position(p));
    edge.length = pathLength(edge.path);
  }
  incident_.resize(node_pixels_.size());
}

// m-adjacency: the four side neighbours, and a diagonal one only when
// neither pixel beside both is set.
int SkeletonGraph::mNeighbours(int p, int* out) const {
  int n = 0;
  const int up = p - width_, down = p + width_;
  const bool l = set(p - 1), r = set(p + 1), u = set(up), d = set(down);
  if (l) out[n++] = p - 1;
  if (r) out[n++] = p + 1;
  if (u) out[n++] = up;
  if (d) out[n++] = down;
  if (!u && !l && set(up - 1)) out[n++] = up - 1;
  if (!u && !r && set(up + 1)) out[n++] = up + 1;
  if (!d && !l && set(down - 1)) out[n++] = down - 1;
  if (!d && !r && set(down + 1)) out[n++] = down + 1;
  return n;
}

void SkeletonGraph::clusterNodes() {
  const int offsets[8] = {-width_ - 1, -width_, -width_ + 1, -1, 1, width_ - 1, width_, width_ + 1};
  for (int p : pixels_) {
    if (degree_[p] == 2 || node_of_[p] >= 0) continue;
    const int id = static_cast<int>(node_pixels_.size());
    node_pixels_.emplace_back();
    std::vector<int> stack{p};
    node_of_[p] = id;
    while (!stack.empty()) {
      const int q = stack.back();
      stack.pop_back();
      node_pixels_[id].push_back(q);
      for (int offset : offsets) {
        const int r = q + offset;
        if (set(r) && degree_[r] != 2 && node_of_[r] < 0) {
          node_of_[r] = id;
          stack.push_back(r);
        }
      }
    }
  }
  node_root_.resize(node_pixels_.size());
  std::iota(node_root_.begin(), node_root_.end(), 0);
}

void SkeletonGraph::traceEdges() {
  std::vector<uchar> visited(image_.total(), 0);
  int neighbours[8], next_neighbours[8];
  for (size_t node = 0; node < node_pixels_.size(); ++node) {
    for (int p : node_pixels_[node]) {
      const int count = mNeighbours(p, neighbours);
      for (int k = 0; k < count; ++k) {
        const int q = neighbours[k];
        if (node_of_[q] >= 0 || visited[q]) continue;
        Edge edge;
        edge.pixels = {p, q};
        edge.node[0] = static_cast<int>(node);
        visited[q] = 1;
        int previous = p, current = q;
        while (true) {
          const int n = mNeighbours(current, next_neighbours);
          int next = -1;
          for (int j = 0; j < n; ++j) {
            if (next_neighbours[j] != previous) next = next_neighbours[j];
          }
          if (next < 0 || (node_of_[next] < 0 && visited[next])) break;
          edge.pixels.push_back(next);
          if (node_of_[next] >= 0) {
            edge.node[1] = node_of_[next];
            break;
          }
          visited[next] = 1;
          previous = current;
          current = next;
        }
        if (edge.node[1] < 0) edge.node[1] = edge.node[0];  // cannot happen on a clean skeleton
        edges_.push_back(std::move(edge));
      }
    }
  }
  // What is left of degree two are loops without any node.
  for (int p : pixels_) {
    if (degree_[p] != 2 || visited[p]) continue;
    Edge loop;
    loop.closed = true;
    int previous = -1, current = p;
    while (!visited[current]) {
      visited[current] = 1;
      loop.pixels.push_back(current);
      const int n = mNeighbours(current, next_neighbours);
      int next = -1;
      for (int j = 0; j < n; ++j) {
        if (next_neighbours[j] != previous && !visited[next_neighbours[j]]) {
          next = next_neighbours[j];
          break;
        }
      }
      if (next < 0) break;
      previous = current;
      current = next;
    }
    loop.pixels.push_back(loop.pixels.front());
    edges_.push_back(std::move(loop));
  }
}

int SkeletonGraph::root(int node) const {
  while (node_root_[node] != node) node = node_root_[node] = node_root_[node_root_[node]];
  return node;
}

std::vector<int> SkeletonGraph::degrees() const {
  std::vector<int> degree(nodeCount(), 0);
  for (const auto& edge : edges_) {
    if (!edge.alive || edge.closed) continue;
    ++degree[root(edge.node[0])];
    ++degree[root(edge.node[1])];
  }
  return degree;
}

void SkeletonGraph::mergeJunctions(double merge_length) {
  incident_current_ = false;
  const std::vector<int> degree = degrees();
  for (auto& edge : edges_) {
    if (!edge.alive || edge.closed) continue;
    const int a = root(edge.node[0]), b = root(edge.node[1]);
    if (a != b && degree[a] >= 3 && degree[b] >= 3 && edge.length <= merge_length) {
      node_root_[root(a)] = root(b);
      edge.alive = false;
    }
  }
  for (auto& edge : edges_) {
    if (edge.alive && !edge.closed && root(edge.node[0]) == root(edge.node[1]) &&
        edge.length <= 2 * merge_length + 2)
      edge.alive = false;  // a tiny loop inside a junction
  }
}

void SkeletonGraph::pruneSpurs(double spur_length) {
  incident_current_ = false;
  for (int pass = 0; pass < 3; ++pass) {
    std::vector<int> degree = degrees();
    std::vector<int> candidates;
    for (size_t e = 0; e < edges_.size(); ++e) {
      const auto& edge = edges_[e];
      if (!edge.alive || edge.closed || edge.length >= spur_length) continue;
      const int a = root(edge.node[0]), b = root(edge.node[1]);
      if ((degree[a] == 1 && degree[b] >= 3) || (degree[b] == 1 && degree[a] >= 3)) candidates.push_back(e);
    }
    std::sort(candidates.begin(), candidates.end(),
              [&](int x, int y) { return edges_[x].length < edges_[y].length; });
    bool changed = false;
    for (int e : candidates) {
      const int a = root(edges_[e].node[0]), b = root(edges_[e].node[1]);
      const int junction = degree[a] >= 3 ? a : b;
      if (degree[junction] <= 2) continue;
      edges_[e].alive = false;
      --degree[a];
      --degree[b];
      changed = true;
    }
    if (!changed) break;
  }
}

std::vector<std::vector<SkeletonGraph::EdgeEnd>> SkeletonGraph::branchLists() const {
  std::vector<std::vector<EdgeEnd>> incident(nodeCount());
  for (size_t e = 0; e < edges_.size(); ++e) {
    if (!edges_[e].alive || edges_[e].closed) continue;
    incident[root(edges_[e].node[0])].push_back({static_cast<int>(e), 0});
    incident[root(edges_[e].node[1])].push_back({static_cast<int>(e), 1});
  }
  return incident;
}

void SkeletonGraph::joinPassThroughNodes() {
  incident_ = branchLists();
  incident_current_ = true;
  for (int node = 0; node < nodeCount(); ++node) {
    if (root(node) != node) continue;
    while (incident_[node].size() == 2) {
      const EdgeEnd first = incident_[node][0], second = incident_[node][1];
      if (first.edge == second.edge) {
        edges_[first.edge].closed = true;  // a loop through this node only
        incident_[node].clear();
        break;
      }
      // The joined path runs first's far end -> node -> second's far end.
      Edge merged;
      merged.path = edges_[first.edge].path;
      if (first.end == 0) std::reverse(merged.path.begin(), merged.path.end());
      std::vector<Eigen::Vector2d> tail = edges_[second.edge].path;
      if (second.end == 1) std::reverse(tail.begin(), tail.end());
      merged.path.insert(merged.path.end(),
                         tail.begin() + ((tail.front() - merged.path.back()).norm() == 0 ? 1 : 0),
                         tail.end());
      merged.length = pathLength(merged.path);
      merged.node[0] = root(edges_[first.edge].node[1 - first.end]);
      merged.node[1] = root(edges_[second.edge].node[1 - second.end]);
      edges_[first.edge].alive = edges_[second.edge].alive = false;
      const int id = static_cast<int>(edges_.size());
      edges_.push_back(merged);
      incident_[node].clear();
      for (int end = 0; end < 2; ++end) {
        auto& list = incident_[merged.node[end]];
        const EdgeEnd old =
            end == 0 ? EdgeEnd{first.edge, 1 - first.end} : EdgeEnd{second.edge, 1 - second.end};
        auto it = std::find(list.begin(), list.end(), old);
        if (it != list.end()) *it = {id, end};
      }
      if (merged.node[0] == merged.node[1] && incident_[merged.node[0]].size() == 2 &&
          incident_[merged.node[0]][0].edge == id && incident_[merged.node[0]][1].edge == id) {
        edges_[id].closed = true;
        incident_[merged.node[0]].clear();
      }
    }
  }
}

// Far enough along the branch to see past the junction's blur, near enough
// that a curve still points where it goes on.
Eigen::Vector2d SkeletonGraph::leavingDirection(const EdgeEnd& end, int direction_reach) const {
  const auto& path = edges_[end.edge].path;
  const int n = static_cast<int>(path.size());
  const int k = std::min(n - 1, direction_reach);
  const Eigen::Vector2d from = end.end == 0 ? path[0] : path[n - 1];
  const Eigen::Vector2d to = end.end == 0 ? path[k] : path[n - 1 - k];
  const Eigen::Vector2d d = to - from;
  return d.norm() > 0 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d::Zero();
}

void SkeletonGraph::pairBranches(int direction_reach) {
  if (!incident_current_) {
    incident_ = branchLists();
    incident_current_ = true;
  }
  partner_.clear();
  for (int node = 0; node < nodeCount(); ++node) {
    if (root(node) != node || incident_[node].size() < 3) continue;
    const auto& ends = incident_[node];
    struct Pairing {
      double turn;
      size_t a, b;
    };
    std::vector<Pairing> pairings;
    for (size_t i = 0; i < ends.size(); ++i) {
      for (size_t j = i + 1; j < ends.size(); ++j) {
        const double straightness =
            -leavingDirection(ends[i], direction_reach).dot(leavingDirection(ends[j], direction_reach));
        pairings.push_back({std::acos(std::clamp(straightness, -1.0, 1.0)), i, j});
      }
    }
    std::sort(pairings.begin(), pairings.end(),
              [](const Pairing& x, const Pairing& y) { return x.turn < y.turn; });
    std::vector<bool> taken(ends.size(), false);
    for (const Pairing& p : pairings) {
      if (taken[p.a] || taken[p.b]) continue;
      taken[p.a] = taken[p.b] = true;
      partner_[key(ends[p.a])] = ends[p.b];
      partner_[key(ends[p.b])] = ends[p.a];
    }
  }
}

std::optional<SkeletonGraph::EdgeEnd> SkeletonGraph::partner(const EdgeEnd& end) const {
  const auto it = partner_.find(key(end));
  if (it == partner_.end()) return std::nullopt;
  return it->second;
}

std::vector<Eigen::Vector2d> SkeletonGraph::nodeCentres() const {
  std::vector<Eigen::Vector2d> centre(nodeCount(), Eigen::Vector2d::Zero());
  std::vector<int> count(nodeCount(), 0);
  for (int node = 0; node < nodeCount(); ++node) {
    for (int p : nodePixels(node)) {
      centre[root(node)] += position(p);
      ++count[root(node)];
    }
  }
  for (int node = 0; node < nodeCount(); ++node) {
    if (count[node] > 0) centre[node] /= count[node];
  }
  return centre;
}

std::vector<std::vector<Eigen::Vector2d>> SkeletonGraph::strokes(double speck_length) const {
  std::vector<std::vector<EdgeEnd>> rebuilt;
  if (!incident_current_) rebuilt = branchLists();
  const std::vector<std::vector<EdgeEnd>>& incident = incident_current_ ? incident_ : rebuilt;
  // Strokes meet at the centre of a junction, where the lines cross.
  const std::vector<Eigen::Vector2d> centre = nodeCentres();
  auto addJunctionCentre = [&](const EdgeEnd& end, std::vector<Eigen::Vector2d>& chain) {
    const int node = root(edges_[end.edge].node[end.end]);
    if (incident[node].size() < 3) return;
    if (chain.empty() || (chain.back() - centre[node]).norm() > 0.5) chain.push_back(centre[node]);
  };
  std::vector<bool> used(edges_.size(), false);
  std::vector<std::vector<Eigen::Vector2d>> chains;
  std::vector<bool> chain_closed;
  auto walk = [&](const EdgeEnd start) {
    std::vector<Eigen::Vector2d> chain;
    addJunctionCentre(start, chain);
    EdgeEnd at = start;
    bool closed = false;
    while (true) {
      used[at.edge] = true;
      std::vector<Eigen::Vector2d> piece = edges_[at.edge].path;
      if (at.end == 1) std::reverse(piece.begin(), piece.end());
      const size_t skip = !chain.empty() && (piece.front() - chain.back()).norm() == 0 ? 1 : 0;
      chain.insert(chain.end(), piece.begin() + skip, piece.end());
      const EdgeEnd far{at.edge, 1 - at.end};
      addJunctionCentre(far, chain);
      const auto it = partner_.find(key(far));
      if (it == partner_.end()) break;
      if (used[it->second.edge]) {
        closed = it->second == start;
        break;
      }
      at = it->second;
    }
    chains.push_back(std::move(chain));
    chain_closed.push_back(closed);
  };
  // From every free end; then what remains: loops through junctions, and
  // the plain loops.
  for (size_t e = 0; e < edges_.size(); ++e) {
    if (!edges_[e].alive || edges_[e].closed || used[e]) continue;
    for (int end = 0; end < 2 && !used[e]; ++end) {
      if (!partner_.count(key({static_cast<int>(e), end}))) walk({static_cast<int>(e), end});
    }
  }
  for (size_t e = 0; e < edges_.size(); ++e) {
    if (!edges_[e].alive || used[e]) continue;
    if (edges_[e].closed) {
      used[e] = true;
      chains.push_back(edges_[e].path);
      chain_closed.push_back(true);
    } else {
      walk({static_cast<int>(e), 0});
    }
  }

  // Specks: isolated pieces and blobs without edges.
  std::vector<std::vector<Eigen::Vector2d>> kept;
  for (size_t s = 0; s < chains.size(); ++s) {
    auto& chain = chains[s];
    if (chain.empty()) continue;
    if (pathLength(chain) < speck_length) continue;
    if (chain_closed[s] && (chain.front() - chain.back()).norm() > 0) chain.push_back(chain.front());
    kept.push_back(std::move(chain));
  }
  return kept;
}

}  // namespace baxter
