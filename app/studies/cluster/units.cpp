#include "app/studies/cluster/units.h"

#include "sim/clock.h"

#include "app/studies/cluster/protocol.h"
#include "app/studies/cluster/world.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <thread>

#ifdef FLUIDBED_MPI
#include <mpi.h>
#endif

namespace app::cluster {
namespace {

using sim::Clock;

struct Outcome {
  bool ok = false;
  int rank = 0;
  double wall = 0;
  Bytes bytes;        // the result (ok)
  std::string error;  // what went wrong (failed)
};

// Runs unit k here: its result or its error, and how long it took.
Outcome run_here(const std::function<Bytes(std::size_t)>& run, std::size_t k) {
  Outcome o;
  o.rank = rank();
  const auto t0 = Clock::now();
  try {
    o.bytes = run(k);
    o.ok = true;
  } catch (const std::exception& e) {
    o.error = e.what();
  } catch (...) {
    o.error = "unknown exception";
  }
  o.wall = std::chrono::duration<double>(Clock::now() - t0).count();
  return o;
}

// The units longest first; equal costs keep their order.
std::vector<std::size_t> longest_first(const UnitPlan& plan) {
  std::vector<std::size_t> order(plan.count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (plan.cost)
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return plan.cost(a) > plan.cost(b); });
  return order;
}

std::string label_of(const UnitPlan& plan, std::size_t k) {
  return plan.label ? plan.label(k) : "unit " + std::to_string(k);
}

// Rank 0 throws this once every unit has ended.
std::runtime_error failures(const UnitPlan& plan, const std::vector<Outcome>& out) {
  std::string text;
  int failed = 0;
  for (std::size_t k = 0; k < out.size(); ++k)
    if (!out[k].ok) {
      ++failed;
      text += "\n  " + label_of(plan, k) + " (rank " + std::to_string(out[k].rank) +
              "): " + out[k].error;
    }
  return std::runtime_error(std::to_string(failed) + " of " + std::to_string(out.size()) +
                            " units failed (the others finished):" + text);
}

#ifdef FLUIDBED_MPI

template <class T>
void put(Bytes& b, const T& v) {
  const std::size_t at = b.size();
  b.resize(at + sizeof(T));
  std::memcpy(b.data() + at, &v, sizeof(T));
}

template <class T>
T take(const Bytes& b, std::size_t& at) {
  if (at + sizeof(T) > b.size()) throw std::runtime_error("MPI message shorter than its header");
  T v;
  std::memcpy(&v, b.data() + at, sizeof(T));
  at += sizeof(T);
  return v;
}

void send_bytes(int to, int tag, const Bytes& b) {
  if (b.size() > static_cast<std::size_t>(INT32_MAX))
    throw std::runtime_error("a unit's result exceeds 2 GB, more than one MPI message carries");
  MPI_Send(b.data(), static_cast<int>(b.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD);
}

// Waits for a message without spinning: MPI_Recv busy-polls in Open MPI, and a rank that waits
// (its units done, the others' still running) would take a core from a rank that works.
MPI_Status wait_for(int from, int tag) {
  MPI_Status status;
  for (int waiting = 0;;) {
    MPI_Iprobe(from, tag, MPI_COMM_WORLD, &waiting, &status);
    if (waiting) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

Bytes receive_bytes(int from, int tag, int* source = nullptr) {
  MPI_Status status = wait_for(from, tag);
  int n = 0;
  MPI_Get_count(&status, MPI_BYTE, &n);
  Bytes b(static_cast<std::size_t>(n));
  MPI_Recv(b.data(), n, MPI_BYTE, status.MPI_SOURCE, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  if (source) *source = status.MPI_SOURCE;
  return b;
}

std::int64_t receive_code() {
  std::int64_t code = 0;
  wait_for(0, detail::kTagWork);
  MPI_Recv(&code, 1, MPI_INT64_T, 0, detail::kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  if (code == detail::kDone) {  // rank 0 has ended the command: nothing here goes on
    MPI_Finalize();
    std::exit(0);
  }
  return code;
}

Bytes result_message(std::int64_t k, const Outcome& o) {
  Bytes m;
  put(m, k);
  put(m, static_cast<std::int64_t>(o.ok ? 1 : 0));
  put(m, o.wall);
  if (o.ok)
    m.insert(m.end(), o.bytes.begin(), o.bytes.end());
  else
    m.insert(m.end(), o.error.begin(), o.error.end());
  return m;
}

Bytes results_message(const std::vector<Outcome>& out, bool all_ok) {
  Bytes m;
  put(m, static_cast<std::uint8_t>(all_ok ? 1 : 0));
  for (const Outcome& o : out) {
    put(m, static_cast<std::uint64_t>(o.bytes.size()));
    m.insert(m.end(), o.bytes.begin(), o.bytes.end());
  }
  return m;
}

int phases_started = 0;  // rank 0: calls of run_encoded so far

std::vector<Bytes> run_as_rank0(const UnitPlan& plan, const std::function<Bytes(std::size_t)>& run,
                                const OnResult& on_result) {
  if (phases_started++ > 0)
    for (int r = 1; r < size(); ++r) detail::send_code(r, detail::kContinue);
  const std::vector<std::size_t> order = longest_first(plan);
  std::vector<Outcome> out(plan.count);
  std::mutex queue;
  std::size_t next = 0, finished = 0;
  const auto take_next = [&]() -> std::int64_t {
    std::lock_guard<std::mutex> lock(queue);
    return next < order.size() ? static_cast<std::int64_t>(order[next++]) : detail::kEndOfPhase;
  };
  std::string kept_error;                   // the first on_result that threw
  const auto report = [&](std::size_t k) {  // under `queue`
    ++finished;
    if (on_result && out[k].ok) try {
        on_result(k, out[k].bytes);
      } catch (const std::exception& e) {
        if (kept_error.empty()) kept_error = e.what();
      }
    if (plan.progress)
      std::fprintf(stderr, "  [%zu/%zu] %s: rank %d, %.1f s%s%s\n", finished, plan.count,
                   label_of(plan, k).c_str(), out[k].rank, out[k].wall,
                   out[k].ok ? "" : ", failed: ", out[k].error.c_str());
  };
  // Rank 0's own share runs beside the dispatcher (only this thread calls MPI).
  std::thread here([&] {
    for (std::int64_t k = take_next(); k >= 0; k = take_next()) {
      Outcome o = run_here(run, static_cast<std::size_t>(k));
      std::lock_guard<std::mutex> lock(queue);
      out[static_cast<std::size_t>(k)] = std::move(o);
      report(static_cast<std::size_t>(k));
    }
  });
  int released = 0;  // ranks told kEndOfPhase
  while (released < size() - 1) {
    int waiting = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, detail::kTagResult, MPI_COMM_WORLD, &waiting, &status);
    if (!waiting) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      continue;
    }
    int from = 0;
    const Bytes m = receive_bytes(status.MPI_SOURCE, detail::kTagResult, &from);
    std::size_t at = 0;
    const auto k = take<std::int64_t>(m, at);
    if (k >= 0) {
      Outcome o;
      o.rank = from;
      o.ok = take<std::int64_t>(m, at) == 1;
      o.wall = take<double>(m, at);
      if (o.ok)
        o.bytes.assign(m.begin() + static_cast<std::ptrdiff_t>(at), m.end());
      else
        o.error.assign(m.begin() + static_cast<std::ptrdiff_t>(at), m.end());
      std::lock_guard<std::mutex> lock(queue);
      out[static_cast<std::size_t>(k)] = std::move(o);
      report(static_cast<std::size_t>(k));
    }
    const std::int64_t give = take_next();
    detail::send_code(from, give);
    if (give == detail::kEndOfPhase) ++released;
  }
  here.join();
  const bool all_ok = std::all_of(out.begin(), out.end(), [](const Outcome& o) { return o.ok; });
  const Bytes all = results_message(out, all_ok);
  for (int r = 1; r < size(); ++r) send_bytes(r, detail::kTagResults, all);
  if (!all_ok) throw failures(plan, out);
  if (!kept_error.empty()) std::fprintf(stderr, "%s\n", kept_error.c_str());
  std::vector<Bytes> results;
  for (Outcome& o : out) results.push_back(std::move(o.bytes));
  return results;
}

std::vector<Bytes> run_as_worker(const UnitPlan& plan,
                                 const std::function<Bytes(std::size_t)>& run) {
  Outcome none;
  none.ok = true;
  send_bytes(0, detail::kTagResult, result_message(-1, none));  // ready
  for (std::int64_t k = receive_code(); k >= 0; k = receive_code())
    send_bytes(0, detail::kTagResult,
               result_message(k, run_here(run, static_cast<std::size_t>(k))));
  const Bytes all = receive_bytes(0, detail::kTagResults);
  std::size_t at = 0;
  const bool all_ok = take<std::uint8_t>(all, at) == 1;
  std::vector<Bytes> results(plan.count);
  for (Bytes& r : results) {
    const auto n = static_cast<std::size_t>(take<std::uint64_t>(all, at));
    if (at + n > all.size()) throw std::runtime_error("MPI results message cut short");
    r.assign(all.begin() + static_cast<std::ptrdiff_t>(at),
             all.begin() + static_cast<std::ptrdiff_t>(at + n));
    at += n;
  }
  // Rank 0 either reaches its next call (go on with it) or ends the command (leave, in
  // receive_code); after a failed unit it throws, so only the latter comes.
  while (true) {
    const std::int64_t code = receive_code();
    if (code == detail::kContinue && all_ok) return results;
  }
}

#endif

}  // namespace

#ifdef FLUIDBED_MPI
namespace detail {
void send_code(int rank, std::int64_t code) {
  MPI_Send(&code, 1, MPI_INT64_T, rank, kTagWork, MPI_COMM_WORLD);
}
}  // namespace detail
#endif

std::vector<Bytes> run_encoded(const UnitPlan& plan, const std::function<Bytes(std::size_t)>& run,
                               const OnResult& on_result) {
#ifdef FLUIDBED_MPI
  if (active()) return rank() == 0 ? run_as_rank0(plan, run, on_result) : run_as_worker(plan, run);
#endif
  // A world of one: in order, here.
  std::vector<Outcome> out(plan.count);
  for (std::size_t k : longest_first(plan)) {
    out[k] = run_here(run, k);
    if (on_result && out[k].ok) on_result(k, out[k].bytes);
  }
  if (!std::all_of(out.begin(), out.end(), [](const Outcome& o) { return o.ok; }))
    throw failures(plan, out);
  std::vector<Bytes> results;
  for (Outcome& o : out) results.push_back(std::move(o.bytes));
  return results;
}

}  // namespace app::cluster
