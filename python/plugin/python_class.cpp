#include "python_class.h"

#include <regex>

#include "gig/config.h"
#include "gig/error.h"
#include "gig/text.h"
#include "model_dict.h"

namespace gig::python {

namespace {

// module.Class, module.sub.Class: identifiers joined by dots, at least two.
bool IsDottedName(const std::string& text) {
  static const std::regex dotted("[A-Za-z_][A-Za-z0-9_]*(\\.[A-Za-z_][A-Za-z0-9_]*)+");
  return text.size() <= 200 && std::regex_match(text, dotted);
}

// One schema entry per declared parameter, typed by its default.
void AddParameter(Schema& schema, const std::string& key, const py::handle value,
                  const std::string& where, const std::string& path, int line) {
  const std::string doc = "declared by " + where;
  if (value.is_none()) {
    schema.Any(key, doc);
  } else if (py::isinstance<py::bool_>(value)) {
    schema.Bool(key, doc).Default(value.cast<bool>());
  } else if (py::isinstance<py::int_>(value)) {
    schema.Int(key, doc).Default(value.cast<long long>());
  } else if (py::isinstance<py::float_>(value)) {
    schema.Double(key, doc).Default(value.cast<double>());
  } else if (py::isinstance<py::str>(value)) {
    schema.String(key, doc).Default(value.cast<std::string>());
  } else {
    const py::object json = py::module_::import("json");
    try {
      const Json parsed = Json::parse(json.attr("dumps")(value, py::arg("allow_nan") = false).cast<std::string>());
      schema.Any(key, doc).DefaultNode(FromJson(parsed));
    } catch (const py::error_already_set& e) {
      throw ConfigError(path, where + ".parameters['" + key + "']: the default is not JSON data (" +
                                  Describe(e) + ")", line);
    }
  }
}

}  // namespace

namespace {

// The class `target` names, imported (needs the GIL).
py::object ImportTarget(const std::string& target, const std::string& path, int line) {
  const std::size_t dot = target.rfind('.');
  const std::string module_name = target.substr(0, dot), class_name = target.substr(dot + 1);
  const std::string where = "python:" + target;
  py::object cls;
  try {
    const py::object module = py::module_::import("importlib").attr("import_module")(module_name);
    if (!py::hasattr(module, class_name.c_str()))
      throw ConfigError(path, where + ": module '" + module_name + "' (" +
                                  py::str(py::getattr(module, "__file__", py::str("no file"))).cast<std::string>() +
                                  ") has no attribute '" + class_name + "'", line);
    cls = module.attr(class_name.c_str());
  } catch (const py::error_already_set& e) {
    throw ConfigError(path, where + ": cannot import module '" + module_name + "': " + Describe(e) +
                                " (it is looked up on Python's sys.path: PYTHONPATH)", line);
  }
  if (!py::isinstance<py::type>(cls))
    throw ConfigError(path, where + ": '" + class_name + "' is not a class", line);
  return cls;
}

void CheckName(const std::string& target, const std::string& path, int line) {
  if (!IsDottedName(target))
    throw ConfigError(path, "python:" + target + ": expected python:<module>.<Class>, the module "
                            "and the class as Python identifiers joined by dots", line);
}

bool HasMethod(const py::object& cls, const char* method) {
  return py::hasattr(cls, method) && PyCallable_Check(cls.attr(method).ptr());
}

}  // namespace

std::string KindOfClass(const std::string& target, const std::string& path, int line) {
  CheckName(target, path, line);
  EnsureInterpreter();
  py::gil_scoped_acquire gil;
  const py::object cls = ImportTarget(target, path, line);
  const bool follower = HasMethod(cls, "best_response"), player = HasMethod(cls, "update");
  if (follower && player)
    throw ConfigError(path, "python:" + target + " has both best_response (a follower's method) and update "
                            "(a player's): which it is depends on where a config names it", line);
  if (!follower && !player)
    throw ConfigError(path, "python:" + target + " is neither a follower (a method best_response(self, state)) "
                            "nor a player (a method update(self, state)); docs/python.md", line);
  return follower ? kind::kFollower : kind::kPlayer;
}

PythonClass ImportClass(const std::string& target, const std::string& kind,
                        const std::string& method, const Schema& reserved,
                        const std::string& path, int line) {
  CheckName(target, path, line);
  EnsureInterpreter();
  py::gil_scoped_acquire gil;
  const std::string where = "python:" + target;
  PythonClass out;
  out.target = target;
  const py::object cls = ImportTarget(target, path, line);
  if (!HasMethod(cls, method.c_str()))
    throw ConfigError(path, where + ": a Python " + kind + " needs a method " + method +
                                "(self, state) (docs/python.md)", line);
  if (py::hasattr(cls, "version")) out.version = py::str(cls.attr("version")).cast<std::string>();
  const py::object doc = cls.attr("__doc__");
  out.summary = doc.is_none() ? "the Python class " + target : py::str(doc).cast<std::string>();
  out.summary = out.summary.substr(0, out.summary.find('\n'));
  if (py::hasattr(cls, "parameters")) {
    const py::object params = cls.attr("parameters");
    if (!py::isinstance<py::dict>(params))
      throw ConfigError(path, where + ".parameters: expected a dict {key: default}", line);
    for (auto item : py::reinterpret_borrow<py::dict>(params)) {
      const std::string key = py::str(item.first).cast<std::string>();
      if (!py::isinstance<py::str>(item.first) || !IsName(key))
        throw ConfigError(path, where + ".parameters: keys must be names, got " +
                                    py::repr(item.first).cast<std::string>(), line);
      if (reserved.Find(key) || key == "plugin" || key == "name" || key == "period" || key == "anticipates")
        throw ConfigError(path, where + ".parameters: '" + key + "' is a key gig owns in a " + kind +
                                    " section; choose another name", line);
      AddParameter(out.schema, key, item.second, where, path, line);
    }
  }
  out.cls = std::make_shared<PyRef>(cls);
  return out;
}

std::shared_ptr<PyRef> Instantiate(const PythonClass& cls, const Params& params,
                                   const mas::MasGame& game) {
  py::gil_scoped_acquire gil;
  try {
    const py::object json = py::module_::import("json");
    const py::object section = json.attr("loads")(ToJson(params.node()).dump());
    return std::make_shared<PyRef>(cls.cls->get()(section, ModelDict(game.model())));
  } catch (const py::error_already_set& e) {
    throw ConfigError(params.path(), "python:" + cls.target + "(params, model) raised " + Describe(e),
                      LineOf(params.node()), params.source().file);
  }
}

}  // namespace gig::python
