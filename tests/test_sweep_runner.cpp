/// run_sweep (oneTBB pipeline): blocks arrive in index order, every case once, bitwise the same
/// results for 1 and 2 threads, each row equal to fly(case_config(...)) although the runner flies the vertical rise its pitch
/// axes share once per worker (SharedRise); a stop flag ends the run
/// early on a block boundary; sub-ranges [begin, end) fly exactly those cases.
#include <oneapi/tbb/global_control.h>
#include <unistd.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "engine/flight/flight.hpp"
#include "engine/sweep/sweep_runner.hpp"
#include "io/study/study.hpp"
#include "io/study/sweep_spec.hpp"
#include "result_bits.hpp"

namespace fs = std::filesystem;

namespace {

using theo_test::result_bits;

struct Fixture {
  fs::path dir;
  theo::Study study;
  theo::SweepSpec spec;
  Fixture() {
    dir = fs::temp_directory_path() / ("theo_sweep_runner_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path p = dir / "runner.toml";
    {
      std::ofstream out(p);
      // 3 x 4 x 3 x 2 = 72 cases around the bundled study's region: successes, partials, fails.
      out << "[study]\nname = \"runner\"\nbase = \"" << THEO_SOURCE_DIR
          << "/studies/validation/validation.toml\"\n\n[sweep]\n[sweep.axes]\n"
             "\"vehicle.payload_mass_kg\" = { values = [142000.0, 145000.0, 148000.0] }\n"
             "pitch_length_s = { min = 9.5, max = 17.5, step = 2.5 }\n"
             "pitch_rate_deg_s = { min = -0.38, max = -0.48, step = -0.05 }\n"
             "\"pitch.secondary[3].rate_deg_s\" = { values = [-0.13, -0.19] }\n";
    }
    study = theo::load_study(p);
    spec = theo::read_sweep_spec(study);
  }
  ~Fixture() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

struct Run {
  std::vector<theo::SweepBlock> blocks;
  std::uint64_t returned = 0;
};

Run run(const Fixture& f, int threads, const theo::SweepRunOptions& opt,
        std::atomic<bool>* stop_after_first = nullptr) {
  oneapi::tbb::global_control limit(oneapi::tbb::global_control::max_allowed_parallelism, threads);
  Run r;
  r.returned = theo::run_sweep(f.study.flight, f.spec.space, opt, [&](const theo::SweepBlock& b) {
    r.blocks.push_back(b);
    if (stop_after_first) stop_after_first->store(true);
  });
  return r;
}

/// The blocks tile [begin, returned) in order, each of `chunk` cases except possibly the last.
void check_tiling(const Run& r, std::uint64_t begin, std::uint64_t end, std::size_t chunk) {
  std::uint64_t next = begin;
  for (std::size_t k = 0; k < r.blocks.size(); ++k) {
    INFO("block " << k);
    REQUIRE(r.blocks[k].first_case == next);
    REQUIRE(!r.blocks[k].results.empty());
    const std::uint64_t expected = std::min<std::uint64_t>(chunk, end - next);
    REQUIRE(r.blocks[k].results.size() == expected);
    next += r.blocks[k].results.size();
  }
  REQUIRE(r.returned == next);
}

}  // namespace

TEST_CASE("run_sweep: index order, every case once, identical for 1 and 2 threads", "[sweep][runner]") {
  const Fixture f;
  const std::uint64_t n = f.spec.grid().case_count();
  REQUIRE(n == 72);

  theo::SweepRunOptions opt;
  opt.begin = 0;
  opt.end = n;
  opt.chunk_cases = 5;  // does not divide 72: the last block is short
  opt.max_blocks_in_flight = 3;
  const Run one = run(f, 1, opt);
  const Run two = run(f, 2, opt);
  check_tiling(one, 0, n, 5);
  check_tiling(two, 0, n, 5);
  REQUIRE(one.returned == n);
  REQUIRE(two.returned == n);
  REQUIRE(one.blocks.size() == two.blocks.size());

  // Reference: each case flown on its own from a fresh config.
  std::size_t successes = 0, burnouts = 0;
  for (std::size_t b = 0; b < one.blocks.size(); ++b) {
    for (std::size_t i = 0; i < one.blocks[b].results.size(); ++i) {
      const std::uint64_t index = one.blocks[b].first_case + i;
      INFO("case " << index);
      const theo::FlightResult ref =
          theo::fly(f.spec.space.case_config(f.study.flight, index));
      REQUIRE(result_bits(one.blocks[b].results[i]) == result_bits(ref));
      REQUIRE(result_bits(two.blocks[b].results[i]) == result_bits(ref));
      successes += ref.target_class == theo::TargetClass::Success;
      burnouts += ref.status == theo::FlightStatus::Burnout;
    }
  }
  // The grid is not degenerate: the cases differ (some reach burnout, not all the same).
  CHECK(burnouts > 0);
  CHECK(result_bits(one.blocks.front().results.front()) != result_bits(one.blocks.back().results.back()));
  (void)successes;

  // A different chunk size and default pipeline bound: same results.
  opt.chunk_cases = 64;
  opt.max_blocks_in_flight = 0;
  const Run big = run(f, 2, opt);
  check_tiling(big, 0, n, 64);
  REQUIRE(big.blocks.size() == 2);
  for (std::uint64_t index = 0; index < n; ++index) {
    const auto& b = big.blocks[index / 64];
    const auto& o = one.blocks[index / 5];
    REQUIRE(result_bits(b.results[index - b.first_case]) == result_bits(o.results[index - o.first_case]));
  }
}

TEST_CASE("run_sweep: sub-range and empty range", "[sweep][runner]") {
  const Fixture f;
  theo::SweepRunOptions opt;
  opt.begin = 17;
  opt.end = 41;
  opt.chunk_cases = 4;
  const Run r = run(f, 2, opt);
  check_tiling(r, 17, 41, 4);
  REQUIRE(r.returned == 41);
  for (const auto& b : r.blocks) {
    for (std::size_t i = 0; i < b.results.size(); ++i) {
      const std::uint64_t index = b.first_case + i;
      REQUIRE(result_bits(b.results[i]) ==
              result_bits(theo::fly(f.spec.space.case_config(f.study.flight, index))));
    }
  }
  opt.begin = opt.end = 30;
  const Run e = run(f, 2, opt);
  CHECK(e.blocks.empty());
  CHECK(e.returned == 30);
}

TEST_CASE("run_sweep: a stop flag stops early on a block boundary", "[sweep][runner]") {
  const Fixture f;
  const std::uint64_t n = f.spec.grid().case_count();
  for (int threads : {1, 2}) {
    INFO("threads " << threads);
    std::atomic<bool> stop{false};
    theo::SweepRunOptions opt;
    opt.begin = 3;
    opt.end = n;
    opt.chunk_cases = 2;
    opt.max_blocks_in_flight = 2;
    opt.stop = &stop;
    const Run r = run(f, threads, opt, &stop);  // the sink raises the flag on the first block
    check_tiling(r, 3, n, 2);
    // At most the blocks already cut when the flag rose are delivered: far fewer than all.
    CHECK(r.returned < n);
    CHECK(r.blocks.size() <= opt.max_blocks_in_flight + 1);
    CHECK((r.returned - 3) % 2 == 0);
    // What was delivered is right.
    for (const auto& b : r.blocks) {
      for (std::size_t i = 0; i < b.results.size(); ++i) {
        REQUIRE(result_bits(b.results[i]) == result_bits(theo::fly(f.spec.space.case_config(
                                            f.study.flight, b.first_case + i))));
      }
    }
  }
  // A flag raised before the start: nothing is flown.
  std::atomic<bool> stop{true};
  theo::SweepRunOptions opt;
  opt.begin = 0;
  opt.end = n;
  opt.stop = &stop;
  const Run r = run(f, 2, opt);
  CHECK(r.blocks.empty());
  CHECK(r.returned == 0);
}
