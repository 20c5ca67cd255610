#pragma once
/// The one rule for every THEO command that writes a file (fly -o/--csv, sweep, filter, export,
/// surface, intersect, plot, budget, optimize):
///
///   1. check first (`check_output`): the target's directory exists, the target is not a
///      directory, not a file the command reads (compared by std::filesystem::equivalent, so
///      links and `./x` spellings count), and not an existing file unless `--overwrite` was given;
///   2. lock (`WriteLock`): one writer per target, across processes and hosts sharing the
///      directory; a second writer is refused with a message naming the holder (pid, host,
///      command, start time);
///   3. write beside, then rename (`AtomicOutput`): the content goes to a temporary file in the
///      target's directory, is fsynced, and is renamed into place only when complete (then the
///      directory is fsynced). A kill, a full disk or an error at any instant leaves either the old
///      file or the new one at the target, never a mixture. The temporary file of a killed run
///      is removed by the next writer of the same target, which says so on stderr; until then a
///      refusal to replace the target ("exists: use --overwrite") names it (temp_file_note).
///
/// Typical use (the writer needs only a path, so HDF5, CSV and plot scripts all fit):
///
///   AtomicOutput out(path, {.overwrite = a.overwrite, .inputs = {a.study}, .option = "-o"});
///   write_something(out.temp_path());   // any writer; throws on failure -> temp file removed
///   out.commit();                       // fsync, rename into place, fsync the directory
///
/// Not for files updated in place while others read them (the live sweep file): those take a
/// WriteLock and follow their own journaled rules (io/results/sweep_file.hpp).
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace theo {

/// What a command may do to its output path.
struct OutputRule {
  bool overwrite = false;                     ///< `--overwrite` given: an existing file may be replaced
  std::vector<std::filesystem::path> inputs;  ///< files the command reads: never written
  std::string option = "output";              ///< the option naming the path ("-o", "--csv"): for messages
};

/// Throws ConfigError unless `target` may be written under `rule` (see the rule above, step 1).
/// No side effects: commands call it for every output before any long work.
void check_output(const std::filesystem::path& target, const OutputRule& rule);

/// What the temporary file beside `target` (AtomicOutput::temp_path_for) is, for messages: ""
/// when there is none; the copy of a write in progress when the writer recorded in the lock file
/// still runs; else an unfinished copy left by an interrupted write, which the next write of
/// `target` removes. No side effects.
std::string temp_file_note(const std::filesystem::path& target);

/// Exclusive advisory lock for writing `target`, held from construction to destruction: flock on
/// the sidecar file "<target>.lock", which records the holder. The kernel releases it when the
/// holder dies (kill -9 included), so a stale lock file never blocks; the file is removed on
/// release. Throws ConfigError "<target>: is being written by pid P on HOST (COMMAND) since T"
/// when another process holds it.
class WriteLock {
 public:
  explicit WriteLock(const std::filesystem::path& target);
  WriteLock(WriteLock&& other) noexcept;
  WriteLock& operator=(WriteLock&&) = delete;
  WriteLock(const WriteLock&) = delete;
  ~WriteLock();
  /// The lock file of `target` ("<target>.lock").
  static std::filesystem::path lock_path(const std::filesystem::path& target);
  /// True if this lock is the one of `target`.
  bool locks(const std::filesystem::path& target) const { return lock_path(target) == lock_path_; }

 private:
  std::filesystem::path lock_path_;
  int fd_ = -1;
};

/// A file written beside its target and renamed into place when complete (the rule, steps 1-3).
class AtomicOutput {
 public:
  /// Checks `target` against `rule`, takes its WriteLock and removes a temporary file left by an
  /// interrupted writer (noting it on stderr).
  AtomicOutput(std::filesystem::path target, OutputRule rule);
  /// The same for a command that already holds `held`, the WriteLock of `target` (a sweep that
  /// locked its results file for the whole run and now writes its completed version).
  AtomicOutput(std::filesystem::path target, OutputRule rule, const WriteLock& held);
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  /// Removes the temporary file unless committed.
  ~AtomicOutput();

  /// Where the writer writes: "<dir>/<stem>.theo-writing<ext>" (the extension is kept, so tools
  /// that choose a format by extension, e.g. matplotlib, still work).
  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }
  /// The writer has closed the temporary file: fsync it, rename it onto the target (without
  /// replacing a file that appeared meanwhile unless rule.overwrite), fsync the directory.
  /// Throws ConfigError (e.g. "disk full") with the target unchanged.
  void commit();

  /// The temporary path AtomicOutput uses for `target`.
  static std::filesystem::path temp_path_for(const std::filesystem::path& target);

 private:
  std::filesystem::path target_, temp_;
  OutputRule rule_;
  /// Called with the lock held: any temporary file is a killed writer's; removes it, says so.
  void remove_leftover_temp();

  std::optional<WriteLock> lock_;  ///< empty when the caller holds the lock
  bool committed_ = false;
};

/// Writes `text` to `path` (a temporary path of an AtomicOutput); throws ConfigError naming
/// `what` if it cannot (e.g. disk full).
void write_text_file(const std::filesystem::path& path, std::string_view text, const std::string& what);

/// Writes `text` to `target` by the rule (for CSV and other small text outputs).
void write_text_atomically(const std::filesystem::path& target, std::string_view text, const OutputRule& rule);

/// fsyncs `path` (a closed file or a directory); throws ConfigError naming it on failure.
void fsync_path(const std::filesystem::path& path);

}  // namespace theo
