/// The MPI module's entry point (tools/run/mpi_ranks.hpp): MPI for the process and its ranks.
#include <memory>

#include "tools/mpi/mpi_session.hpp"
#include "tools/mpi/mpi_task_ranks.hpp"
#include "tools/run/mpi_ranks.hpp"

namespace theo::mpi {

namespace {

class MpiRun final : public run::MpiRanks {
 public:
  MpiRun(int& argc, char**& argv) : session_(argc, argv), tasks_(session_) {}
  run::TaskRanks* tasks() override { return session_.size() > 1 ? &tasks_ : nullptr; }
  bool settle_failure(const std::string& message) override {
    return session_.size() > 1 ? tasks_.settle_failure(message) : true;
  }

 private:
  Session session_;
  MpiTaskRanks tasks_;
};

}  // namespace

}  // namespace theo::mpi

extern "C" __attribute__((visibility("default"))) theo::run::MpiRanks* theo_mpi_start(int* argc, char*** argv) {
  return new theo::mpi::MpiRun(*argc, *argv);
}
