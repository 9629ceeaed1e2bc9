#include "returned_details.h"

#include "convert.h"
#include "gig/error.h"

namespace gig::python {

Json DetailsOf(py::handle details, const std::string& who) {
  try {
    return FromPython(details, "details");
  } catch (const ConfigError& e) {
    throw Error(who + " returned details that are not JSON data: at " + e.path() + ": " + e.message());
  }
}

}  // namespace gig::python
