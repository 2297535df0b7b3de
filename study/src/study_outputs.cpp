#include "tie/study/study_outputs.hpp"

#include <ompl/base/PlannerStatus.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace tie::study {
namespace {

bool byKey(const TrialRecord* a, const TrialRecord* b) {
  return std::tie(a->problem, a->label, a->trial) < std::tie(b->problem, b->label, b->trial);
}

std::string num(double x) {
  return numberText(x);
}
std::string opt(const std::optional<std::uint64_t>& c) {
  return c ? std::to_string(*c) : "";
}

}  // namespace

std::string resultsRows(const TrialRecord& r) {
  std::ostringstream out;
  for (const Snapshot& s : r.snapshots) {
    out << r.problem << ',' << r.label << ',' << r.trial << ',' << r.seed << ',' << num(s.time)
        << ',' << (std::isfinite(s.best_cost) ? num(s.best_cost) : "") << ',' << s.iterations << ','
        << s.vertices << ',' << opt(s.candidates) << ',' << opt(s.rejected_by_inclusion) << ','
        << opt(s.sampler_calls) << ',' << opt(s.fallbacks) << '\n';
  }
  return out.str();
}

std::string resultsCsv(std::vector<const TrialRecord*> records) {
  std::sort(records.begin(), records.end(), byKey);
  std::string out = std::string(kResultsCsvHeader) + '\n';
  for (const TrialRecord* r : records) out += resultsRows(*r);
  return out;
}

std::vector<SolvedCell> solvedCells(const std::vector<TrialRecord>& records,
                                    const std::vector<std::string>& problems,
                                    const std::vector<std::string>& labels, int trials) {
  std::map<std::pair<std::string, std::string>, SolvedCell> cells;
  for (const std::string& p : problems)
    for (const std::string& l : labels) cells[{p, l}] = {p, l, 0, 0};
  for (const TrialRecord& r : records) {
    const auto it = cells.find({r.problem, r.label});
    if (it == cells.end() || r.trial > trials) continue;
    ++it->second.trials;
    it->second.solved += r.solved;
  }
  std::vector<SolvedCell> out;
  for (const std::string& p : problems)
    for (const std::string& l : labels) out.push_back(cells.at({p, l}));
  return out;
}

nlohmann::ordered_json toJson(const RunSummary& s) {
  nlohmann::ordered_json j = {{"executor", s.executor}};
  if (s.job) j["job"] = *s.job;
  j["out"] = s.out;
  j["trials"] = s.trials;
  j["ran"] = s.ran;
  j["skipped"] = s.skipped;
  j["failed"] = s.failed;
  j["stale"] = s.stale;
  if (s.budget.seconds) {
    j["time_limit"] = *s.budget.seconds;
  } else {
    j["iterations"] = s.budget.iterations.value_or(0);
  }
  j["clock"] = s.clock;
  nlohmann::ordered_json solved = nlohmann::ordered_json::array();
  for (const SolvedCell& c : s.solved)
    solved.push_back({{"problem", c.problem},
                      {"planner", c.planner},
                      {"solved", c.solved},
                      {"trials", c.trials}});
  j["solved"] = solved;
  j["files"] = s.files;
  return j;
}

