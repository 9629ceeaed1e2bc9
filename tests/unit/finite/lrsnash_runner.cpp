#include "lrsnash_runner.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace gig::finite::testing {
namespace {

// A private directory (mode 0700 from mkdtemp) removed with its files on scope exit.
class TempDir {
 public:
  TempDir() {
    const char* base = std::getenv("TMPDIR");
    std::string tmpl = std::string(base && *base ? base : "/tmp") + "/gig-lrsnash-XXXXXX";
    std::vector<char> buf(tmpl.begin(), tmpl.end());
    buf.push_back('\0');
    if (mkdtemp(buf.data()) == nullptr)
      throw std::runtime_error("mkdtemp: " + std::string(std::strerror(errno)));
    path_ = buf.data();
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

std::string IntegerText(double v) {
  if (v != std::round(v) || std::abs(v) > 1e15)
    throw std::runtime_error("RunLrsnash: payoff " + std::to_string(v) + " is not an integer");
  std::ostringstream s;
  s << static_cast<long long>(v);
  return s.str();
}

void WriteGame(const std::string& path, const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  std::ofstream out(path);
  out << a.rows() << " " << a.cols() << "\n";
  for (const Eigen::MatrixXd* m : {&a, &b}) {
    out << "\n";
    for (int i = 0; i < m->rows(); ++i) {
      for (int j = 0; j < m->cols(); ++j) out << (j ? " " : "") << IntegerText((*m)(i, j));
      out << "\n";
    }
  }
  if (!out) throw std::runtime_error("RunLrsnash: cannot write " + path);
}

// Runs `program input` with stdout to `output`, stderr to `errors`; the exit status.
int Spawn(const std::string& program, const std::string& input, const std::string& output,
          const std::string& errors) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, output.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, errors.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  std::vector<std::string> args{program, input};
  std::vector<char*> argv;
  for (std::string& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("posix_spawn " + program + ": " + std::strerror(rc));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("waitpid: " + std::string(std::strerror(errno)));
  if (!WIFEXITED(status)) throw std::runtime_error(program + " was killed by a signal");
  return WEXITSTATUS(status);
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// "<player> p₁ … p_k <payoff>": the k probabilities.
Eigen::VectorXd ParseStrategy(const std::vector<std::string>& tokens, int k,
                              const std::string& line) {
  if (static_cast<int>(tokens.size()) != k + 2)
    throw std::runtime_error("lrsnash: expected " + std::to_string(k + 2) + " numbers in '" +
                             line + "'");
  Eigen::VectorXd v(k);
  for (int i = 0; i < k; ++i) v[i] = ParseRational(tokens[i + 1]);
  return v;
}

}  // namespace

double ParseRational(const std::string& text) {
  const auto slash = text.find('/');
  auto integer = [&](const std::string& s) {
    if (s.empty() || s.find_first_not_of("-0123456789") != std::string::npos ||
        s.find('-', 1) != std::string::npos)
      throw std::runtime_error("lrsnash: '" + text + "' is not a rational number");
    return std::strtold(s.c_str(), nullptr);  // long double: exact up to 2⁶⁴
  };
  if (slash == std::string::npos) return static_cast<double>(integer(text));
  const long double p = integer(text.substr(0, slash)), q = integer(text.substr(slash + 1));
  if (!(q > 0)) throw std::runtime_error("lrsnash: '" + text + "' has a bad denominator");
  return static_cast<double>(p / q);
}

std::string LrsnashPath() {
  const std::string path = GIG_LRSNASH;
  if (path.empty() || path.find("NOTFOUND") != std::string::npos) return "";
  if (access(path.c_str(), X_OK) != 0) return "";
  return path;
}

std::vector<LrsEquilibrium> RunLrsnash(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const std::string program = LrsnashPath();
  if (program.empty()) throw std::runtime_error("lrsnash not found: apt-get install lrslib");
  TempDir dir;
  const std::string input = dir.path() + "/game", output = dir.path() + "/out",
                    errors = dir.path() + "/err";
  WriteGame(input, a, b);
  const int status = Spawn(program, input, output, errors);
  if (status != 0)
    throw std::runtime_error("lrsnash exited with status " + std::to_string(status) + ": " +
                             ReadAll(errors));
  std::istringstream text(ReadAll(output));
  std::vector<LrsEquilibrium> pairs;
  std::vector<Eigen::VectorXd> columns;  // the "2 ..." lines waiting for their "1 ..." line
  long reported = -1;
  std::string line;
  while (std::getline(text, line)) {
    const std::string count_tag = "*Number of equilibria found:";
    if (line.rfind(count_tag, 0) == 0) reported = std::stol(line.substr(count_tag.size()));
    if (line.empty() || line[0] == '*') continue;
    std::istringstream words(line);
    std::vector<std::string> tokens;
    for (std::string w; words >> w;) tokens.push_back(w);
    if (tokens.empty()) continue;
    if (tokens[0] == "2") {
      columns.push_back(ParseStrategy(tokens, static_cast<int>(a.cols()), line));
    } else if (tokens[0] == "1") {
      if (columns.empty()) throw std::runtime_error("lrsnash: a row strategy with no column: " + line);
      const Eigen::VectorXd x = ParseStrategy(tokens, static_cast<int>(a.rows()), line);
      for (const Eigen::VectorXd& y : columns) pairs.push_back({x, y});
      columns.clear();
    } else {
      throw std::runtime_error("lrsnash: unexpected line '" + line + "'");
    }
  }
  if (!columns.empty()) throw std::runtime_error("lrsnash: column strategies with no row");
  if (reported != static_cast<long>(pairs.size()))
    throw std::runtime_error("lrsnash reported " + std::to_string(reported) +
                             " equilibria but printed " + std::to_string(pairs.size()));
  return pairs;
}

}  // namespace gig::finite::testing
