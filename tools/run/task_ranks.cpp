#include "tools/run/task_ranks.hpp"

#include <oneapi/tbb/parallel_for.h>

#include <mutex>

namespace theo::run {

void LocalTasks::lead(const std::string&, const std::vector<TaskBytes>& inputs, const TaskWork& work,
                      const PieceWork& pieces, const std::atomic<bool>* stop, const TaskDone& done) {
  pieces_ = pieces;
  std::mutex done_mutex;
  oneapi::tbb::parallel_for(std::size_t{0}, inputs.size(), [&](std::size_t i) {
    if (stop && stop->load()) return;  // never started
    TaskBytes output = work(i, inputs[i], stop);
    const std::lock_guard lock(done_mutex);
    done(i, std::move(output));
  });
}

std::vector<TaskBytes> LocalTasks::share(const std::vector<TaskBytes>& pieces, double /*min_spread_s*/) {
  std::vector<TaskBytes> out(pieces.size());
  do_pieces(pieces_, pieces, 0, pieces.size(), out);
  return out;
}

void do_pieces(const PieceWork& work, const std::vector<TaskBytes>& pieces, std::size_t begin, std::size_t end,
               std::vector<TaskBytes>& out) {
  oneapi::tbb::parallel_for(begin, end, [&](std::size_t i) { out[i] = work(pieces[i]); });
}

}  // namespace theo::run
