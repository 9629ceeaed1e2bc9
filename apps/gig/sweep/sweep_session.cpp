#include "sweep_session.h"

#include <filesystem>
#include <iostream>

#include "point_run.h"
#include "sweep_stats.h"

namespace gig::sweep {

SweepSession::SweepSession(const SweepOptions& options, std::ostream& out, const PointsCheck& check)
    : options_(options), out_(out), plan_(MakePlan(LoadSweepFile(options.sweep_file))) {
  if (options_.dir.empty()) throw OutputError("-o: expected a folder name, got an empty one");
  registry_ = std::make_unique<Registry>();
  registry_->Discover();
  maker_ = std::make_unique<PointMaker>(plan_, *registry_);
  std::vector<CheckedPoint> checked = check(plan_, *maker_, *registry_);
  for (const auto& c : checked) checked_hashes_.push_back(c.config_hash);
  // What the generated networks do to their players, said before they run
  // (sweep.json lists every one under warnings).
  std::vector<std::string> generated;
  for (const auto& c : checked) generated.insert(generated.end(), c.warnings.begin(), c.warnings.end());
  PrintWarnings(generated);
  lock_.emplace(options_.dir);
  std::vector<Json> rows;
  for (const Point& p : plan_.points) {
    rows.push_back(ReadPoint(options_.dir, p, checked_hashes_[p.index]));
    const std::string status = rows.back()["status"];
    if (status == "pending" || (options_.retry_failed && IsFailed(status))) pending_.push_back(p.index);
  }
  ledger_ = std::make_unique<SweepLedger>(plan_, options_.dir, std::move(rows), std::move(checked));
  ledger_->WriteAll();
  if (!options_.quiet)
    out_ << "sweep: " << plan_.points.size() << " points, " << plan_.points.size() - pending_.size()
         << " done before, " << pending_.size() << " to run; results in " << options_.dir << "\n";
}

SweepSession::~SweepSession() = default;

void SweepSession::PrintWarnings(const std::vector<std::string>& warnings) {
  // At most kShownWarnings lines here; sweep.json has them all.
  constexpr std::size_t kShownWarnings = 10;
  for (std::size_t i = 0; i < warnings.size() && i < kShownWarnings; ++i)
    std::cerr << "gig sweep: warning: " << warnings[i] << "\n";
  if (warnings.size() > kShownWarnings)
    std::cerr << "gig sweep: warning: and " << warnings.size() - kShownWarnings << " more (sweep.json, warnings)\n";
}

void SweepSession::Record(const Json& row) {
  ++done_;
  if (!options_.quiet) {
    out_ << "[" << done_ << "/" << pending_.size() << "] " << row.value("id", "?") << " "
         << AxesText(plan_.file, row.value("axes", Json::object())) << ": " << row.value("status", "?");
    if (row["value"].is_number()) out_ << ", value " << row["value"].get<double>();
    if (row["follower_value"].is_number()) out_ << ", follower " << row["follower_value"].get<double>();
    if (row["wall_seconds"].is_number()) out_ << " (" << row["wall_seconds"].get<double>() << " s)";
    if (row["error"].is_string() && !row["error"].get<std::string>().empty())
      out_ << "\n    " << row["error"].get<std::string>();
    out_ << "\n";
    out_.flush();
  }
  if (row.contains("index") && row["index"].is_number_unsigned()) ledger_->Record(row);
}

int SweepSession::Finish(int stopped_by) {
  const SweepLedger::Summary summary = ledger_->WriteAll();
  const auto& rows = ledger_->rows();
  const std::size_t failed = ledger_->Count(IsFailed), finished = ledger_->Count(IsFinished);
  const std::size_t with_failures = ledger_->CountStatus("solver-failures");
  const std::size_t pending = rows.size() - failed - finished;
  out_ << "\n" << SummaryTable(plan_.file, summary.stats);
  if (plan_.file.pairing.enabled()) out_ << PairedTable(plan_.file, summary.paired);
  // The generator's warnings were said before the points ran.
  PrintWarnings({summary.warnings.begin() + static_cast<std::ptrdiff_t>(summary.generator_warnings), summary.warnings.end()});
  out_ << "points: " << rows.size() << ", finished " << finished << " (" << with_failures
       << " with solver failures), failed " << failed << ", not run " << pending << "\n"
       << "results: " << options_.dir << "/sweep.csv, " << options_.dir << "/summary.csv, " << options_.dir
       << "/sweep.json\n";
  if (stopped_by != 0) {
    std::cerr << "gig sweep: stopped by signal " << stopped_by << "; the finished points are kept; run the same "
              << "gig sweep again to run the " << pending << " left\n";
    return 128 + stopped_by;
  }
  if (failed > 0) {
    std::cerr << "gig sweep: " << failed << " of " << rows.size()
              << " points failed (see sweep.csv); gig sweep --retry-failed runs them again\n";
    return kExitSomePointsFailed;
  }
  if (with_failures > 0) return 3;
  return 0;
}

int RunSerial(SweepSession& session, const StopFlag* stop) {
  int stopped_by = 0;
  for (std::size_t index : session.pending()) {
    if (stop && stop->load() != 0) {
      stopped_by = stop->load();
      break;
    }
    const Point& p = session.plan().points[index];
    Json row = RunPoint(session.registry(), session.maker(), p, session.config_hash(index), session.dir(), stop,
                        stopped_by);
    session.Record(row);
    if (stopped_by != 0) break;
  }
  return session.Finish(stopped_by);
}

}  // namespace gig::sweep
