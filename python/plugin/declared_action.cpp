#include "declared_action.h"

#include <algorithm>

#include "gig/error.h"
#include "gig/mas/attack.h"

namespace gig::python {

ActionDeclaration DeclaredAction(const PythonClass& cls, const std::string& path, int line) {
  py::gil_scoped_acquire gil;
  const py::object c = cls.cls->get();
  const std::string where = "python:" + cls.target;
  ActionDeclaration d = mas::AttackDeclaration(true, false);
  if (py::hasattr(c, "action_items")) {
    const py::object items = c.attr("action_items");
    const std::string expected = where + ".action_items: expected a list of \"links\" and/or \"robots\"";
    if (py::isinstance<py::str>(items) || !py::isinstance<py::iterable>(items))
      throw ConfigError(path, expected + ", got " + py::repr(items).cast<std::string>(), line);
    d.items.clear();
    for (auto item : items) {
      const std::string text = py::isinstance<py::str>(item) ? item.cast<std::string>() : "";
      if (text != mas::kLinksItem && text != mas::kRobotsItem)
        throw ConfigError(path, expected + ", got " + py::repr(item).cast<std::string>() + " in it", line);
      if (std::find(d.items.begin(), d.items.end(), text) != d.items.end())
        throw ConfigError(path, where + ".action_items: \"" + text + "\" is listed twice", line);
      d.items.push_back(text);
    }
    if (d.items.empty()) throw ConfigError(path, expected + ", got an empty list", line);
  }
  if (py::hasattr(c, "value_rule")) {
    const py::object rule = c.attr("value_rule");
    if (rule.is_none()) {
      d.value_rule.clear();
    } else if (py::isinstance<py::str>(rule) && rule.cast<std::string>() == mas::kRemainingNetworkRule) {
      d.value_rule = mas::kRemainingNetworkRule;
    } else {
      throw ConfigError(path, where + ".value_rule: expected \"remaining-network\" (gig computes λ₂ of "
                              "the network that remains) or None (its own value, returned by "
                              "best_response as \"value\"), got " + py::repr(rule).cast<std::string>(),
                        line);
    }
  }
  return d;
}

bool IsLinkDefault(const ActionDeclaration& declaration) {
  return declaration.items == std::vector<std::string>{mas::kLinksItem} &&
         declaration.value_rule == mas::kRemainingNetworkRule;
}

}  // namespace gig::python
