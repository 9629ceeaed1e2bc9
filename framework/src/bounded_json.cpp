#include "gig/bounded_json.h"

namespace gig {

Json ParseBoundedJson(const std::string& text, int max_depth) {
  return Json::parse(text, [max_depth](int depth, Json::parse_event_t, Json&) {
    if (depth > max_depth) throw JsonTooDeep{};
    return true;
  });
}

Json ParseBoundedJsonOrDiscarded(const std::string& text, int max_depth) {
  try {
    return ParseBoundedJson(text, max_depth);
  } catch (const JsonTooDeep&) {
  } catch (const Json::exception&) {
  }
  return Json(Json::value_t::discarded);
}

}  // namespace gig
