// gig.run, gig.plugins, gig.describe.
#include <pybind11/stl.h>

#include <csignal>
#include <set>

#include "bindings.h"
#include "convert.h"
#include "document.h"
#include "gig/error.h"
#include "gig/runner.h"
#include "gig/stopping.h"

namespace gig::python {

namespace {

// The run as Python gets it: run.json, the notes and the registry's problems.
py::dict RunConfig(py::handle config, py::handle overrides, py::object out) {
  Document doc = LoadDocument(config, overrides);
  RunOptions options;
  if (!out.is_none()) options.output_dir = py::module_::import("os").attr("fspath")(out).cast<std::string>();
  std::vector<std::string> notes, problems;
  options.on_note = [&notes](const std::string& note) { notes.push_back(note); };
  // Ctrl-C stops the run after the step under way, as SIGINT stops gig run.
  StopFlag stop{0};
  options.stop = &stop;
  options.on_step = [&stop](const Json&) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      PyErr_Clear();
      stop = SIGINT;
    }
  };
  RunReport report;
  {
    py::gil_scoped_release release;
    try {
      std::unique_ptr<Registry> registry = DiscoveredRegistry();
      problems = registry->problems();
      report = RunDocument(*registry, doc, options);
    } catch (const Error&) {
      throw;
    } catch (const std::exception& e) {  // e.g. out of memory: still a gig.RunError
      throw Error(e.what());
    }
  }
  if (report.stopped_by != 0) {
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  py::dict r;
  r["result"] = ToPython(report.result);
  r["notes"] = notes;
  r["problems"] = problems;
  return r;
}

py::dict InfoDict(const PluginInfo& info) {
  py::dict d;
  d["name"] = info.name;
  d["kind"] = info.kind;
  d["version"] = info.version;
  d["summary"] = info.summary;
  d["library"] = info.library_path;
  if (!info.family.empty()) d["family"] = info.family;
  if (info.family_default) d["family_default"] = true;
  return d;
}

// The kinds a plugin can be: the framework's and those of the plugins found
// (a game family may add its own, e.g. the MAS game's "weight").
std::set<std::string> KindsOf(const std::vector<PluginInfo>& infos) {
  std::set<std::string> kinds = {kind::kGame,    kind::kPlayer,    kind::kFollower, kind::kSolver,
                                 kind::kConcept, kind::kEvent,     kind::kGenerator, kind::kProvider};
  for (const PluginInfo& info : infos) kinds.insert(info.kind);
  return kinds;
}

py::list Plugins(const std::string& kind) {
  std::vector<PluginInfo> infos;
  {
    py::gil_scoped_release release;
    infos = DiscoveredRegistry()->List("");
  }
  if (!kind.empty()) {
    const std::set<std::string> kinds = KindsOf(infos);
    if (!kinds.count(kind)) {
      std::string known;
      for (const std::string& k : kinds) known += (known.empty() ? "" : ", ") + k;
      throw ConfigError("kind", "no plugin kind '" + kind + "'; the kinds: " + known);
    }
    std::erase_if(infos, [&kind](const PluginInfo& info) { return info.kind != kind; });
  }
  py::list out;
  for (const PluginInfo& info : infos) out.append(InfoDict(info));
  return out;
}

py::dict ParamDict(const ParamSpec& p) {
  py::dict d;
  d["key"] = p.key;
  d["type"] = ToString(p.type);
  d["doc"] = p.doc;
  d["required"] = p.required;
  if (p.default_value) d["default"] = ToPython(ToJson(*p.default_value));
  if (p.min) d[p.min_exclusive ? "greater_than" : "min"] = *p.min;
  if (p.max) d["max"] = *p.max;
  if (!p.choices.empty()) d["choices"] = p.choices;
  if (!p.slot_kind.empty()) d["plugin_kind"] = p.slot_kind;
  if (p.element) {
    py::list keys;
    for (const ParamSpec& e : p.element->specs()) keys.append(ParamDict(e));
    d["items"] = keys;
  }
  return d;
}

py::dict Describe(const std::string& name) {
  py::gil_scoped_release release;
  std::unique_ptr<Registry> registry = DiscoveredRegistry();
  // Unknown names: the registry's message, with "did you mean".
  const PluginSpec& spec = registry->Require(name, "", "name");
  const PluginInfo* info = registry->Find(name);
  py::gil_scoped_acquire gil;
  py::dict d = InfoDict(*info);
  py::list params;
  for (const ParamSpec& p : spec.schema.specs()) params.append(ParamDict(p));
  d["parameters"] = params;
  d["unknown_keys_allowed"] = spec.schema.allows_unknown_keys();
  return d;
}

}  // namespace

void BindRun(py::module_& m) {
  m.def("run", &RunConfig, py::arg("config"), py::arg("overrides") = py::none(),
        py::arg("out") = py::none(), "Runs a config; see gig.run.");
  m.def("plugins", &Plugins, py::arg("kind") = "", "Every plugin found, as dicts.");
  m.def("describe", &Describe, py::arg("name"), "A plugin's parameters, as a dict.");
}

}  // namespace gig::python
