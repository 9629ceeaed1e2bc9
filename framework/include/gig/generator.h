// Instances made by a seeded rule: plugins of kind "generator". A generator
// writes a complete config document, the tree a YAML config file would give,
// so that `gig generate` can save it and `gig sweep` can run it as a point.
//   gig generate mas --layers 3 --robots 20,20,20 --links disk:2.5 --seed 7
// Its parameters are its plugin parameters (validated against its schema);
// the seed is not one of them, so that a sweep can make it an axis.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gig/interface_version.h"
#include "gig/params.h"
#include "gig/plugin_object.h"

namespace gig {

using Json = nlohmann::ordered_json;

class GIG_API Generator : public PluginObject {
 public:
  static constexpr const char* kKind = "generator";
  static constexpr int kInterfaceVersion = interface_version::kGenerator;

  ~Generator() override;
  // A complete config document for `seed`. The same parameters and seed give
  // the same document, on every machine (no std:: distributions, whose
  // output the standard leaves to the library). Throws ConfigError, naming
  // the parameter, when no instance can be made (robots that cannot fit).
  virtual Json Generate(std::uint64_t seed) const = 0;
};

// An optional capability of a generator (queried with dynamic_cast): what it
// had to do to make the instance (links added to connect a network, ...),
// which `gig generate` writes as comments at the head of the file.
class GIG_API GenerationNotes {
 public:
  virtual ~GenerationNotes();
  // The document Generate(seed) gives; its notes are appended to `notes`.
  virtual Json GenerateWithNotes(std::uint64_t seed, std::vector<std::string>& notes) const = 0;
};

}  // namespace gig
