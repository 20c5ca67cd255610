/// io/atomic_output: the output rule (check_output), the writer lock and write-beside-then-rename.
#include <catch2/catch.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "engine/core/config_error.hpp"
#include "io/files/atomic_output.hpp"

namespace fs = std::filesystem;
using theo::ConfigError;
using namespace theo;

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

/// What `f` writes to stderr (fd 2, where AtomicOutput notes a removed leftover).
std::string captured_stderr(const std::function<void()>& f) {
  std::fflush(stderr);
  const int saved = dup(2);
  std::FILE* capture = std::tmpfile();
  dup2(fileno(capture), 2);
  f();
  std::fflush(stderr);
  dup2(saved, 2);
  close(saved);
  std::rewind(capture);
  std::string text;
  for (int c; (c = std::fgetc(capture)) != EOF;) text += char(c);
  std::fclose(capture);
  return text;
}

/// A pid that no process has: a child that has exited and been reaped.
long dead_pid() {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  return child;
}

/// 'path', as the messages quote it (appended: "'" + std::string trips GCC 12's -Wrestrict, bug 105329).
std::string quoted(const fs::path& p) {
  std::string text(1, '\'');
  text.append(p.string()).push_back('\'');
  return text;
}

std::string host_name() {
  char host[256] = "";
  gethostname(host, sizeof host - 1);
  return host;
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

TEST_CASE("a temporary file left by an interrupted writer: named by the refusal, removed with a note") {
  const fs::path dir = fresh_dir("leftover");
  const fs::path target = dir / "r.csv";
  const fs::path temp = AtomicOutput::temp_path_for(target);
  std::ofstream(target) << "old\n";
  const auto refusal = [&] { return message([&] { check_output(target, {.overwrite = false, .inputs = {}, .option = "--csv"}); }); };
  CHECK(temp_file_note(target).empty());
  CHECK_THAT(refusal(), !Catch::Contains("beside it"));

  std::ofstream(temp) << "half a ta";
  const std::string interrupted = quoted(temp) + " beside it is an unfinished copy left by an interrupted write";
  // No lock record (the writer was killed before it wrote one, or it was removed).
  CHECK_THAT(refusal(), Catch::Contains("exists: use --overwrite") && Catch::Contains(interrupted) &&
                            Catch::Contains("the next write of 'r.csv' removes it"));
  // A killed writer's lock record names a process that no longer runs.
  std::ofstream(WriteLock::lock_path(target)) << "pid " << dead_pid() << " on " << host_name()
                                               << " (theo export x.h5 --csv r.csv) since 2026-12-15T09:00:00Z\n";
  CHECK_THAT(refusal(), Catch::Contains(interrupted));
  {
    // A running writer (this process holds the lock and recorded itself): its work in progress.
    const WriteLock running(target);
    CHECK_THAT(refusal(), Catch::Contains("beside it is the unfinished copy of a write in progress"));
    CHECK(fs::exists(temp));  // nothing is removed while someone writes
  }
  // The next writer of the target removes it, says so, and writes as usual.
  const std::string note = captured_stderr([&] {
    AtomicOutput out(target, {.overwrite = true, .inputs = {}, .option = "--csv"});
    CHECK_FALSE(fs::exists(temp));
    write_text_file(out.temp_path(), "new\n", "test");
    out.commit();
  });
  CHECK(note == "theo: removed " + quoted(temp) + ", an unfinished copy left by an interrupted write of " +
                    quoted(target) + "\n");
  CHECK(read(target) == "new\n");
  CHECK(captured_stderr([&] { AtomicOutput again(target, {.overwrite = true, .inputs = {}, .option = "--csv"}); }).empty());
}
