#include "tools/cli_task_ranks.hpp"

#include <oneapi/tbb/parallel_for.h>

#include <mutex>

namespace theo::cli {

void LocalTasks::lead(const std::string&, const std::vector<TaskBytes>& inputs, const TaskWork& work,
                      const std::atomic<bool>* stop, const TaskDone& done) {
  std::mutex done_mutex;
  oneapi::tbb::parallel_for(std::size_t{0}, inputs.size(), [&](std::size_t i) {
    if (stop && stop->load()) return;  // never started
    TaskBytes output = work(i, inputs[i], stop);
    const std::lock_guard lock(done_mutex);
    done(i, std::move(output));
  });
}

}  // namespace theo::cli
