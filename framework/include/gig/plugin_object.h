// The common base of every object a plugin factory makes. It is defined in the
// framework library so that its type information is unique in the process and
// the registry can dynamic_cast to the interface a kind promises.
#pragma once

namespace gig {

class PluginObject {
 public:
  virtual ~PluginObject() = default;
};

}  // namespace gig
