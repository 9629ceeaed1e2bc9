#include "gig/error.h"

namespace gig {

ConfigError::ConfigError(std::string path, std::string message, int line,
                         std::string file)
    : Error(Format(path, message, line, file)),
      path_(std::move(path)),
      message_(std::move(message)),
      line_(line),
      file_(std::move(file)) {}

std::string ConfigError::Format(const std::string& path,
                                const std::string& message, int line,
                                const std::string& file) {
  std::string out;
  if (!file.empty()) out += file + ":";
  if (line > 0) out += (file.empty() ? "line " : "") + std::to_string(line) + ":";
  if (!out.empty()) out += " ";
  if (!path.empty()) out += path + ": ";
  return out + message;
}

}  // namespace gig
