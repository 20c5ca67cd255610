#include "io/files/atomic_output.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <stdexcept>
#include <sstream>
#include <utility>

#include "engine/core/config_error.hpp"

namespace theo {

namespace {

namespace fs = std::filesystem;

/// 'path' for messages. Built by appending: GCC 12's -Wrestrict misfires on "'" + std::string
/// (a false positive of its inlined operator+, GCC bug 105329).
std::string quoted(const fs::path& p) {
  std::string text(1, '\'');
  text.append(p.native()).push_back('\'');
  return text;
}

/// "pid 123 on host (theo sweep s.toml -o r.h5) since 2026-12-15T08:00:00Z": who holds a lock.
std::string holder_text() {
  std::string command;
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  for (std::string word; std::getline(in, word, '\0');) command += (command.empty() ? "" : " ") + word;
  if (command.empty()) command = "theo";
  char host[256] = "unknown host";
  gethostname(host, sizeof host - 1);
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char since[32];
  std::strftime(since, sizeof since, "%Y-%m-%dT%H:%M:%SZ", &utc);
  std::ostringstream os;
  os << "pid " << getpid() << " on " << host << " (" << command << ") since " << since;
  return os.str();
}

std::string read_all(int fd) {
  std::string text;
  char buf[512];
  ssize_t n;
  while ((n = pread(fd, buf, sizeof buf, static_cast<off_t>(text.size()))) > 0) text.append(buf, std::size_t(n));
  while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) text.pop_back();
  return text;
}

std::string errno_text(int e) { return std::strerror(e); }

std::string this_host() {
  char host[256] = "";
  gethostname(host, sizeof host - 1);
  return host;
}

/// True when `target`'s lock file names a writer ("pid P on HOST ...", holder_text) that is still
/// running on this host. Reading the record and kill(P, 0) leave the lock alone (no flock probe,
/// which could make a starting writer fail); a writer on another host counts as running (its
/// process cannot be checked from here).
bool recorded_writer_running(const fs::path& target) {
  std::ifstream in(WriteLock::lock_path(target));
  std::string record;
  if (!std::getline(in, record)) return false;
  long pid = 0;
  char host[256] = "";
  if (std::sscanf(record.c_str(), "pid %ld on %255s", &pid, host) != 2 || pid <= 0) return false;
  if (host != this_host()) return true;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

}  // namespace

std::string temp_file_note(const fs::path& target) {
  const fs::path temp = AtomicOutput::temp_path_for(target);
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(temp, ec))) return "";
  if (recorded_writer_running(target)) {
    return quoted(temp) + " beside it is the unfinished copy of a write in progress (lock " +
           quoted(WriteLock::lock_path(target)) + ")";
  }
  return quoted(temp) + " beside it is an unfinished copy left by an interrupted write (killed, or the disk " +
         "was full); it is never a result: the next write of " + quoted(target.filename()) +
         " removes it, or delete it";
}

void fsync_path(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw ConfigError(path.string() + ": cannot open to sync: " + errno_text(errno));
  const int rc = ::fsync(fd);
  const int e = errno;
  ::close(fd);
  // Directories on some filesystems refuse fsync (EINVAL): their entries are then as durable as it gets.
  if (rc != 0 && e != EINVAL) throw ConfigError(path.string() + ": sync failed: " + errno_text(e));
}

void check_output(const fs::path& target, const OutputRule& rule) {
  const std::string what = rule.option + " " + quoted(target);
  if (target.empty()) throw ConfigError(rule.option + ": empty path");
  std::error_code ec;
  const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  const fs::file_status ds = fs::status(dir, ec);
  if (!fs::exists(ds)) throw ConfigError(what + ": directory " + quoted(dir) + " does not exist");
  if (!fs::is_directory(ds)) throw ConfigError(what + ": " + quoted(dir) + " is not a directory");
  const fs::file_status ts = fs::status(target, ec);
  if (fs::is_directory(ts)) throw ConfigError(what + ": is a directory");
  if (!fs::exists(ts)) return;
  for (const fs::path& in : rule.inputs) {
    if (!in.empty() && fs::equivalent(target, in, ec)) {
      throw ConfigError(what + ": is an input of this command (" + quoted(in) + "): choose another output path");
    }
  }
  if (!fs::is_regular_file(ts)) throw ConfigError(what + ": exists and is not a regular file");
  if (!rule.overwrite) {
    const std::string note = temp_file_note(target);
    throw ConfigError(what + ": exists: use --overwrite to replace it" + (note.empty() ? "" : "; " + note));
  }
}

fs::path WriteLock::lock_path(const fs::path& target) {
  fs::path p = target;
  p += ".lock";
  return p;
}

