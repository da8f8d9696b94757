#include "game/game_session.h"

#include <cctype>
#include <chrono>
#include <cstdio>
#include <istream>
#include <opencv2/imgproc.hpp>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "control/force_band.h"

namespace baxter {

const char* playerName(Player player) { return player == Player::kRobot ? "robot" : "person"; }

namespace {

std::string cellText(int cell) { return std::to_string(cell + 1); }

// The board with the free cells numbered, as the person sees the sheet.
std::string numberedBoard(const GameBoard& board) {
  std::string out;
  for (int r = 0; r < 3; ++r) {
    out += "  ";
    for (int c = 0; c < 3; ++c) {
      const int cell = 3 * r + c;
      out += board.cells[cell] == Mark::kEmpty ? cellText(cell) : markName(board.cells[cell]);
      if (c < 2) out += " | ";
    }
    out += r < 2 ? "\n  --+---+--\n" : "\n";
  }
  return out;
}

}  // namespace

std::string TerminalOpponent::readLine(const std::string& what) {
  std::string line;
  if (!std::getline(in_, line)) {
    throw std::runtime_error("the terminal closed while waiting for " + what);
  }
  return line;
}

Player TerminalOpponent::askWhoStarts() {
  for (;;) {
    out_ << "Who starts, the robot or you? [r/p] " << std::flush;
    std::string answer = readLine("who starts");
    for (char& c : answer) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const size_t first = answer.find_first_not_of(" \t\r");
    answer = first == std::string::npos ? "" : answer.substr(first);
    while (!answer.empty() && std::isspace(static_cast<unsigned char>(answer.back()))) answer.pop_back();
    if (answer == "r" || answer == "robot") return Player::kRobot;
    if (answer == "p" || answer == "person" || answer == "me" || answer == "i") return Player::kPerson;
    out_ << "Please answer r (the robot starts) or p (you start).\n";
  }
}

void TerminalOpponent::waitForMove(const MoveRequest& request) {
  if (!request.problem.empty()) out_ << "I could not take your move: " << request.problem << ".\n";
  out_ << numberedBoard(request.board) << "Your turn: draw your " << markName(request.mark)
       << " in a free cell, put the sheet back in front of me, then press Enter. " << std::flush;
  readLine("the person's move");
}

void TerminalOpponent::moveSeen(Player player, int cell, Mark mark) {
  out_ << (player == Player::kRobot ? "I played " : "You played ") << markName(mark) << " in cell "
       << cellText(cell) << ".\n";
}

void TerminalOpponent::gameOver(const std::string& winner) {
  out_ << (winner == "robot" ? "I won." : winner == "person" ? "You won." : "A draw.") << "\n";
}

GameSetup defaultGameSetup(const SceneConfig& scene, const BothArms& initial_pose, double control_period) {
  GameSetup setup;
  setup.controller.type = ControllerType::kImpedance;
  GameConfig& config = setup.game;
  config.session.initial_pose = initial_pose;
  config.session.sheet = scene.sheet;
  config.session.front_view = frontViewOf(scene.sheet);
  config.session.pen_force_band = penForceBand(setup.controller);
  config.session.contact_detection_force = setup.controller.velocity.contact_force_min / 2;
  config.move_pictures = config.session.sheet_estimation;
  for (StrokePlanConfig* planning : {&config.board_planning, &config.mark_planning}) {
    planning->sheet = scene.sheet;
    planning->timing.period = control_period;
  }
  config.board_planning.timing.max_drawing_speed = 0.05;
  config.mark_planning.timing.max_drawing_speed = 0.025;
  return setup;
}

GameSession::GameSession(RobotBackend& robot, const RobotModel& model, GameConfig config,
                         DrawingController& controller, const SimulationTruth* truth)
    : robot_(robot),
      model_(model),
      config_(std::move(config)),
      controller_(controller),
      truth_(truth),
      camera_chain_(model.armChain("base", "left_hand_camera")) {}

cv::Mat GameSession::frontView() {
  const SheetEstimate estimate =
      estimateSheetPose(robot_, camera_chain_, config_.session.sheet, config_.move_pictures);
  return warpToFrontView(estimate.last_frame.image, estimate.dot_pixels, config_.session.front_view);
}

GameDrawing GameSession::draw(const std::string& name, int move, const std::string& shape,
                              const StrokePlanConfig& planning, bool only_new_ink) {
  const auto wall_start = std::chrono::steady_clock::now();
  GameDrawing drawing;
  drawing.name = name;
  drawing.move = move;
  if (truth_) {
    drawing.have_truth = true;
    drawing.true_rMo = truth_->trueSheetPose();
  }
  const StrokePlan plan = planStrokes(shape, planning);
  DrawingSession session(robot_, model_, config_.session, truth_);
  SessionResult& result = drawing.result;
  result = session.run(plan.trajectory, controller_);
  if (!result.completed) throw std::runtime_error(shape + ": " + result.stop_reason);
  if (only_new_ink) {
    // The drawn picture of this drawing alone: the ink of the front view
    // after it that was not there before it (the sheet estimate's picture),
    // so that the board and the earlier marks do not count against it.
    const FrontView& view = config_.session.front_view;
    const cv::Mat before = warpToFrontView(result.camera_before.image, result.sheet.dot_pixels, view);
    cv::Mat old_ink = drawnImage(before, view, config_.session.ink_threshold).ink;
    cv::dilate(old_ink, old_ink, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(5, 5)));
    cv::Mat only_new = result.drawn_front_view.clone();
    only_new.setTo(cv::Scalar(255), old_ink);
    result.drawn = drawnImage(only_new, view, config_.session.ink_threshold);
    result.expected_vs_drawn = compareDrawings(result.expected, result.drawn, view);
  }
  drawing.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return drawing;
}

