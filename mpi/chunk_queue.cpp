#include "mpi/chunk_queue.hpp"

namespace theo::mpi {

std::optional<std::uint64_t> ChunkQueue::take_locked() {
  if (halted_) return std::nullopt;
  std::uint64_t index;
  if (!returned_.empty()) {
    index = *returned_.begin();
    returned_.erase(returned_.begin());
  } else if (next_ < end_) {
    index = next_++;
  } else {
    return std::nullopt;
  }
  ++out_;
  return index;
}

bool ChunkQueue::finished_locked() const { return halted_ || (next_ == end_ && returned_.empty() && out_ == 0); }

std::optional<std::uint64_t> ChunkQueue::try_take() {
  const std::lock_guard lock(mutex_);
  return take_locked();
}

std::optional<std::uint64_t> ChunkQueue::take_waiting() {
  std::unique_lock lock(mutex_);
  for (;;) {
    if (auto index = take_locked()) return index;
    if (finished_locked()) return std::nullopt;
    changed_.wait(lock);
  }
}

void ChunkQueue::complete(EncodedChunk chunk) {
  {
    const std::lock_guard lock(mutex_);
    --out_;
    const std::uint64_t index = chunk.index;
    ready_.emplace(index, std::move(chunk));
  }
  changed_.notify_all();
}

void ChunkQueue::give_back(std::uint64_t index) {
  {
    const std::lock_guard lock(mutex_);
    --out_;
    returned_.insert(index);
  }
  changed_.notify_all();
}

void ChunkQueue::halt() {
  {
    const std::lock_guard lock(mutex_);
    halted_ = true;
  }
  changed_.notify_all();
}

bool ChunkQueue::finished() const {
  const std::lock_guard lock(mutex_);
  return finished_locked();
}

std::optional<EncodedChunk> ChunkQueue::pop_ready(std::uint64_t index) {
  const std::lock_guard lock(mutex_);
  const auto it = ready_.find(index);
  if (it == ready_.end()) return std::nullopt;
  EncodedChunk chunk = std::move(it->second);
  ready_.erase(it);
  return chunk;
}

}  // namespace theo::mpi