std::string omplLog(const std::string& problem, std::vector<const TrialRecord*> records,
                    const LogContext& c) {
  namespace ob = ompl::base;
  std::sort(records.begin(), records.end(), byKey);
  std::map<std::string, std::vector<const TrialRecord*>> planners;  // label -> runs
  for (const TrialRecord* r : records) planners[r->label].push_back(r);

  std::ostringstream out;
  out << "tie version 0.1.0\n";
  out << "Experiment tie study " << problem << "\n";
  out << "3 experiment properties\n";
  out << "problem TEXT = " << problem << "\n";
  out << "clock TEXT = " << c.clock << "\n";
  // Snapshots every 0.5 s of a time budget, or every N / 20 iterations of an iteration budget.
  if (c.budget.seconds) {
    out << "record interval REAL = 0.5\n";
  } else {
    out << "iterations INTEGER = " << c.budget.iterations.value_or(0) << "\n";
  }
  out << "Running on " << c.host << "\n";
  out << "Starting at " << c.started << "\n";
  out << "<<<|\n" << c.problem_text << (c.problem_text.ends_with('\n') ? "" : "\n") << "|>>>\n";
  out << "<<<|\n" << c.cpu << "\n|>>>\n";
  out << c.seed << " is the random seed\n";
  // An iteration budget has no time limit: the longest run's planning time stands for it.
  double seconds_per_run = c.budget.seconds.value_or(0.0);
  if (!c.budget.seconds)
    for (const TrialRecord* r : records)
      seconds_per_run = std::max(seconds_per_run, r->planning_seconds);
  out << num(seconds_per_run) << " seconds per run\n";
  out << "0 MB per run\n";
  out << c.trials << " runs per planner\n";
  out << num(c.total_seconds) << " seconds spent to collect the data\n";
  out << "1 enum type\n";
  out << "status";
  for (int i = 0; i < ob::PlannerStatus::TYPE_COUNT; ++i)
    out << '|' << ob::PlannerStatus(static_cast<ob::PlannerStatus::StatusType>(i)).asString();
  out << "\n";
  out << planners.size() << " planners\n";

  static const char* kRunProperties[] = {"best cost REAL",
                                         "time REAL",
                                         "solved BOOLEAN",
                                         "status ENUM",
                                         "approximate solution BOOLEAN",
                                         "time to first solution REAL",
                                         "iterations INTEGER",
                                         "graph states INTEGER",
                                         "candidates INTEGER",
                                         "rejected by inclusion INTEGER",
                                         "sampler calls INTEGER",
                                         "fallbacks INTEGER",
                                         "fallback ratio REAL",
                                         "seed INTEGER",
                                         "trial INTEGER",
                                         "setup time REAL",
                                         "library time REAL"};
  static const char* kProgressProperties[] = {"time REAL", "best cost REAL", "iterations INTEGER",
                                              "graph states INTEGER", "fallback ratio REAL"};
  for (const auto& [label, runs] : planners) {
    out << label << "\n";
    const TrialRecord& first = *runs.front();
    out << first.settings.size() + 1 << " common properties\n";
    out << "clock = " << first.clock << "\n";
    for (const auto& [k, v] : first.settings) out << k << " = " << v << "\n";
    out << std::size(kRunProperties) << " properties for each run\n";
    for (const char* p : kRunProperties) out << p << "\n";
    out << runs.size() << " runs\n";
    for (const TrialRecord* r : runs) {
      const Snapshot& f = r->final;
      const int status = r->solved ? ob::PlannerStatus::EXACT_SOLUTION : ob::PlannerStatus::TIMEOUT;
      out << num(r->best_cost) << "; " << num(r->planning_seconds) << "; " << (r->solved ? 1 : 0)
          << "; " << status << "; 0; " << num(r->first_solution) << "; " << f.iterations << "; "
          << f.vertices << "; " << opt(f.candidates) << "; " << opt(f.rejected_by_inclusion) << "; "
          << opt(f.sampler_calls) << "; " << opt(f.fallbacks) << "; "
          << (f.sampler_calls ? num(r->fallbackRatio()) : "") << "; " << r->seed << "; " << r->trial
          << "; " << num(r->setup_seconds) << "; "
          << (r->library_seconds ? num(*r->library_seconds) : "") << "; \n";
    }
    out << std::size(kProgressProperties) << " progress properties for each run\n";
    for (const char* p : kProgressProperties) out << p << "\n";
    out << runs.size() << " runs\n";
    for (const TrialRecord* r : runs) {
      for (const Snapshot& s : r->snapshots) {
        const std::uint64_t calls = s.sampler_calls.value_or(0);
        out << num(s.time) << ',' << num(s.best_cost) << ',' << s.iterations << ',' << s.vertices
            << ','
            << (s.sampler_calls ? num(calls ? double(s.fallbacks.value_or(0)) / double(calls) : 0.0)
                                : "")
            << ",;";
      }
      out << "\n";
    }
    out << ".\n";
  }
  return out.str();
}

}  // namespace tie::study
