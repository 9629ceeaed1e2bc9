#include "gig/memory_estimate.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <regex>
#include <stdexcept>

#include "gig/error.h"
#include "gig/file_kind.h"

namespace gig {

MemoryEstimate::~MemoryEstimate() = default;

namespace {

constexpr double kNoLimit = std::numeric_limits<double>::infinity();

std::mutex& LimitMutex() {
  static std::mutex m;
  return m;
}

std::optional<MemoryLimit>& SetLimit() {
  static std::optional<MemoryLimit> limit;
  return limit;
}

// The start of a small kernel file (/proc, /sys), "" when it cannot be
// read. With read(2) (ReadRegularFile), not a stream: a stream's set-up and
// number parsing cost more than the read, about 0.1 ms at a run's first use.
std::string ReadKernelFile(const char* path) {
  try {
    return ReadRegularFile(path, 255);
  } catch (const InputFileError&) {
    return "";
  }
}

// Its first word (what `stream >> word` reads).
std::string FirstWord(const std::string& text) {
  const auto space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  const auto begin = std::find_if_not(text.begin(), text.end(), space);
  return std::string(begin, std::find_if(begin, text.end(), space));
}

// The control group's memory limit (cgroup v2 memory.max), when it has one:
// in a container or a batch job it, not the machine, is what runs out.
std::optional<double> ControlGroupLimit() {
  const std::string text = FirstWord(ReadKernelFile("/sys/fs/cgroup/memory.max"));
  if (text.empty() || text == "max") return std::nullopt;
  char* end = nullptr;
  const double bytes = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !(bytes > 0.0) || !std::isfinite(bytes))
    return std::nullopt;
  return bytes;
}

MemoryLimit DefaultLimit() {
  if (const char* env = std::getenv("GIG_MAX_MEMORY"); env && *env) {
    try {
      return {ParseByteSize(env), "GIG_MAX_MEMORY"};
    } catch (const std::invalid_argument& e) {
      throw ConfigError("GIG_MAX_MEMORY", e.what());
    }
  }
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page = sysconf(_SC_PAGE_SIZE);
  MemoryLimit limit{kNoLimit, "no known limit"};
  if (pages > 0 && page > 0)
    limit = {static_cast<double>(pages) * static_cast<double>(page), "the machine's memory"};
  if (const auto group = ControlGroupLimit(); group && *group < limit.bytes)
    limit = {*group, "the control group's memory.max"};
  return limit;
}

}  // namespace

MemoryLimit CurrentMemoryLimit() {
  {
    std::lock_guard<std::mutex> lock(LimitMutex());
    if (SetLimit()) return *SetLimit();
  }
  return DefaultLimit();
}

void SetMemoryLimit(std::optional<MemoryLimit> limit) {
  std::lock_guard<std::mutex> lock(LimitMutex());
  SetLimit() = std::move(limit);
}

double ParseByteSize(const std::string& text) {
  const std::string expected =
      "expected a size such as 8G, 512M, 1.5T or a number of bytes (units are powers of "
      "1024), or none for no limit; got '" + text + "'";
  if (text == "none") return kNoLimit;
  // Digits, an optional fraction and a unit: no sign, exponent, hex or space.
  static const std::regex size_text("([0-9]+(\\.[0-9]+)?)([A-Za-z]*)");
  std::smatch parts;
  if (text.size() > 32 || !std::regex_match(text, parts, size_text))
    throw std::invalid_argument(expected);
  double value = 0.0;
  try {
    value = std::stod(parts[1].str());
  } catch (const std::exception&) {  // out of range
    throw std::invalid_argument(expected);
  }
  std::string unit = parts[3].str();
  std::transform(unit.begin(), unit.end(), unit.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  if (unit.size() == 3 && unit.substr(1) == "IB") unit = unit.substr(0, 1);
  if (unit.size() == 2 && unit[1] == 'B') unit = unit.substr(0, 1);
  double scale = 1.0;
  if (unit.empty() || unit == "B") scale = 1.0;
  else if (unit == "K") scale = 1024.0;
  else if (unit == "M") scale = std::pow(1024.0, 2);
  else if (unit == "G") scale = std::pow(1024.0, 3);
  else if (unit == "T") scale = std::pow(1024.0, 4);
  else throw std::invalid_argument(expected);
  const double bytes = value * scale;
  if (!std::isfinite(bytes) || bytes < 1.0) throw std::invalid_argument(expected);
  return bytes;
}

std::string FormatBytes(double bytes) {
  if (!std::isfinite(bytes)) return "unlimited";
  static const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  while (bytes >= 1024.0 && u < 6) {
    bytes /= 1024.0;
    ++u;
  }
  char out[32];
  std::snprintf(out, sizeof out, u == 0 ? "%.0f %s" : "%.1f %s", bytes, units[u]);
  return out;
}

namespace {

// The parts that count: every kept one and the largest transient one.
MemoryPlan CountedParts(const MemoryPlan& plan) {
  MemoryPlan counted;
  const MemoryItem* transient = nullptr;
  for (const MemoryItem& item : plan)
    if (!item.transient) counted.push_back(item);
    else if (!transient || item.bytes > transient->bytes) transient = &item;
  if (transient) counted.push_back(*transient);
  return counted;
}

}  // namespace

double TotalBytes(const MemoryPlan& plan) {
  double total = 0.0;
  for (const MemoryItem& item : CountedParts(plan)) total += item.bytes;
  return total;
}

double ResidentBytes() {
  // "size resident shared ..." in pages.
  const std::string statm = ReadKernelFile("/proc/self/statm");
  char* after_size = nullptr;
  char* after_resident = nullptr;
  std::strtod(statm.c_str(), &after_size);
  const double resident = std::strtod(after_size, &after_resident);
  const long page = sysconf(_SC_PAGE_SIZE);
  if (after_size == statm.c_str() || after_resident == after_size || page <= 0) return 0.0;
  return resident * static_cast<double>(page);
}

void RequireMemory(const MemoryPlan& plan, const std::string& key, int line,
                   const std::string& file) {
  const double total = TotalBytes(plan);
  const MemoryLimit limit = CurrentMemoryLimit();
  if (!(total > limit.bytes)) return;
  MemoryPlan largest = CountedParts(plan);
  std::sort(largest.begin(), largest.end(),
            [](const MemoryItem& a, const MemoryItem& b) { return a.bytes > b.bytes; });
  if (largest.size() > 3) largest.resize(3);
  std::string parts;
  for (const MemoryItem& item : largest)
    parts += (parts.empty() ? "" : "; ") + FormatBytes(item.bytes) + " " + item.what;
  throw ConfigError(key,
                    "this run would need about " + FormatBytes(total) + " of memory (" + parts +
                        "), more than the limit of " + FormatBytes(limit.bytes) + " (" +
                        limit.source +
                        "): make the model smaller, or raise the limit with "
                        "--max-memory SIZE (or GIG_MAX_MEMORY) if the estimate is too high "
                        "(docs/reliability.md, \"Memory\")",
                    line, file);
}

}  // namespace gig
