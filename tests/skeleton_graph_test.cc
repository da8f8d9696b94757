// The skeleton graph of a thinned image, phase by phase, on small drawn
// skeletons ('#' a skeleton pixel, the border row and column clear; x the
// column, y the row); and the strokes of the repository's image, to the bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "planning/skeleton_graph.h"
#include "planning/stroke_extraction.h"

namespace baxter {
namespace {

using Path = std::vector<Eigen::Vector2d>;

cv::Mat skeletonOf(const std::vector<std::string>& rows) {
  cv::Mat image(static_cast<int>(rows.size()), static_cast<int>(rows.front().size()), CV_8UC1, cv::Scalar(0));
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      if (rows[y][x] == '#') image.at<uchar>(y, x) = 255;
    }
  }
  return image;
}

// The pixel centres from (x0, y0) to (x1, y1) along a row or a column.
Path run(int x0, int y0, int x1, int y1) {
  Path path;
  const int steps = std::max(std::abs(x1 - x0), std::abs(y1 - y0));
  for (int i = 0; i <= steps; ++i) {
    path.emplace_back(x0 + (x1 - x0) * i / std::max(steps, 1), y0 + (y1 - y0) * i / std::max(steps, 1));
  }
  return path;
}

Path operator+(Path a, const Path& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::vector<int> aliveEdges(const SkeletonGraph& graph) {
  std::vector<int> alive;
  for (size_t e = 0; e < graph.edges().size(); ++e) {
    if (graph.edges()[e].alive) alive.push_back(static_cast<int>(e));
  }
  return alive;
}

int nodeAt(const SkeletonGraph& graph, int x, int y, int width) {
  for (int node = 0; node < graph.nodeCount(); ++node) {
    for (int p : graph.nodePixels(node)) {
      if (p == y * width + x) return node;
    }
  }
  return -1;
}

const std::vector<std::string> kPlus{
    "...........",  //
    ".....#.....",  //
    ".....#.....",  //
    ".....#.....",  //
    ".....#.....",  //
    ".#########.",  //
    ".....#.....",  //
    ".....#.....",  //
    ".....#.....",  //
    ".....#.....",  //
    "...........",  //
};

TEST(SkeletonGraph, PlusSignIsFourEdgesFromItsCentre) {
  const SkeletonGraph graph(skeletonOf(kPlus));
  // Four ends and the centre, in the order the rows are scanned.
  ASSERT_EQ(graph.nodeCount(), 5);
  const int centre = nodeAt(graph, 5, 5, 11);
  EXPECT_EQ(centre, 2);
  EXPECT_EQ(graph.nodePixels(centre), std::vector<int>{5 * 11 + 5});
  ASSERT_EQ(graph.edges().size(), 4u);
  EXPECT_EQ(graph.edges()[0].path, run(5, 1, 5, 5));  // from the upper end
  EXPECT_EQ(graph.edges()[1].path, run(1, 5, 5, 5));  // from the left end
  EXPECT_EQ(graph.edges()[2].path, run(5, 5, 9, 5));  // from the centre, rightwards
  EXPECT_EQ(graph.edges()[3].path, run(5, 5, 5, 9));  // and down
  for (const auto& edge : graph.edges()) {
    EXPECT_EQ(edge.pixels.size(), 5u);
    EXPECT_EQ(edge.length, 4.0);
    EXPECT_TRUE(edge.alive);
    EXPECT_FALSE(edge.closed);
  }
  EXPECT_EQ(graph.edges()[2].node, (std::array<int, 2>{centre, nodeAt(graph, 9, 5, 11)}));
  const std::vector<int> degree = graph.degrees();
  EXPECT_EQ(degree, (std::vector<int>{1, 1, 4, 1, 1}));
}

TEST(SkeletonGraph, PlusSignPairsItsBranchesStraightAcross) {
  SkeletonGraph graph(skeletonOf(kPlus));
  graph.mergeJunctions(2);
  graph.pruneSpurs(3);  // the arms are longer
  graph.joinPassThroughNodes();
  EXPECT_EQ(aliveEdges(graph), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(graph.incident(2).size(), 4u);
  EXPECT_EQ(graph.incident(0).size(), 1u);
  graph.pairBranches(3);
  ASSERT_TRUE(graph.partner({0, 1}));
  EXPECT_EQ(*graph.partner({0, 1}), (SkeletonGraph::EdgeEnd{3, 0}));  // up with down
  EXPECT_EQ(*graph.partner({1, 1}), (SkeletonGraph::EdgeEnd{2, 0}));  // left with right
  EXPECT_EQ(*graph.partner({2, 0}), (SkeletonGraph::EdgeEnd{1, 1}));
  EXPECT_FALSE(graph.partner({0, 0})) << "a free end";
  const std::vector<Path> strokes = graph.strokes(2);
  ASSERT_EQ(strokes.size(), 2u);
  EXPECT_EQ(strokes[0], run(5, 1, 5, 9));
  EXPECT_EQ(strokes[1], run(1, 5, 9, 5));
}

TEST(SkeletonGraph, LIsOneEdgeAroundItsCorner) {
  SkeletonGraph graph(skeletonOf({
      "..........",  //
      ".#........",  //
      ".#........",  //
      ".#........",  //
      ".#........",  //
      ".#######..",  //
      "..........",  //
  }));
  EXPECT_EQ(graph.nodeCount(), 2) << "the corner has two neighbours";
  ASSERT_EQ(graph.edges().size(), 1u);
  const Path l = run(1, 1, 1, 5) + run(2, 5, 7, 5);
  EXPECT_EQ(graph.edges()[0].path, l);
  EXPECT_EQ(graph.edges()[0].length, 10.0);
  EXPECT_EQ(graph.edges()[0].node, (std::array<int, 2>{0, 1}));
  graph.mergeJunctions(2);
  graph.pruneSpurs(3);
  graph.joinPassThroughNodes();
  graph.pairBranches(3);
  EXPECT_EQ(graph.strokes(2), std::vector<Path>{l});
}

TEST(SkeletonGraph, StaircaseIsASimplePath) {
  // Under 8-adjacency the inner pixels would touch three others each.
  const SkeletonGraph graph(skeletonOf({
      "......",  //
      ".#....",  //
      ".##...",  //
      "..##..",  //
      "...#..",  //
      "......",  //
  }));
  EXPECT_EQ(graph.nodeCount(), 2);
  ASSERT_EQ(graph.edges().size(), 1u);
  EXPECT_EQ(graph.edges()[0].path, (Path{{1, 1}, {1, 2}, {2, 2}, {2, 3}, {3, 3}, {3, 4}}));
}

const std::vector<std::string> kLineWithSpur{
    "...................",  //
    "...................",  //
    "...................",  //
    "........#..........",  //
    "........#..........",  //
    "..###############..",  //
    "...................",  //
};

TEST(SkeletonGraph, LineWithAShortSpur) {
  SkeletonGraph graph(skeletonOf(kLineWithSpur));
  ASSERT_EQ(graph.nodeCount(), 4);  // the spur's tip, the line's ends, the junction
  ASSERT_EQ(graph.edges().size(), 3u);
  EXPECT_EQ(graph.edges()[0].path, run(8, 3, 8, 5));  // the spur, to the junction
  EXPECT_EQ(graph.edges()[1].path, run(2, 5, 8, 5));
  EXPECT_EQ(graph.edges()[2].path, run(8, 5, 16, 5));
  EXPECT_EQ(graph.degrees(), (std::vector<int>{1, 1, 3, 1}));
  graph.mergeJunctions(2);
  EXPECT_EQ(aliveEdges(graph).size(), 3u) << "one junction: nothing to merge";
  graph.pruneSpurs(3);
  EXPECT_EQ(aliveEdges(graph), (std::vector<int>{1, 2}));
  EXPECT_EQ(graph.degrees(), (std::vector<int>{0, 1, 2, 1}));
  graph.joinPassThroughNodes();
  // The junction is a pass-through node now: its two edges one new edge.
  ASSERT_EQ(aliveEdges(graph), std::vector<int>{3});
  const SkeletonGraph::Edge& line = graph.edges()[3];
  EXPECT_EQ(line.path, run(2, 5, 16, 5));
  EXPECT_EQ(line.length, 14.0);
  EXPECT_TRUE(line.pixels.empty());
  EXPECT_EQ(line.node, (std::array<int, 2>{1, 3}));
  EXPECT_TRUE(graph.incident(2).empty());
  EXPECT_EQ(graph.incident(1), (std::vector<SkeletonGraph::EdgeEnd>{{3, 0}}));
  graph.pairBranches(3);
  EXPECT_EQ(graph.strokes(2), std::vector<Path>{run(2, 5, 16, 5)});
}

TEST(SkeletonGraph, SpursAsLongAsTheLimitStay) {
  SkeletonGraph graph(skeletonOf(kLineWithSpur));
  graph.pruneSpurs(2);  // the spur is 2 px long
  EXPECT_EQ(aliveEdges(graph).size(), 3u);
  graph.joinPassThroughNodes();
  graph.pairBranches(3);
  const std::vector<Path> strokes = graph.strokes(0);
  ASSERT_EQ(strokes.size(), 2u);
  EXPECT_EQ(strokes[0], run(8, 3, 8, 5)) << "the spur, to the junction's centre";
  EXPECT_EQ(strokes[1], run(2, 5, 16, 5)) << "the line straight through";
}

TEST(SkeletonGraph, SmallStarKeepsItsLongestLine) {
  // Three branches of 2, 3 and 5 px at a junction, all shorter than the
  // spur length: only the shortest goes, the junction keeps two.
  SkeletonGraph graph(skeletonOf({
      "..........",  //
      "..........",  //
      ".....#....",  //
      ".....#....",  //
      "..####....",  //
      ".....#....",  //
      ".....#....",  //
      ".....#....",  //
      ".....#....",  //
      ".....#....",  //
      "..........",  //
  }));
  graph.mergeJunctions(1);
  graph.pruneSpurs(6);
  graph.joinPassThroughNodes();
  ASSERT_EQ(aliveEdges(graph).size(), 1u);
  EXPECT_EQ(graph.edges()[aliveEdges(graph)[0]].length, 3.0 + 5.0);
  graph.pairBranches(3);
  const std::vector<Path> strokes = graph.strokes(0);
  ASSERT_EQ(strokes.size(), 1u);
  EXPECT_EQ(strokes[0], run(2, 4, 5, 4) + run(5, 5, 5, 9));
}

const std::vector<std::string> kSplitCrossing{
    // A crossing that thinning split into two junctions, 2 px apart.
    "...................",  //
    "........#..........",  //
    "........#..........",  //
    "........#..........",  //
    "........#..........",  //
    "..###############..",  //
    "..........#........",  //
    "..........#........",  //
    "..........#........",  //
    "..........#........",  //
    "...................",  //
};

TEST(SkeletonGraph, CloseJunctionsAreMergedIntoOne) {
  SkeletonGraph graph(skeletonOf(kSplitCrossing));
  ASSERT_EQ(graph.nodeCount(), 6);
  ASSERT_EQ(graph.edges().size(), 5u);
  const int left_junction = nodeAt(graph, 8, 5, 19), right_junction = nodeAt(graph, 10, 5, 19);
  EXPECT_EQ(graph.edges()[2].path, run(8, 5, 10, 5)) << "the bridge";
  EXPECT_EQ(graph.degrees()[left_junction], 3);
  EXPECT_EQ(graph.degrees()[right_junction], 3);
  graph.mergeJunctions(3);
  EXPECT_EQ(graph.root(left_junction), graph.root(right_junction));
  EXPECT_FALSE(graph.edges()[2].alive);
  EXPECT_EQ(aliveEdges(graph).size(), 4u);
  EXPECT_EQ(graph.degrees()[graph.root(left_junction)], 4);
  EXPECT_EQ(graph.nodeCentres()[graph.root(left_junction)], Eigen::Vector2d(9, 5));
  graph.pruneSpurs(3);
  graph.joinPassThroughNodes();
  EXPECT_EQ(aliveEdges(graph).size(), 4u);
  graph.pairBranches(3);
  // Both lines run straight through the merged junction's centre.
  const std::vector<Path> strokes = graph.strokes(2);
  ASSERT_EQ(strokes.size(), 2u);
  EXPECT_EQ(strokes[0], run(8, 1, 8, 5) + run(9, 5, 10, 5) + run(10, 6, 10, 9));
  EXPECT_EQ(strokes[1], run(2, 5, 16, 5));
}

TEST(SkeletonGraph, JunctionsFartherApartStayTwo) {
  SkeletonGraph graph(skeletonOf(kSplitCrossing));
  graph.mergeJunctions(1);
  EXPECT_EQ(aliveEdges(graph).size(), 5u);
  EXPECT_EQ(graph.degrees(), (std::vector<int>{1, 1, 3, 3, 1, 1}));
}

TEST(SkeletonGraph, LoopWithoutNodesIsOneClosedEdge) {
  SkeletonGraph graph(skeletonOf({
      "........",  //
      ".######.",  //
      ".#....#.",  //
      ".#....#.",  //
      ".#....#.",  //
      ".######.",  //
      "........",  //
  }));
  EXPECT_EQ(graph.nodeCount(), 0);
  ASSERT_EQ(graph.edges().size(), 1u);
  const SkeletonGraph::Edge& loop = graph.edges()[0];
  EXPECT_TRUE(loop.closed);
  const Path square = run(1, 1, 6, 1) + run(6, 2, 6, 5) + run(5, 5, 1, 5) + run(1, 4, 1, 1);
  EXPECT_EQ(loop.path, square);
  EXPECT_EQ(loop.length, 18.0);
  graph.mergeJunctions(2);
  graph.pruneSpurs(3);
  graph.joinPassThroughNodes();
  graph.pairBranches(3);
  EXPECT_EQ(graph.strokes(2), std::vector<Path>{square});
}

TEST(SkeletonGraph, LoopWithATailLosesTheTailAndCloses) {
  SkeletonGraph graph(skeletonOf({
      "..........",  //
      ".######...",  //
      ".#....#...",  //
      ".#....###.",  //
      ".#....#...",  //
      ".######...",  //
      "..........",  //
  }));
  ASSERT_EQ(graph.nodeCount(), 2);  // where the tail leaves, its tip
  ASSERT_EQ(graph.edges().size(), 2u);
  EXPECT_EQ(graph.edges()[0].path, run(6, 3, 8, 3));
  const Path loop = run(6, 3, 6, 1) + run(5, 1, 1, 1) + run(1, 2, 1, 5) + run(2, 5, 6, 5) + run(6, 4, 6, 3);
  EXPECT_EQ(graph.edges()[1].path, loop);
  EXPECT_EQ(graph.edges()[1].node, (std::array<int, 2>{0, 0}));
  EXPECT_FALSE(graph.edges()[1].closed) << "not yet: its ends meet at a junction";
  graph.mergeJunctions(2);
  EXPECT_TRUE(graph.edges()[1].alive) << "too long to be a loop inside a junction";
  graph.pruneSpurs(3);
  EXPECT_FALSE(graph.edges()[0].alive);
  graph.joinPassThroughNodes();
  EXPECT_TRUE(graph.edges()[1].closed);
  graph.pairBranches(3);
  EXPECT_EQ(graph.strokes(2), std::vector<Path>{loop});
}

TEST(SkeletonGraph, SpecksAreDropped) {
  SkeletonGraph graph(skeletonOf({
      ".......",  //
      ".#.....",  //
      ".......",  //
      "..###..",  //
      ".......",  //
  }));
  // A lone pixel is a node without edges: nothing to draw at all.
  EXPECT_EQ(graph.nodeCount(), 3);
  ASSERT_EQ(graph.edges().size(), 1u);
  EXPECT_EQ(graph.strokes(3), std::vector<Path>{});
  EXPECT_EQ(graph.strokes(2), std::vector<Path>{run(2, 3, 4, 3)});
}

TEST(SkeletonGraph, RefusesImagesItCannotTrace) {
  cv::Mat touching = skeletonOf({"....", ".##.", "...#"});
  EXPECT_THROW(SkeletonGraph{touching}, std::invalid_argument);
  EXPECT_THROW(SkeletonGraph{cv::Mat(5, 5, CV_32FC1, cv::Scalar(0))}, std::invalid_argument);
  EXPECT_NO_THROW(SkeletonGraph{cv::Mat()});
}

// The strokes of the repository's image, held exactly: a change in the
// trace shows here first.
TEST(SkeletonGraph, HouseImageStrokesAreUnchanged) {
  const RasterStrokes raster =
      extractStrokesFromFile(std::string(BAXTER_SOURCE_DIR) + "/tests/fixtures/images/house.png", {});
  size_t points = 0;
  double length = 0, sum_x = 0, sum_y = 0;
  for (const auto& stroke : raster.strokes_px) {
    points += stroke.size();
    for (size_t i = 0; i < stroke.size(); ++i) {
      sum_x += stroke[i].x();
      sum_y += stroke[i].y();
      if (i > 0) length += (stroke[i] - stroke[i - 1]).norm();
    }
  }
  EXPECT_EQ(raster.strokes_px.size(), 5u);
  EXPECT_EQ(points, 71u);
  // Bit for bit: 1514.4568045674657, 16345.452763109957, 13543.311634737473.
  EXPECT_EQ(length, 0x1.7a9d3c49397b7p+10);
  EXPECT_EQ(sum_x, 0x1.fecb9f4243f0dp+13);
  EXPECT_EQ(sum_y, 0x1.a73a7e3a5a6dfp+13);
}

}  // namespace
}  // namespace baxter
