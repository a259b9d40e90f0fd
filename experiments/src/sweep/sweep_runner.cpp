#include "sweep/sweep_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

#include "plot/atomic_file.hpp"
#include "qshape/solver/dense_kernels.hpp"
#include "sweep/progress_bar.hpp"
#include "sweep/sweep_output.hpp"

namespace qshape::experiments {
namespace {

void prepare_directory(const std::filesystem::path& out, const SweepManifest& manifest,
                       bool resume) {
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw std::invalid_argument("--out " + out.string() + ": cannot create: " + ec.message());
  if (std::filesystem::exists(out / "sweep.json")) {
    const SweepManifest existing = read_manifest(out);
    if (!resume)
      throw std::invalid_argument("--out " + out.string() +
                                  ": already holds a sweep; pass --resume to continue it or "
                                  "choose another directory");
    if (existing.content_hash != manifest.content_hash ||
        existing.shard.to_string() != manifest.shard.to_string())
      throw std::invalid_argument("--out " + out.string() + ": holds another sweep (hash " +
                                  existing.content_hash + ", shard " + existing.shard.to_string() +
                                  "); cannot resume it with this one");
  }
  try {
    write_file_atomically(out / "sweep.json", manifest.to_json().dump(2) + "\n");
  } catch (const std::exception& e) {
    throw std::invalid_argument("--out " + out.string() + ": not writable: " + e.what());
  }
}

SweepRow make_row(const SweepPoint& point, PointOutcome outcome) {
  SweepRow row;
  row.index = point.index;
  row.hash = point.hash;
  row.status = std::move(outcome.status);
  row.message = std::move(outcome.message);
  row.axes = point.axis_values;
  row.metrics = std::move(outcome.metrics);
  return row;
}

PointOutcome evaluate_guarded(const PointEvaluator& evaluator, const SweepPoint& point,
                              const std::vector<std::string>& metrics,
                              PointEvaluator::WorkerState* state) {
  try {
    return evaluator.evaluate_with(point.parameters, metrics, state);
  } catch (const std::invalid_argument& e) {
    return {"invalid", e.what(), nlohmann::json::object()};
  } catch (const std::exception& e) {
    return {"error", e.what(), nlohmann::json::object()};
  }
}

}  // namespace

SweepRunSummary run_sweep(const SweepSpec& spec, const PointEvaluator& evaluator,
                          const std::filesystem::path& out, const SweepRunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<SweepPoint> all_points = expand_points(spec);
  SweepManifest manifest =
      make_manifest(spec, static_cast<long long>(all_points.size()), options.shard);
  if (const std::string inputs = evaluator.fingerprint(); !inputs.empty())
    manifest.content_hash = fnv1a_hex(manifest.content_hash + "|" + inputs);
  prepare_directory(out, manifest, options.resume);

  std::vector<SweepPoint> shard_points;
  for (const auto& p : all_points)
    if (belongs_to(p, options.shard)) shard_points.push_back(p);

  SweepRunSummary summary;
  summary.shard_points = static_cast<long long>(shard_points.size());
  std::vector<SweepRow> rows;
  std::vector<const SweepPoint*> todo;
  const auto finished =
      options.resume ? read_finished_rows(out) : std::map<std::string, SweepRow>{};
  for (const auto& p : shard_points) {
    if (auto it = finished.find(p.hash); it != finished.end()) {
      SweepRow row = it->second;
      row.index = p.index;
      rows.push_back(std::move(row));
    } else {
      todo.push_back(&p);
    }
  }
  summary.resumed = static_cast<long long>(rows.size());

  std::ofstream log(out / "progress.jsonl", options.resume ? std::ios::app : std::ios::trunc);
  if (!log) throw std::invalid_argument("--out " + out.string() + ": cannot write progress.jsonl");
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::ostream* progress_stream = options.progress;
  std::optional<ProgressBar> bar;
  if (progress_stream != nullptr)
    bar.emplace(*progress_stream, static_cast<long long>(todo.size()), "sweep " + spec.name,
                options.interactive_progress);

  const auto worker = [&]() {
    // Consecutive points of one worker often share a problem shape (only a level changes).
    const std::unique_ptr<PointEvaluator::WorkerState> state = evaluator.make_worker_state();
    while (!stop.load()) {
      const std::size_t i = next.fetch_add(1);
      if (i >= todo.size()) return;
      SweepRow row =
          make_row(*todo[i], evaluate_guarded(evaluator, *todo[i], spec.metrics, state.get()));
      long long logged = 0;
      {
        std::lock_guard lock(mutex);
        // One flushed line per point: a kill loses at most the point being written.
        log << row.to_json().dump() << '\n' << std::flush;
        if (row.status != "ok" && options.fail_fast) stop.store(true);
        rows.push_back(std::move(row));
        logged = ++summary.evaluated;
      }
      if (bar) bar->advance();
      if (options.on_point_logged) options.on_point_logged(logged);
    }
  };
  int jobs =
      options.jobs > 0 ? options.jobs : static_cast<int>(std::thread::hardware_concurrency());
  jobs = std::max(1, std::min<int>(jobs, static_cast<int>(std::max<std::size_t>(todo.size(), 1))));
  if (const solver::BlasInfo blas = solver::blas_info(); jobs > 1 && !blas.concurrent_calls_safe) {
    // Wrong products, not just slow ones: refuse to race rather than write wrong rows.
    (progress_stream != nullptr ? *progress_stream : std::cerr)
        << "qshape sweep: warning: " << blas.name
        << " is not safe for concurrent calls; running 1 job instead of " << jobs
        << " (install libopenblas0-pthread for parallel points)\n";
    jobs = 1;
  }
  {
    std::vector<std::jthread> pool;
    for (int t = 0; t < jobs; ++t) pool.emplace_back(worker);
  }
  if (bar) bar->finish();
  log.close();
  // Failed rows of earlier runs count too: not_ok describes the sweep's result.
  summary.not_ok =
      std::count_if(rows.begin(), rows.end(), [](const SweepRow& r) { return r.status != "ok"; });
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (stop.load() && static_cast<long long>(rows.size()) < summary.shard_points) {
    summary.completion = SweepCompletion::stopped_early;
    return summary;
  }
  write_result_files(out, manifest, std::move(rows));
  std::filesystem::remove(out / "progress.jsonl");
  return summary;
}

}  // namespace qshape::experiments
