#include "config_argument.h"

#include "commands.h"

namespace gig::app {

Document LoadConfigArgument(const boost::program_options::variables_map& vm,
                            const std::vector<std::string>& unsets,
                            const std::vector<std::string>& overrides) {
  Document doc = vm.count("config") ? LoadDocumentFile(vm["config"].as<std::string>())
                                    : LoadDocumentString(kEmbeddedCase1, "<embedded case1>");
  for (const auto& u : unsets) RemoveKey(doc, u);
  for (const auto& o : overrides) ApplyOverride(doc, o);
  return doc;
}

}  // namespace gig::app
