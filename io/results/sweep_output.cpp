#include "io/results/sweep_output.hpp"

#include "engine/core/config_error.hpp"
#include "io/results/sweep_file.hpp"
#include "io/results/sweep_filter_output.hpp"

namespace theo {

namespace fs = std::filesystem;

fs::path SweepOutput::side_path(const fs::path& target) {
  fs::path p = target;
  p.replace_filename(target.stem().string() + ".theo-partial" + target.extension().string());
  return p;
}

SweepOutput::SweepOutput(fs::path target, bool resume, bool overwrite, std::vector<fs::path> inputs)
    : target_(std::move(target)), lock_((
          [&] {
            if (resume && overwrite) throw ConfigError("--resume and --overwrite exclude each other");
            // --resume continues the existing file: check it as an output that may exist.
            check_output(target_, {.overwrite = true, .inputs = std::move(inputs), .option = "-o"});
          }(),
          target_)) {
  std::error_code ec;
  const bool exists = fs::exists(target_, ec);
  const fs::path side = side_path(target_);
  if (resume) {
    live_ = fs::exists(side, ec) ? side : target_;
    return;  // SweepWriter::resume checks the file
  }
  if (exists && !overwrite) {
    throw ConfigError(target_.string() + ": exists: use --resume to continue it or --overwrite to replace it");
  }
  live_ = exists ? side : target_;
  fs::remove(side, ec);  // an earlier --overwrite run's; this run replaces it (we hold the lock)
}

FilterSelection SweepOutput::complete(const SuccessTolerances& tol, double wall_time_s) {
  const FilterSelection sel = write_sweep_filter(live_, target_, tol, lock_, [&](const hdf5::File& f) {
    record_sweep_completion(f, wall_time_s);
  });
  if (live_ != target_) {
    std::error_code ec;
    fs::remove(live_, ec);
  }
  return sel;
}

}  // namespace theo