GameResult GameSession::play(Opponent& opponent, const std::function<void(const std::string&)>& progress) {
  auto say = [&](const std::string& line) {
    if (progress) progress(line);
  };
  if (config_.person_mark == Mark::kEmpty) throw std::invalid_argument("the person's mark must be x or o");
  GameResult game;
  game.first = config_.first;
  game.person_mark = config_.person_mark;
  game.robot_mark = otherMark(config_.person_mark);
  const TicTacToeBoard& board = config_.board;
  char text[256];

  StrokePlanConfig board_planning = config_.board_planning;
  board_planning.centre = board.centre;
  std::snprintf(text, sizeof text, "shape:board:%g", board.size * 1000);
  GameDrawing board_drawing = draw("board", 0, text, board_planning, false);
  game.board_front_view = board_drawing.result.drawn_front_view;
  std::snprintf(text, sizeof text, "board drawn: coverage %.2f, chamfer %.2f mm (robot time %.0f s)",
                board_drawing.result.expected_vs_drawn.coverage,
                board_drawing.result.expected_vs_drawn.chamfer_mm, robot_.time());
  say(text);
  game.drawings.push_back(std::move(board_drawing));

  Player turn = config_.first;
  while (!game.board.over()) {
    GameMove move;
    move.number = static_cast<int>(game.moves.size()) + 1;
    move.player = turn;
    if (turn == Player::kRobot) {
      const MinimaxChoice choice = minimaxMove(game.board, game.robot_mark);
      move.cell = choice.cell;
      move.mark = game.robot_mark;
      move.minimax_value = choice.value;
      StrokePlanConfig planning = config_.mark_planning;
      const Eigen::Vector2d centre = board.cellCentre(move.cell / 3, move.cell % 3);
      planning.centre = centre;
      std::snprintf(text, sizeof text, "shape:%s:%g", move.mark == Mark::kCross ? "cross" : "circle-mark",
                    board.markSize() * 1000);
      GameDrawing drawing = draw("move " + std::to_string(move.number) + ": " + markName(move.mark) +
                                     " in cell " + cellText(move.cell),
                                 move.number, text, planning, true);
      move.front_view = drawing.result.drawn_front_view;
      std::snprintf(text, sizeof text, "move %d: robot %s in cell %d (minimax %+d), coverage %.2f",
                    move.number, markName(move.mark), move.cell + 1, choice.value,
                    drawing.result.expected_vs_drawn.coverage);
      game.drawings.push_back(std::move(drawing));
    } else {
      const cv::Mat before = frontView();
      MoveRequest request;
      request.board = game.board;
      request.mark = game.person_mark;
      for (;; ++request.attempt) {
        opponent.waitForMove(request);
        move.front_view = frontView();
        move.detection = detectMove(before, move.front_view, config_.session.front_view, board, game.board,
                                    config_.detection);
        if (move.detection.status == MoveDetectionStatus::kFound) break;
        say("move " + std::to_string(move.number) + ": person's mark not taken (attempt " +
            std::to_string(request.attempt) + "): " + move.detection.message);
        if (request.attempt >= config_.max_attempts) {
          throw std::runtime_error("the person's move " + std::to_string(move.number) +
                                   " was not seen after " + std::to_string(request.attempt) +
                                   " attempts: " + move.detection.message);
        }
        request.problem = move.detection.message;
      }
      move.attempts = request.attempt;
      move.cell = move.detection.cell;
      move.mark = game.person_mark;
      std::snprintf(text, sizeof text, "move %d: person %s in cell %d (outline %.0f px, attempt %d)",
                    move.number, markName(move.mark), move.cell + 1, move.detection.contour_area_px,
                    move.attempts);
    }
    game.board.cells[move.cell] = move.mark;
    move.robot_time_s = robot_.time();
    say(text);
    opponent.moveSeen(move.player, move.cell, move.mark);
    game.moves.push_back(std::move(move));
    turn = turn == Player::kRobot ? Player::kPerson : Player::kRobot;
  }
  const Mark winner = game.board.winner();
  game.winner = winner == Mark::kEmpty ? "draw" : winner == game.robot_mark ? "robot" : "person";
  opponent.gameOver(game.winner);
  say("game over: " + game.winner);
  return game;
}

}  // namespace baxter
