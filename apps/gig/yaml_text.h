// A JSON document as YAML text for people: block maps, lists of scalars on
// one line ([3, 1]), lists of such lists as wrapped flow lists, strings
// quoted only when they would read back as something else. The same
// document always gives the same bytes, and the text reads back (gig's YAML
// reading, ToJson) as the document.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace gig::app {

std::string ToYamlText(const nlohmann::ordered_json& document);

// One value as flow YAML on one line (`[20, 20, 20]`, `disk:2.5`, `"1"`).
std::string ToYamlFlow(const nlohmann::ordered_json& value);

}  // namespace gig::app
