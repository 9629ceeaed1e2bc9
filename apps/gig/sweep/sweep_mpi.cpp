#include "sweep_mpi.h"

#include <boost/mpi/communicator.hpp>
#include <boost/mpi/environment.hpp>
#include <boost/serialization/string.hpp>
#include <chrono>
#include <cstdlib>
#include <deque>
#include <future>
#include <iostream>
#include <thread>

#include "gig/error.h"
#include "gig/output_folder.h"
#include "point_run.h"
#include "sweep_check_share.h"

namespace gig::sweep {

namespace mpi = boost::mpi;

namespace {

// Messages: each worker sends its share of the check of every point (once,
// always, even when it could not read the sweep); rank 0 says go (0) or the
// exit status; a worker says it is ready, with the row of the point it ran
// ("" at first); rank 0 answers with the next point ("index config_hash") or
// "" (no more work: stop).
enum Tag : int { kGo = 1, kReady = 2, kAssign = 3, kChecked = 4 };

// Waits for a message without spinning: OpenMPI's blocking receive polls a
// core at 100 %, which on a machine with as many ranks as cores takes the
// core a point should run on.
mpi::status Await(const mpi::communicator& world, int source, int tag) {
  for (;;) {
    if (auto st = world.iprobe(source, tag)) return *st;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
}

int SetupFailure(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const ConfigError& e) {
    std::cerr << "gig sweep: error: " << e.what() << "\n";
    return 2;
  } catch (const OutputError& e) {
    std::cerr << "gig sweep: error: " << e.what() << "\n";
    return 2;
  } catch (const PluginError& e) {
    std::cerr << "gig sweep: plugin error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "gig sweep: error: " << e.what() << "\n";
    return 1;
  }
}

int Coordinate(const mpi::communicator& world, const SweepOptions& options, std::ostream& out) {
  // Rank 0 checks its share while the workers check theirs, then merges.
  int shares_received = 0;
  const PointsCheck shared_check = [&](const SweepPlan& plan, const PointMaker& maker, const Registry& registry) {
    std::vector<CheckShare> shares{CheckShareOf(plan, maker, registry, 0, world.size())};
    for (int r = 1; r < world.size(); ++r) {
      std::string text;
      world.recv(Await(world, mpi::any_source, kChecked).source(), kChecked, text);
      ++shares_received;
      shares.push_back(ShareFromText(text));
    }
    return MergeShares(std::move(shares), plan.points.size());
  };
  std::unique_ptr<SweepSession> session;
  int status = 0;
  try {
    session = std::make_unique<SweepSession>(options, out, shared_check);
  } catch (...) {
    status = SetupFailure(std::current_exception());
  }
  // Every worker sends its share once; take it even when the set-up failed
  // before the check, so that no worker blocks on its send.
  for (; shares_received < world.size() - 1; ++shares_received) {
    std::string text;
    world.recv(Await(world, mpi::any_source, kChecked).source(), kChecked, text);
  }
  for (int r = 1; r < world.size(); ++r) world.send(r, kGo, status);
  if (status != 0) return status;
  if (!options.quiet)
    out << "sweep: " << world.size() << " ranks (rank 0 hands out the points and runs some too)\n";

  std::deque<std::size_t> queue(session->pending().begin(), session->pending().end());
  int workers = world.size() - 1;  // remote ranks not yet told to stop
  int stopped_by = 0;
  std::future<std::pair<Json, int>> local;  // the point rank 0 runs itself
  auto stopping = [&] {
    if (stopped_by == 0 && options.stop) stopped_by = options.stop->load();
    return stopped_by != 0;
  };
  while (workers > 0 || local.valid() || (!queue.empty() && !stopping())) {
    bool busy = false;
    if (auto st = world.iprobe(mpi::any_source, kReady)) {
      std::string row;
      world.recv(st->source(), kReady, row);
      if (!row.empty()) {
        const Json parsed = Json::parse(row);
        if (parsed.value("status", "") == "interrupted") stopped_by = stopped_by ? stopped_by : 2;
        session->Record(parsed);
      }
      std::string next;
      if (!stopping() && !queue.empty()) {
        const std::size_t index = queue.front();
        queue.pop_front();
        next = std::to_string(index) + " " + session->config_hash(index);
      } else {
        --workers;
      }
      world.send(st->source(), kAssign, next);
      busy = true;
    }
    if (local.valid() && local.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
      auto [row, signal] = local.get();
      if (signal) stopped_by = signal;
      session->Record(row);
      busy = true;
    }
    if (!local.valid() && !queue.empty() && !stopping()) {
      const std::size_t index = queue.front();
      queue.pop_front();
      local = std::async(std::launch::async, [&session, &options, index] {
        int signal = 0;
        Json row = RunPoint(session->registry(), session->maker(), session->plan().points[index],
                            session->config_hash(index), session->dir(), options.stop, signal);
        return std::make_pair(std::move(row), signal);
      });
      busy = true;
    }
    if (!busy) std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  if (stopped_by == 0 && options.stop) stopped_by = options.stop->load();
  return session->Finish(stopped_by);
}

int Work(const mpi::communicator& world, const SweepOptions& options) {
  // Made while rank 0 reads the sweep: the same plan from the same file, and
  // this rank's share of the check of every point.
  std::optional<SweepPlan> plan;
  std::unique_ptr<Registry> registry;
  std::unique_ptr<PointMaker> maker;
  std::string setup_error;
  try {
    plan.emplace(MakePlan(LoadSweepFile(options.sweep_file)));
    registry = std::make_unique<Registry>();
    registry->Discover();
    maker = std::make_unique<PointMaker>(*plan, *registry);
  } catch (const std::exception& e) {
    setup_error = std::string("rank ") + std::to_string(world.rank()) + " could not read the sweep: " + e.what();
  }
  world.send(0, kChecked, ShareText(setup_error.empty() ? CheckShareOf(*plan, *maker, *registry, world.rank(), world.size())
                                                        : FailedShare(world.rank(), setup_error)));
  int status = 0;
  world.recv(Await(world, 0, kGo).source(), kGo, status);
  if (status != 0) return status;
  std::string row;
  for (;;) {
    world.send(0, kReady, row);
    std::string assignment;
    world.recv(0, Await(world, 0, kAssign).tag(), assignment);
    if (assignment.empty()) return 0;
    const auto space = assignment.find(' ');
    const std::size_t index = std::stoul(assignment.substr(0, space));
    const std::string hash = assignment.substr(space + 1);
    // Past the go, this rank read the sweep (a rank that could not failed
    // the shared check, and the go was an error status).
    if (index >= plan->points.size())
      throw Error("gig sweep: rank 0 assigned point " + std::to_string(index) + " of " +
                  std::to_string(plan->points.size()));
    int signal = 0;
    row = RunPoint(*registry, *maker, plan->points[index], hash, options.dir, options.stop, signal).dump();
  }
}

}  // namespace

int RunSweepMpi(const SweepOptions& options, std::ostream& out) {
  // Each rank runs one point at a time and waits without spinning (Await),
  // but OpenMPI's own progress loops should yield on a shared machine too.
  ::setenv("OMPI_MCA_mpi_yield_when_idle", "1", 0);
  PreferSharedMemoryOnOneNode();
  // Only the main thread calls MPI; rank 0's own points run on another thread.
  mpi::environment env(mpi::threading::funneled);
  mpi::communicator world;
  if (env.thread_level() < mpi::threading::funneled) {
    std::cerr << "gig sweep: error: this MPI does not allow threads (MPI_THREAD_FUNNELED)\n";
    world.abort(1);
  }
  return world.rank() == 0 ? Coordinate(world, options, out) : Work(world, options);
}

}  // namespace gig::sweep
