#include "calib/campaign.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "calib/campaign_progress.hpp"
#include "calib/run_summary.hpp"
#include "common/errors.hpp"

namespace tsesim::calib {
namespace {

struct Request {
  std::size_t task;
  double fz;
  bool mixing;
};

std::string describe(const ElementTask& t, const Request& q) {
  return fmt::format("{}{} f_z = {:g} m/s2", t.name, q.mixing ? " mixing run," : "", q.fz);
}

void log_point(const ElementTask& t, const Request& q, const PointResult& r) {
  if (r.failure != Failure::none) {
    spdlog::error("{}: {}", describe(t, q), r.message);
    return;
  }
  if (r.summary.is_null()) return;  // a mixing run that is neither cached nor asked for
  const auto p = read_run_point(r.summary, r.file);
  spdlog::info("{}: V* = {:.5g} ± {:.2g}, dp* = {:.5g}, P* = {:.5g} ± {:.2g}  ({:.2f} rev, {:.0f} s{}){}", describe(t, q),
               p.v_star, p.v_star_stderr, p.dp_star, p.p_star, p.p_star_stderr, p.revolutions, p.wall_time_s,
               p.converged ? "" : ", NOT converged", r.cached ? "  [cached]" : "");
}

// One point on this rank: from the cache, or run and cached (`announce` is called just before a run). Any failure
// is recorded, never thrown, so that an MPI rank whose run fails still takes part in the exchange.
PointResult do_point(const ElementTask& t, const Request& q, const RunCache& cache, const PointRunner& runner,
                     std::optional<double> follows, const std::function<void()>& announce) {
  PointResult r;
  r.fz = q.fz;
  r.mixing = q.mixing;
  const bool lookup_only = q.mixing && !t.run_mixing;
  try {
    try {
      r.inputs = runner.inputs(q.task, q.fz, q.mixing);
    } catch (const std::exception& e) {
      if (!lookup_only) throw;
      // A mixing run that cannot even be set up has no cache entry either; it was not asked for, so no failure.
      spdlog::warn("{}: not looked up in the cache: {}", describe(t, q), e.what());
      return r;
    }
    const nlohmann::json& in = r.inputs;
    r.file = cache.file_name(in);
    if (auto s = cache.find(in)) {
      r.summary = std::move(*s);
      r.cached = true;
    } else if (!lookup_only) {
      if (!t.run_uncached)
        throw InputError(fmt::format("not in the run cache ({}), and only cached runs are used", r.file));
      announce();
      // Through text, so that a fresh run reads exactly as its cached copy will (non-finite errors become null).
      nlohmann::json s = nlohmann::json::parse(runner.run(q.task, q.fz, q.mixing, follows).dump());
      try {
        read_run_point(s, describe(t, q));
      } catch (const config::ConfigError& e) {
        throw std::runtime_error(fmt::format("the run reported no usable result: {}", e.what()));
      }
      // A mean over fewer than two periods (or windows) has no error, and over none is no measurement at all.
      const auto periods = s.at("V_star_series").at("periods").get<long>();
      if (periods < 2)
        throw std::runtime_error(fmt::format("the run averaged {} period(s) after its start-up in {:.3g} revolutions, "
                                             "too few for a standard error: allow more revolutions (--max-rev)",
                                             periods, s.value("revolutions", 0.0)));
      cache.store(in, s);
      r.summary = std::move(s);
    } else {
      r.file.clear();
    }
  } catch (const UnstableRunError& e) {
    r.failure = Failure::unstable;
    r.message = e.what();
  } catch (const InputError& e) {
    r.failure = Failure::input;
    r.message = e.what();
  } catch (const std::exception& e) {
    r.failure = Failure::internal;
    r.message = e.what();
  }
  r.summary = r.failure == Failure::none ? r.summary : nlohmann::json();
  log_point(t, q, r);
  return r;
}

nlohmann::json to_json(std::size_t index, const PointResult& r) {
  return {{"index", index},     {"fz", r.fz},         {"mixing", r.mixing},
          {"inputs", r.inputs}, {"summary", r.summary}, {"file", r.file},
          {"cached", r.cached}, {"failure", static_cast<int>(r.failure)}, {"message", r.message}};
}

PointResult from_json(const nlohmann::json& j) {
  PointResult r;
  r.fz = j.at("fz").get<double>();
  r.mixing = j.at("mixing").get<bool>();
  r.inputs = j.at("inputs");
  r.summary = j.at("summary");
  r.file = j.at("file").get<std::string>();
  r.cached = j.at("cached").get<bool>();
  r.failure = static_cast<Failure>(j.at("failure").get<int>());
  r.message = j.at("message").get<std::string>();
  return r;
}

// A mixing run that is only looked up is no point of the campaign's count.
bool counted(const ElementTask& t, const Request& q) { return !q.mixing || t.run_mixing; }

// Runs this rank's share of a round and returns every rank's results, in round order, on every rank. `last` holds,
// per element, the force of the characteristic point this rank had last (cached or run), which the next follows.
std::vector<PointResult> run_round(std::span<const ElementTask> tasks, const std::vector<Request>& batch,
                                   const RunCache& cache, const PointRunner& runner, const RankLayout& ranks,
                                   std::vector<std::optional<double>>& last, CampaignProgress& progress) {
  nlohmann::json mine = nlohmann::json::array();
  for (std::size_t i = 0; i < batch.size(); ++i) {
    if (!runs_on(i, ranks.rank, ranks.size)) continue;
    const Request& q = batch[i];
    const ElementTask& t = tasks[q.task];
    const auto t0 = std::chrono::steady_clock::now();
    const auto announce = [&] { spdlog::info("{}", progress.before_run(q.task, describe(t, q))); };
    const PointResult r = do_point(t, q, cache, runner, q.mixing ? std::nullopt : last[q.task], announce);
    if (!q.mixing) last[q.task] = q.fz;
    if (counted(t, q))
      progress.done(q.task, !r.cached && !r.summary.is_null(),
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    mine.push_back(to_json(i, r));
  }
  for (std::size_t i = 0; i < batch.size(); ++i)  // the other ranks' points, whose time this rank does not know
    if (!runs_on(i, ranks.rank, ranks.size) && counted(tasks[batch[i].task], batch[i]))
      progress.done(batch[i].task, false, 0.0);
  std::vector<PointResult> all(batch.size());
  std::vector<bool> seen(batch.size(), false);
  for (const auto& text : ranks.allgather(mine.dump()))
    for (const auto& j : nlohmann::json::parse(text)) {
      const auto i = j.at("index").get<std::size_t>();
      all.at(i) = from_json(j);
      seen[i] = true;
    }
  for (std::size_t i = 0; i < batch.size(); ++i)
    if (!seen[i]) throw std::logic_error(fmt::format("campaign: no rank reported point {} of the round", i));
  return all;
}

// The cached runs of an element that a campaign may start from, taken at its first point the cache lacks: those of
// other forces than its points so far and than the round's (so that a campaign that only replays what it ran
// before adds none, and plans as it did).
std::vector<PointResult> seeds_for(const std::vector<PointResult>& cached, const std::vector<PointResult>& points,
                                   const std::vector<double>& round) {
  std::vector<PointResult> out;
  for (const auto& e : cached) {
    const auto same = [&](double fz) { return fz == e.fz; };
    if (std::none_of(points.begin(), points.end(), [&](const PointResult& p) { return same(p.fz); }) &&
        std::none_of(round.begin(), round.end(), same))
      out.push_back(e);
  }
  return out;
}

std::vector<PlanPoint> plan_points(const ElementCampaign& c) {
  std::vector<PlanPoint> pts;
  for (const auto& r : c.points) {
    const auto p = read_run_point(r.summary, r.file);
    pts.push_back({p.dp_star, p.v_star, p.v_star_stderr});
  }
  return pts;
}


// The forces as a log line lists them: "0, 20, 40".
std::string list_fz(const std::vector<double>& fz) {
  std::string out;
  for (double f : fz) out += fmt::format("{}{:g}", out.empty() ? "" : ", ", f);
  return out;
}

std::vector<double> fz_of(const std::vector<PointResult>& points) {
  std::vector<double> fz;
  for (const auto& p : points) fz.push_back(p.fz);
  return fz;
}

// The force of a planned point, to three digits, so that a replayed plan asks for the cached runs' forces again.
double fz_for(const ElementTask& t, double dp_star) { return round_significant(dp_star / t.dp_star_per_fz, 3); }

// The cached runs of other forces of element `index` (any plan's), appended to `found`.
void find_cached_runs(std::size_t index, const ElementTask& t, const RunCache& cache, const PointRunner& runner,
                      nlohmann::json& found) {
  std::vector<RunCache::Entry> entries;
  try {
    entries = cache.find_other_forces(runner.inputs(index, 0.0, false));
  } catch (const std::exception&) {
    return;  // a set-up that fails fails again in the first round, with its message
  }
  std::vector<double> fz;
  for (auto& e : entries) {
    PointResult r;
    r.fz = e.fz;
    r.inputs = std::move(e.inputs);
    r.summary = std::move(e.summary);
    r.file = e.file;
    r.cached = true;
    found.push_back(to_json(index, r));
    fz.push_back(e.fz);
  }
  if (!entries.empty())
    spdlog::info("{}: {} cached run(s) of other forces: f_z = {} m/s2", t.name, entries.size(), list_fz(fz));
}

// Every finished run of the same element and settings counts, whatever plan asked for it. Rank 0 reads the cache
// before any rank can add to it, and all ranks start from its list, so that their plans agree.
std::vector<std::vector<PointResult>> cached_runs(std::span<const ElementTask> tasks, const RunCache& cache,
                                                  const PointRunner& runner, const RankLayout& ranks) {
  nlohmann::json found = nlohmann::json::array();
  if (ranks.rank == 0)
    for (std::size_t t = 0; t < tasks.size(); ++t) find_cached_runs(t, tasks[t], cache, runner, found);
  std::vector<std::vector<PointResult>> cached(tasks.size());
  for (const auto& j : nlohmann::json::parse(ranks.allgather(ranks.rank == 0 ? found.dump() : "[]").at(0)))
    cached.at(j.at("index").get<std::size_t>()).push_back(from_json(j));
  return cached;
}

// What a campaign keeps of an element between rounds besides its result.
struct ElementState {
  bool open = true;                 // plans more points
  bool seeded = false;              // its first point the cache lacks has come, and the cached runs with it
  std::vector<PointResult> cached;  // of other forces, as the cache held them at the start
};

// The next step of an element's plan. The plan first replays itself through the cache, point by point as it ran, so
// that an interrupted campaign plans what the uninterrupted one planned; at the element's first point the cache
// lacks, the cached runs of other forces join its points and the element plans from them all.
PlanStep plan_element(const ElementTask& t, const PlanRule& rule, ElementState& state, ElementCampaign& c, bool log) {
  PlanRule own = rule;
  if (t.points > 0) own.points = t.points;
  if (t.extra_points >= 0) own.extra_points = t.extra_points;
  const PlanStep step = plan_next(plan_points(c), t.neutral, t.conductance, own);
  if (state.seeded || step.dp_star.empty()) return step;
  std::vector<double> round;
  for (double dp : step.dp_star) round.push_back(fz_for(t, dp));
  const bool lacks = std::any_of(round.begin(), round.end(), [&](double fz) {
    return std::none_of(state.cached.begin(), state.cached.end(), [&](const PointResult& e) { return e.fz == fz; });
  });
  if (!lacks) return step;
  state.seeded = true;
  const auto seeds = seeds_for(state.cached, c.points, round);
  if (seeds.empty()) return step;
  if (log)
    spdlog::info("{}: the plan goes on from {} cached run(s) of other forces: f_z = {} m/s2", t.name, seeds.size(),
                 list_fz(fz_of(seeds)));
  c.points.insert(c.points.end(), seeds.begin(), seeds.end());
  return plan_next(plan_points(c), t.neutral, t.conductance, own);
}

// The requests of element `index` for the round, which closes it once its plan asks for no more; the first round
// looks its mixing run up too, even when no point is missing.
void request_points(std::size_t index, const ElementTask& t, const PlanStep& step, bool first, bool log,
                    ElementState& state, std::vector<Request>& batch) {
  if (step.dp_star.empty()) {
    state.open = false;
    if (log) spdlog::info("{}: {}", t.name, step.note);
  } else {
    std::vector<double> fz;
    for (double dp : step.dp_star) {
      batch.push_back({index, fz_for(t, dp), false});
      fz.push_back(batch.back().fz);
    }
    if (log) spdlog::info("{}: {}: f_z = {} m/s2", t.name, step.note, list_fz(fz));
  }
  if (first) batch.push_back({index, 0.0, true});
}

// The round's results into the elements' campaigns. A failed element keeps the points of its last round that did
// run, but plans no more.
void record_round(std::span<const ElementTask> tasks, const std::vector<Request>& batch,
                  const std::vector<PointResult>& results, std::vector<ElementCampaign>& out,
                  std::vector<ElementState>& state) {
  for (std::size_t i = 0; i < batch.size(); ++i) {
    ElementCampaign& c = out[batch[i].task];
    const PointResult& r = results[i];
    if (r.mixing)
      c.mixing = r;
    else
      c.points.push_back(r);
    if (r.failure != Failure::none && c.ok()) {
      c.failure = r.failure;
      c.message = fmt::format("{}: {}", describe(tasks[batch[i].task], batch[i]), r.message);
      state[batch[i].task].open = false;
    }
  }
  for (auto& c : out)
    if (!c.ok()) std::erase_if(c.points, [](const PointResult& r) { return r.summary.is_null(); });
}

}  // namespace

double round_significant(double x, int digits) {
  if (x == 0.0 || !std::isfinite(x)) return x;
  const double scale = std::pow(10.0, digits - 1 - static_cast<int>(std::floor(std::log10(std::abs(x)))));
  return std::round(x * scale) / scale;
}

std::vector<ElementCampaign> run_campaign(std::span<const ElementTask> tasks, const PlanRule& rule,
                                          const RunCache& cache, const PointRunner& runner, const RankLayout& ranks) {
  std::vector<ElementCampaign> out(tasks.size());
  std::vector<ElementState> state(tasks.size());
  {
    auto cached = cached_runs(tasks, cache, runner, ranks);
    for (std::size_t t = 0; t < tasks.size(); ++t) state[t].cached = std::move(cached[t]);
  }
  std::vector<std::optional<double>> last(tasks.size());
  CampaignProgress progress(tasks.size());
  const bool log = ranks.rank == 0;
  for (bool first = true;; first = false) {
    std::vector<Request> batch;
    for (std::size_t t = 0; t < tasks.size(); ++t) {
      if (!state[t].open) continue;
      const PlanStep step = plan_element(tasks[t], rule, state[t], out[t], log);
      out[t].plan_note = step.note;
      progress.plan(t, step.dp_star.size() + (first && tasks[t].run_mixing ? 1 : 0));
      request_points(t, tasks[t], step, first, log, state[t], batch);
    }
    if (batch.empty()) break;
    record_round(tasks, batch, run_round(tasks, batch, cache, runner, ranks, last, progress), out, state);
  }
  return out;
}

}  // namespace tsesim::calib
