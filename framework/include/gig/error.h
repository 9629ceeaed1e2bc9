// The one error hierarchy of gig. Every error a user can cause carries enough
// context to be fixed without a debugger: a config error names the key path in
// the document and its line, a plugin error the library file.
#pragma once

#include <stdexcept>
#include <string>

#include "gig/plugin_object.h"

namespace gig {

class GIG_API Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  ~Error() override;
};

// Bad input in a configuration document. what() reads
// "<file>:<line>: <path>: <message>" (file and line omitted when unknown).
class GIG_API ConfigError : public Error {
 public:
  ConfigError(std::string path, std::string message, int line = -1,
              std::string file = "");
  ~ConfigError() override;
  const std::string& path() const { return path_; }
  const std::string& message() const { return message_; }
  int line() const { return line_; }  // 1-based; -1 when unknown
  const std::string& file() const { return file_; }

 private:
  static std::string Format(const std::string& path, const std::string& message,
                            int line, const std::string& file);
  std::string path_;
  std::string message_;
  int line_;
  std::string file_;
};

// A plugin could not be found, loaded, or did not honour its manifest.
class GIG_API PluginError : public Error {
 public:
  using Error::Error;
  ~PluginError() override;
};

// A solver failed in a way that is not a recordable status (bad program).
class GIG_API SolverError : public Error {
 public:
  using Error::Error;
  ~SolverError() override;
};

}  // namespace gig
