// Headless Chromium (Debian package chromium) for the report tests: it
// renders a page, and its log carries the page's console messages.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace gig::testing {

inline std::string FindChromium() {
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    std::string out;
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen((std::string("command -v ") + name + " 2>/dev/null").c_str(), "r"),
                                               pclose);
    std::array<char, 512> buf;
    while (pipe && std::fgets(buf.data(), buf.size(), pipe.get())) out += buf.data();
    std::string path = out.substr(0, out.find('\n'));
    if (!path.empty()) return path;
  }
  return "";
}

struct BrowserRun {
  int status = -1;
  std::string out, log;  // stdout; stderr (the browser's log, with console messages)
};

inline BrowserRun RunChromium(const std::string& chromium, const std::string& args, const std::string& dir) {
  const std::string log = dir + "/chromium.log";
  // A fresh profile; no sandbox (tests may run as root in a container); the
  // virtual time budget lets the page's load handler run before the dump.
  const std::string cmd = "mkdir -p " + dir + " && " + chromium +
                          " --headless --no-sandbox --disable-gpu --no-first-run --user-data-dir=" + dir +
                          "/profile --enable-logging=stderr --v=0 --virtual-time-budget=5000 " + args + " 2>" + log;
  BrowserRun r;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::array<char, 4096> buf;
  while (pipe && std::fgets(buf.data(), buf.size(), pipe.get())) r.out += buf.data();
  const int raw = pclose(pipe.release());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream in(log, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  r.log = text.str();
  return r;
}

// Console messages as Chromium logs them: `...:CONSOLE:<line>] "<message>", source: ...`.
inline std::vector<std::string> ConsoleMessages(const std::string& log) {
  std::vector<std::string> out;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);)
    if (line.find(":CONSOLE") != std::string::npos) out.push_back(line);
  return out;
}

}  // namespace gig::testing
