#include "gig/resume.h"

#include <fstream>
#include <sstream>

#include "gig/bounded_json.h"
#include "gig/result_pair.h"

namespace gig {

ResumeError::~ResumeError() = default;

RecordedRun ReadRunToResume(const std::string& dir, const std::vector<std::string>& overrides) {
  const std::string path = dir + "/run.json";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ResumeError("cannot resume: there is no run to continue (cannot read " + path + ")");
  std::ostringstream text;
  text << in.rdbuf();
  RecordedRun r;
  r.run = ParseBoundedJsonOrDiscarded(text.str());
  if (!r.run.is_object() || r.run.value("format", Json()) != "gig-run")
    throw ResumeError("cannot resume: " + path + " is not a gig run result");
  if (!IsReadableRunFormat(r.run.value("format_version", Json())))
    throw ResumeError("cannot resume: " + path + " has format_version " +
                      r.run.value("format_version", Json()).dump() + "; this gig resumes format_version " +
                      std::to_string(kOldestRunFormatVersion) + " to " +
                      std::to_string(kRunFormatVersion) + " (run its config again)");
  if (const auto problem = ResultPairProblem(path, text.str()))
    throw ResumeError("cannot resume: " + *problem);
  const Json status = r.run.value("status", Json());
  const Json summary = r.run.value("summary", Json());
  const bool unfinished =
      status == "interrupted" || status == "step-limit" ||
      (status == "solver-failures" && summary.is_object() && summary.value("converged", Json()) == false);
  if (!unfinished)
    throw ResumeError("cannot resume: " + path + " has status " + status.dump() +
                      "; only a run that was interrupted or reached its step limit goes on");
  const Json steps = r.run.value("steps", Json());
  if (!steps.is_array()) throw ResumeError("cannot resume: " + path + ": steps: expected a list");
  for (std::size_t i = 0; i < steps.size(); ++i)
    if (!steps[i].is_object() || steps[i].value("step", Json()) != i)
      throw ResumeError("cannot resume: " + path + ": steps[" + std::to_string(i) +
                        "]: expected step " + std::to_string(i));
  if (!r.run.value("config", Json()).is_object())
    throw ResumeError("cannot resume: " + path + ": config: expected the config as run");
  // JSON is YAML: the config as run reads back as the document it came from.
  r.document = LoadDocumentString(r.run["config"].dump(), path + " (config)");
  for (const auto& o : overrides) {
    const std::string key = o.substr(0, o.find('='));
    if (key != kResumableKey)
      throw ResumeError("cannot resume with --set " + o + ": a resumed run keeps its config; only " +
                        std::string(kResumableKey) + " may be given");
    ApplyOverride(r.document, o);
  }
  return r;
}

}  // namespace gig
