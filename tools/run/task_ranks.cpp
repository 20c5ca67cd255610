#include "tools/run/task_ranks.hpp"

#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/parallel_pipeline.h>
#include <oneapi/tbb/task_arena.h>

#include <memory>
#include <mutex>

namespace theo::run {

void LocalTasks::lead(const std::string&, const std::vector<TaskBytes>& inputs, const TaskWork& work,
                      const PieceWork& pieces, const std::atomic<bool>* stop, const TaskDone& done,
                      Completion order) {
  pieces_ = pieces;
  if (order == Completion::index_order) {
    // Cut (serial, in order), work (parallel), deliver (serial, in order); a bounded number in flight.
    struct Item {
      std::size_t index = 0;
      TaskBytes output;
    };
    std::size_t next = 0;  // a task that never starts (stop) ends the input: none after it is delivered
    oneapi::tbb::parallel_pipeline(
        2 * static_cast<std::size_t>(oneapi::tbb::this_task_arena::max_concurrency()),
        oneapi::tbb::make_filter<void, std::shared_ptr<Item>>(
            oneapi::tbb::filter_mode::serial_in_order,
            [&](oneapi::tbb::flow_control& fc) -> std::shared_ptr<Item> {
              if (next >= inputs.size() || (stop && stop->load())) {
                fc.stop();
                return nullptr;
              }
              auto item = std::make_shared<Item>();
              item->index = next++;
              return item;
            }) &
            oneapi::tbb::make_filter<std::shared_ptr<Item>, std::shared_ptr<Item>>(
                oneapi::tbb::filter_mode::parallel,
                [&](std::shared_ptr<Item> item) {
                  item->output = work(item->index, inputs[item->index], stop);
                  return item;
                }) &
            oneapi::tbb::make_filter<std::shared_ptr<Item>, void>(
                oneapi::tbb::filter_mode::serial_in_order, [&](std::shared_ptr<Item> item) {
                  done(item->index, std::move(item->output), 0);
                }));
    return;
  }
  std::mutex done_mutex;
  oneapi::tbb::parallel_for(std::size_t{0}, inputs.size(), [&](std::size_t i) {
    if (stop && stop->load()) return;  // never started
    TaskBytes output = work(i, inputs[i], stop);
    const std::lock_guard lock(done_mutex);
    done(i, std::move(output), 0);
  });
}

std::vector<TaskBytes> LocalTasks::share(const std::vector<TaskBytes>& pieces, double /*min_spread_s*/) {
  std::vector<TaskBytes> out(pieces.size());
  do_pieces(pieces_, pieces, 0, pieces.size(), out);
  return out;
}


}  // namespace theo::run
