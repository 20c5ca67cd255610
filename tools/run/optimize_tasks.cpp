#include "tools/run/optimize_tasks.hpp"

#include "tools/run/byte_codec.hpp"

namespace theo::run {

namespace {

void put_values(ByteWriter& w, const NlpValues& v) {
  w.put(v.defined);
  w.put(v.objective);
  w.put_vector(v.equality);
  w.put_vector(v.inequality);
}

NlpValues get_values(ByteReader& r) {
  NlpValues v;
  v.defined = r.get<bool>();
  v.objective = r.get<double>();
  v.equality = r.get_vector<double>();
  v.inequality = r.get_vector<double>();
  return v;
}

void expect_end(const ByteReader& r, const char* what) {
  if (!r.at_end()) throw std::runtime_error(std::string(what) + ": trailing bytes");
}

}  // namespace

std::vector<std::uint8_t> encode_seed_sweep_task(const SeedSweepTask& task) { return encode_plain(task); }

SeedSweepTask decode_seed_sweep_task(const std::vector<std::uint8_t>& bytes) {
  return decode_plain<SeedSweepTask>(bytes, "seed sweep task");
}

std::vector<std::uint8_t> encode_flights(const std::vector<FlightResult>& flights) {
  ByteWriter w;
  w.put_vector(flights);
  return w.take();
}

std::vector<FlightResult> decode_flights(const std::vector<std::uint8_t>& bytes) {
  ByteReader r(bytes, "seed sweep flights");
  auto flights = r.get_vector<FlightResult>();
  expect_end(r, "seed sweep flights");
  return flights;
}

std::vector<std::uint8_t> encode_run_task(const RunTask& task) {
  ByteWriter w;
  w.put(task.combination);
  w.put_vector(task.x0);
  return w.take();
}

RunTask decode_run_task(const std::vector<std::uint8_t>& bytes) {
  ByteReader r(bytes, "optimizer run task");
  RunTask task;
  task.combination = r.get<std::uint64_t>();
  task.x0 = r.get_vector<double>();
  expect_end(r, "optimizer run task");
  return task;
}

std::vector<std::uint8_t> encode_search_task(const SearchTask& task) {
  ByteWriter w;
  w.put(task.combination);
  w.put(task.island);
  w.put<std::uint64_t>(task.starts.size());
  for (const auto& x : task.starts) w.put_vector(x);
  return w.take();
}

SearchTask decode_search_task(const std::vector<std::uint8_t>& bytes) {
  ByteReader r(bytes, "global search task");
  SearchTask task;
  task.combination = r.get<std::uint64_t>();
  task.island = r.get<std::uint64_t>();
  task.starts.resize(r.get<std::uint64_t>());
  for (auto& x : task.starts) x = r.get_vector<double>();
  expect_end(r, "global search task");
  return task;
}

std::vector<std::uint8_t> encode_relaxation_task(const RelaxationTask& task) {
  ByteWriter w;
  w.put(task.combination);
  w.put(task.limit);
  w.put(task.factor);
  w.put_vector(task.x0);
  return w.take();
}

RelaxationTask decode_relaxation_task(const std::vector<std::uint8_t>& bytes) {
  ByteReader r(bytes, "relaxation task");
  RelaxationTask task;
  task.combination = r.get<std::uint64_t>();
  task.limit = r.get<std::uint64_t>();
  task.factor = r.get<double>();
  task.x0 = r.get_vector<double>();
  expect_end(r, "relaxation task");
  return task;
}

std::vector<std::uint8_t> encode_run_outcome(const OptimizationRun& run) {
  const NlpSummary& s = run.summary;
  ByteWriter w;
  w.put(s.termination);
  w.put_text(s.message);
  w.put_vector(s.x);
  put_values(w, s.values);
  w.put(s.feasible);
  w.put(s.violation);
  w.put<std::uint64_t>(s.evaluations);
  w.put<std::uint64_t>(s.history.size());
  for (const NlpIterate& it : s.history) {
    w.put_vector(it.x);
    w.put(it.objective);
    w.put(it.violation);
    w.put(it.defined);
  }
  w.put<std::uint64_t>(s.evaluated.size());
  for (const NlpEvaluation& e : s.evaluated) {
    w.put<std::uint64_t>(e.iteration);
    w.put(e.gradient);
    w.put_vector(e.x);
    put_values(w, e.values);
  }
  w.put_vector(run.flights);
  w.put(run.objective);
  return w.take();
}

void decode_run_outcome(const std::vector<std::uint8_t>& bytes, OptimizationRun& run) {
  ByteReader r(bytes, "optimizer run output");
  NlpSummary& s = run.summary;
  s.termination = r.get<NlpTermination>();
  s.message = r.get_text();
  s.x = r.get_vector<double>();
  s.values = get_values(r);
  s.feasible = r.get<bool>();
  s.violation = r.get<double>();
  s.evaluations = r.get<std::uint64_t>();
  s.history.resize(r.get<std::uint64_t>());
  for (NlpIterate& it : s.history) {
    it.x = r.get_vector<double>();
    it.objective = r.get<double>();
    it.violation = r.get<double>();
    it.defined = r.get<bool>();
  }
  s.evaluated.resize(r.get<std::uint64_t>());
  for (NlpEvaluation& e : s.evaluated) {
    e.iteration = r.get<std::uint64_t>();
    e.gradient = r.get<bool>();
    e.x = r.get_vector<double>();
    e.values = get_values(r);
  }
  run.flights = r.get_vector<FlightResult>();
  run.objective = r.get<double>();
  expect_end(r, "optimizer run output");
}

}  // namespace theo::run
