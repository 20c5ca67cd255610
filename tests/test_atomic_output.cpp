/// io/atomic_output: the output rule (check_output), the writer lock and write-beside-then-rename.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "engine/core/config_error.hpp"
#include "io/atomic_output.hpp"

namespace fs = std::filesystem;
using theo::ConfigError;
using namespace theo::io;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("theo_test_atomic_" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string message(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("check_output: directory, existing file, --overwrite and inputs") {
  const fs::path dir = fresh_dir("check");
  const fs::path file = dir / "out.csv";
  CHECK_NOTHROW(check_output(file, {}));
  CHECK_THAT(message([&] { check_output(dir / "missing" / "out.csv", {}); }),
             Catch::Contains("directory") && Catch::Contains("does not exist"));
  CHECK_THAT(message([&] { check_output(dir, {}); }), Catch::Contains("is a directory"));
  std::ofstream(file) << "old\n";
  CHECK_THAT(message([&] { check_output(file, {.overwrite = false, .inputs = {}, .option = "--csv"}); }),
             Catch::Contains("--csv") && Catch::Contains("exists: use --overwrite"));
  CHECK_NOTHROW(check_output(file, {.overwrite = true, .inputs = {}, .option = "-o"}));
  // An input is never an output, however it is spelled (another path to the same file, a link).
  fs::create_symlink(file, dir / "link.csv");
  CHECK_THAT(message([&] { check_output(dir / "link.csv", {.overwrite = true, .inputs = {dir / "." / "out.csv"}, .option = "-o"}); }),
             Catch::Contains("is an input of this command"));
}

TEST_CASE("WriteLock: a second writer is refused naming the holder; released on destruction") {
  const fs::path dir = fresh_dir("lock");
  const fs::path target = dir / "r.h5";
  {
    const WriteLock first(target);
    CHECK(fs::exists(WriteLock::lock_path(target)));
    const std::string refused = message([&] { WriteLock second(target); });
    CHECK_THAT(refused, Catch::Contains("is being written by pid " + std::to_string(getpid())) &&
                            Catch::Contains("theo_tests"));
  }
  CHECK_FALSE(fs::exists(WriteLock::lock_path(target)));
  CHECK_NOTHROW(WriteLock(target));
}

TEST_CASE("AtomicOutput: nothing at the target until commit; a failed writer leaves the old file") {
  const fs::path dir = fresh_dir("atomic");
  const fs::path target = dir / "table.csv";
  std::ofstream(target) << "old\n";
  {
    AtomicOutput out(target, {.overwrite = true, .inputs = {}, .option = "-o"});
    CHECK(out.temp_path() == dir / "table.theo-writing.csv");  // extension kept (matplotlib, h5py)
    write_text_file(out.temp_path(), "new\n", "test");
    CHECK(read(target) == "old\n");
    // No commit: as if the writer threw (disk full) or was killed before the rename.
  }
  CHECK(read(target) == "old\n");
  CHECK_FALSE(fs::exists(dir / "table.theo-writing.csv"));
  CHECK_FALSE(fs::exists(WriteLock::lock_path(target)));
  {
    AtomicOutput out(target, {.overwrite = true, .inputs = {}, .option = "-o"});
    write_text_file(out.temp_path(), "new\n", "test");
    out.commit();
  }
  CHECK(read(target) == "new\n");
  CHECK(fs::directory_iterator(dir) != fs::directory_iterator());
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);  // no temp, no lock
  // Without --overwrite a file that appeared after the check is not replaced.
  const fs::path late = dir / "late.csv";
  AtomicOutput out(late, {});
  write_text_file(out.temp_path(), "mine\n", "test");
  std::ofstream(late) << "theirs\n";
  CHECK_THAT(message([&] { out.commit(); }), Catch::Contains("use --overwrite"));
  CHECK(read(late) == "theirs\n");
}