WriteLock::WriteLock(const fs::path& target) : lock_path_(lock_path(target)) {
  // open + flock, then make sure the file we locked is still the one at the path: a releasing
  // holder unlinks it, and a lock on an unlinked file would exclude nobody.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      throw ConfigError(target.string() + ": cannot create the lock file " + quoted(lock_path_) + ": " +
                        errno_text(errno));
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      const std::string holder = read_all(fd);
      ::close(fd);
      if (e == EWOULDBLOCK) {
        throw ConfigError(target.string() + ": is being written by " + (holder.empty() ? "another process" : holder) +
                          "; wait for it to finish or stop it (lock " + quoted(lock_path_) + ")");
      }
      throw ConfigError(target.string() + ": cannot lock " + quoted(lock_path_) + ": " + errno_text(e));
    }
    struct stat held{}, named{};
    if (::fstat(fd, &held) == 0 && ::stat(lock_path_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
        held.st_dev == named.st_dev) {
      const std::string me = holder_text() + "\n";
      // Without the note (disk full) the lock still holds; a refused writer then says "another process".
      if (::ftruncate(fd, 0) == 0) {
        const ssize_t written = ::pwrite(fd, me.data(), me.size(), 0);
        (void)written;
      }
      fd_ = fd;
      return;
    }
    ::close(fd);  // lost a race with a releasing holder: try the new file
  }
  throw ConfigError(target.string() + ": cannot lock " + quoted(lock_path_) + ": it keeps being replaced");
}

WriteLock::WriteLock(WriteLock&& other) noexcept
    : lock_path_(std::move(other.lock_path_)), fd_(std::exchange(other.fd_, -1)) {}

WriteLock::~WriteLock() {
  if (fd_ < 0) return;
  ::unlink(lock_path_.c_str());  // while still holding it: nobody can lock this inode after us
  ::close(fd_);
}

fs::path AtomicOutput::temp_path_for(const fs::path& target) {
  fs::path p = target;
  p.replace_filename(target.stem().string() + ".theo-writing" + target.extension().string());
  return p;
}

AtomicOutput::AtomicOutput(fs::path target, OutputRule rule)
    : target_(std::move(target)), temp_(temp_path_for(target_)), rule_(std::move(rule)) {
  check_output(target_, rule_);
  lock_.emplace(target_);
  remove_leftover_temp();
}

AtomicOutput::AtomicOutput(fs::path target, OutputRule rule, const WriteLock& held)
    : target_(std::move(target)), temp_(temp_path_for(target_)), rule_(std::move(rule)) {
  if (!held.locks(target_)) throw std::logic_error("AtomicOutput: the lock held is not the one of " + target_.string());
  check_output(target_, rule_);
  remove_leftover_temp();
}

void AtomicOutput::remove_leftover_temp() {
  // We hold the target's lock, so a temporary file here is no running writer's: it was left by an
  // interrupted one. Removed, and said so: the user may have wondered what it was.
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(temp_, ec)) || !fs::remove(temp_, ec)) return;
  std::fprintf(stderr, "theo: removed %s, an unfinished copy left by an interrupted write of %s\n",
               quoted(temp_).c_str(), quoted(target_).c_str());
}

AtomicOutput::~AtomicOutput() {
  if (committed_) return;
  std::error_code ec;
  fs::remove(temp_, ec);
}

void AtomicOutput::commit() {
  const std::string what = rule_.option + " " + quoted(target_);
  std::error_code ec;
  if (!fs::is_regular_file(temp_, ec)) throw ConfigError(what + ": nothing was written");
  fsync_path(temp_);
  if (rule_.overwrite) {
    if (std::rename(temp_.c_str(), target_.c_str()) != 0) {
      throw ConfigError(what + ": cannot rename " + quoted(temp_) + " into place: " + errno_text(errno));
    }
  } else if (::renameat2(AT_FDCWD, temp_.c_str(), AT_FDCWD, target_.c_str(), RENAME_NOREPLACE) != 0) {
    const int e = errno;
    if (e == EEXIST) throw ConfigError(what + ": was created by someone else meanwhile: use --overwrite to replace it");
    // Filesystems without RENAME_NOREPLACE: link fails if the target exists, as wanted.
    if ((e != EINVAL && e != ENOSYS) || ::link(temp_.c_str(), target_.c_str()) != 0) {
      throw ConfigError(what + ": cannot move " + quoted(temp_) + " into place: " + errno_text(errno == 0 ? e : errno));
    }
    ::unlink(temp_.c_str());
  }
  committed_ = true;
  const fs::path dir = target_.parent_path().empty() ? fs::path(".") : target_.parent_path();
  fsync_path(dir);
}

void write_text_file(const fs::path& path, std::string_view text, const std::string& what) {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw ConfigError(what + ": cannot open " + quoted(path) + " for writing");
  f.write(text.data(), static_cast<std::streamsize>(text.size()));
  f.close();
  if (!f) throw ConfigError(what + ": writing " + quoted(path) + " failed (disk full?)");
}

void write_text_atomically(const fs::path& target, std::string_view text, const OutputRule& rule) {
  AtomicOutput out(target, rule);
  write_text_file(out.temp_path(), text, rule.option + " " + quoted(target));
  out.commit();
}

}  // namespace theo
