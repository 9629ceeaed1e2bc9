// A Python class named by a config, "python:<module>.<Class>": the name
// checked (dotted identifiers only: the user names code to import, as a
// plugin path names a library; no other text is ever evaluated), the module
// imported, the class checked for the methods of its role, and its declared
// parameters turned into a schema.
#pragma once

#include <memory>
#include <string>

#include "gig/mas/mas_game.h"
#include "gig/params.h"
#include "interpreter.h"

namespace gig::python {

struct PythonClass {
  std::string target;  // "mymodule.MyAttacker"
  std::shared_ptr<PyRef> cls;
  std::string version = "0.0.0";  // class attribute `version`
  std::string summary;            // the docstring's first line
  Schema schema;                  // class attribute `parameters`: {key: default}
};

// Imports `target` for a plugin of `kind` ("follower": needs best_response;
// "player": needs update). `reserved`: keys gig owns in such a section, which
// `parameters` may not declare. Throws ConfigError at `path`, `line`. Takes
// the GIL.
PythonClass ImportClass(const std::string& target, const std::string& kind,
                        const std::string& method, const Schema& reserved,
                        const std::string& path, int line);

// The kind a class is by its methods: "follower" (best_response) or
// "player" (update); a ConfigError for a class with both or neither. For a
// name given without a kind (gig.describe). Takes the GIL.
std::string KindOfClass(const std::string& target, const std::string& path, int line);

// An instance: cls(params, model), params the validated section as a dict
// and model the game's model (model_dict.h). An exception is a ConfigError
// at the section. Takes the GIL.
std::shared_ptr<PyRef> Instantiate(const PythonClass& cls, const Params& params,
                                   const mas::MasGame& game);

}  // namespace gig::python
