#include "gig/finite/textbook_games.h"

namespace gig::finite {

NormalFormGame MatchingPennies() {
  Eigen::MatrixXd a(2, 2);
  a << 1, -1, -1, 1;
  return NormalFormGame::Bimatrix(a, -a);
}

NormalFormGame BattleOfTheSexes() {
  Eigen::MatrixXd a(2, 2), b(2, 2);
  a << 2, 0, 0, 1;
  b << 1, 0, 0, 2;
  return NormalFormGame::Bimatrix(a, b);
}

NormalFormGame PrisonersDilemma() {
  Eigen::MatrixXd a(2, 2);
  a << 3, 0, 5, 1;
  return NormalFormGame::Bimatrix(a, a.transpose());
}

NormalFormGame RockPaperScissors() {
  Eigen::MatrixXd a(3, 3);
  a << 0, -1, 1, 1, 0, -1, -1, 1, 0;
  return NormalFormGame::Bimatrix(a, -a);
}

}  // namespace gig::finite
