/// LocalTasks, the one-process TaskRanks (tools/run/task_ranks.hpp): every task runs once and its
/// output reaches `done` with rank 0, in index order when asked (a sweep's chunks are written in
/// order), and pieces a task shares come back in their order. With `stop` raised no task starts.
#include <catch2/catch.hpp>

#include <oneapi/tbb/global_control.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "tools/run/task_ranks.hpp"

namespace {

using theo::run::TaskBytes;

TaskBytes byte(std::uint8_t v) { return TaskBytes{v}; }

}  // namespace

TEST_CASE("LocalTasks: every task once, outputs in index order when asked", "[run][tasks]") {
  const oneapi::tbb::global_control threads(oneapi::tbb::global_control::max_allowed_parallelism, 2);
  std::vector<TaskBytes> inputs;
  for (std::uint8_t i = 0; i < 40; ++i) inputs.push_back(byte(i));
  // Early tasks take longest, so in completion order later ones would finish first.
  const theo::run::TaskWork work = [](std::size_t index, const TaskBytes& in, const std::atomic<bool>*) {
    std::this_thread::sleep_for(std::chrono::microseconds(40 * (40 - index)));
    return byte(std::uint8_t(in.at(0) * 3));
  };
  for (const auto order : {theo::run::Completion::index_order, theo::run::Completion::any_order}) {
    theo::run::LocalTasks tasks;
    std::vector<std::size_t> seen;
    tasks.lead("t", inputs, work, {}, nullptr, [&](std::size_t i, TaskBytes out, int rank) {
      CHECK(rank == 0);
      CHECK(out == byte(std::uint8_t(3 * i)));
      seen.push_back(i);
    }, order);
    REQUIRE(seen.size() == inputs.size());
    std::vector<std::size_t> sorted = seen;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 0; i < sorted.size(); ++i) CHECK(sorted[i] == i);  // each once
    if (order == theo::run::Completion::index_order) CHECK(seen == sorted);
  }
}

TEST_CASE("LocalTasks: shared pieces come back in their order; stop starts no task", "[run][tasks]") {
  theo::run::LocalTasks tasks;
  const theo::run::PieceWork square = [](const TaskBytes& in) { return byte(std::uint8_t(in.at(0) * in.at(0))); };
  std::vector<TaskBytes> got;
  const theo::run::TaskWork work = [&](std::size_t, const TaskBytes&, const std::atomic<bool>*) {
    std::vector<TaskBytes> pieces;
    for (std::uint8_t k = 0; k < 12; ++k) pieces.push_back(byte(k));
    got = tasks.share(pieces, 0.0);
    return TaskBytes{};
  };
  tasks.lead("t", {byte(0)}, work, square, nullptr, [](std::size_t, TaskBytes, int) {});
  REQUIRE(got.size() == 12);
  for (std::uint8_t k = 0; k < 12; ++k) CHECK(got[k] == byte(std::uint8_t(k * k)));
  const std::atomic<bool> stop{true};
  std::size_t done = 0;
  for (const auto order : {theo::run::Completion::index_order, theo::run::Completion::any_order}) {
    tasks.lead("t", {byte(1), byte(2)}, work, square, &stop, [&](std::size_t, TaskBytes, int) { ++done; }, order);
  }
  CHECK(done == 0);
}
