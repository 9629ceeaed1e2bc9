// The common base of every object a plugin factory makes. It is defined in the
// framework library so that its type information is unique in the process and
// the registry can dynamic_cast to the interface a kind promises.
#pragma once

// Exported from whichever library defines the class, so that plugins built
// with hidden visibility still share one type_info per interface (each
// interface has an out-of-line destructor as its key function).
#define GIG_API __attribute__((visibility("default")))

namespace gig {

class GIG_API PluginObject {
 public:
  virtual ~PluginObject();
};

}  // namespace gig
