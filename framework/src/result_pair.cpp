#include "gig/result_pair.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "gig/bounded_json.h"
#include "gig/fnv1a.h"

namespace gig {

Json StepsTableRecord(const std::string& csv) {
  return Json{{"file", kStepsTableName}, {"bytes", csv.size()}, {"fnv1a64", Fnv1a64Hex(csv)}};
}

std::optional<std::string> ResultPairProblem(const std::string& run_json_path,
                                             const std::string& run_json_text) {
  const Json doc = ParseBoundedJsonOrDiscarded(run_json_text);
  if (!doc.is_object() || doc.value("format", Json()) != "gig-run" ||
      !IsReadableRunFormat(doc.value("format_version", Json())))
    return std::nullopt;
  const std::filesystem::path csv_path =
      std::filesystem::path(run_json_path).parent_path() / kStepsTableName;
  std::error_code ec;
  if (!std::filesystem::exists(csv_path, ec)) return std::nullopt;
  const std::string pair = run_json_path + " and " + csv_path.string();
  const Json record = doc.value("steps_csv", Json());
  if (!record.is_object() || !record.value("bytes", Json()).is_number_unsigned() ||
      !record.value("fnv1a64", Json()).is_string())
    return pair + " are not one result: run.json has no steps_csv record {bytes, fnv1a64}";
  std::ifstream in(csv_path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) return pair + " are not one result: cannot read " + csv_path.string();
  const Json actual = StepsTableRecord(text.str());
  if (actual["bytes"] == record["bytes"] && actual["fnv1a64"] == record["fnv1a64"])
    return std::nullopt;
  return pair + " are not one result: steps.csv has " + actual["bytes"].dump() +
         " bytes, checksum " + actual["fnv1a64"].get<std::string>() + ", run.json was written with " +
         record["bytes"].dump() + " bytes, checksum " + record["fnv1a64"].get<std::string>() +
         " (files of two different runs; run the config again)";
}

}  // namespace gig
