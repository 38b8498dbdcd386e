// SPDX-License-Identifier: GPL-3.0-or-later
// Files on disk. POSIX calls rather than iostreams so every failure reports its errno, and so
// the kind of file (regular, FIFO, device, ...) is known before anything is read or replaced.
#include "dualcrane/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>

#include "dualcrane/messages.hpp"
#include "dualcrane/params.hpp"

namespace dualcrane {
namespace {

namespace fs = std::filesystem;

std::string errno_text(int err) {
  return std::strerror(err);
}

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "a special file";
}

// Paths are echoed nearly whole (they are what the user must find), but bounded all the same.
// Built by appending: GCC 12 reports a false -Wrestrict for "\"" + std::string.
std::string quoted(const std::string& path) {
  std::string q = "\"";
  q.append(clipped(path, 1024)).append("\"");
  return q;
}

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }
  int close() {
    const int rc = ::close(fd_);
    fd_ = -1;
    return rc;
  }

 private:
  int fd_;
};

// Closes the descriptor and removes the temporary file unless released, so every early exit
// (including exceptions) leaves only the old file behind.
class TempFile {
 public:
  TempFile(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!path_.empty()) ::unlink(path_.c_str());
  }
  int fd() const { return fd_; }
  const std::string& path() const { return path_; }
  int close() {
    const int rc = ::close(fd_);
    fd_ = -1;
    return rc;
  }
  void release() { path_.clear(); }

 private:
  int fd_;
  std::string path_;
};

// What an output path turned out to be.
struct Target {
  std::string path;  // symbolic links resolved
  bool exists = false;
  mode_t mode = 0;  // permission bits of the existing file
};

class OutputChecker {
 public:
  OutputChecker(const std::string& path, const OutputFile& o) : path_(path), o_(o) {}

  [[noreturn]] void refuse(const std::string& problem, const std::string& allowed) const {
    throw InputError(
        o_.field, o_.field + " = " + quoted(path_) + " " + problem + " (allowed: " + allowed + ")");
  }
  [[noreturn]] void cannot(const std::string& step, int err) const {
    throw InputError(o_.field, o_.field + " = " + quoted(path_) + " cannot be written: " + step +
                                   ": " + errno_text(err));
  }

  // `probe`: also create (and remove) a file in the target's directory, the one sure test
  // that the write will be allowed there (permissions, a read-only or special file system).
  Target check(bool probe) const {
    if (path_.empty()) refuse("is empty", "a file name");
    Target t;
    t.path = path_;
    struct stat st {};
    if (::lstat(path_.c_str(), &st) != 0) {
      if (errno != ENOENT) cannot("looking it up", errno);
    } else {
      if (S_ISLNK(st.st_mode)) {
        // Written through: the link stays and the file it names gets the new contents.
        std::unique_ptr<char, decltype(&std::free)> real(::realpath(path_.c_str(), nullptr),
                                                         &std::free);
        if (!real) cannot("following the symbolic link", errno);
        t.path = real.get();
        if (::stat(t.path.c_str(), &st) != 0) cannot("following the symbolic link", errno);
      }
      if (!S_ISREG(st.st_mode))
        refuse(std::string("is ") + kind_of(st.st_mode), "a new file or an existing regular file");
      t.exists = true;
      t.mode = st.st_mode & 07777;
      for (const auto& in : o_.inputs) {
        struct stat is {};
        if (!in.empty() && ::stat(in.c_str(), &is) == 0 && is.st_dev == st.st_dev &&
            is.st_ino == st.st_ino)
          refuse("is the input file " + quoted(in) + ", which would be overwritten",
                 "another file");
      }
    }
    if (!t.exists) {
      if (fs::path(t.path).filename().empty()) refuse("is not a file name", "a file name");
      const std::string dir = directory(t.path);
      struct stat ds {};
      if (::stat(dir.c_str(), &ds) != 0) cannot("its directory " + quoted(dir), errno);
      if (!S_ISDIR(ds.st_mode)) cannot("its directory " + quoted(dir), ENOTDIR);
    }
    if (probe) {
      const std::string dir = directory(t.path);
      std::string name = (fs::path(dir) / ".dualcrane-probe-XXXXXX").string();
      const int fd = ::mkstemp(name.data());
      if (fd < 0) cannot("creating a file in " + quoted(dir), errno);
      ::close(fd);
      ::unlink(name.c_str());
    }
    return t;
  }

  static std::string directory(const std::string& path) {
    const fs::path p(path);
    return p.has_parent_path() ? p.parent_path().string() : std::string(".");
  }

 private:
  const std::string& path_;
  const OutputFile& o_;
};

}  // namespace

std::string read_regular_file(const std::string& path, std::size_t max_bytes,
                              const std::string& field, const std::string& what) {
  const auto fail = [&](const std::string& why) {
    throw InputError(field, "cannot read " + what + " " + quoted(path) + ": " + why);
  };
  const auto not_regular = [&](mode_t mode) {
    fail(std::string("it is ") + kind_of(mode) + ", not a regular file");
  };
  // Refused before opening where possible: opening a device can have effects of its own.
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) not_regular(st.st_mode);
  // O_NONBLOCK: should the path become a FIFO meanwhile, open() must not wait for a writer.
  Fd fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) fail(errno_text(errno));
  if (::fstat(fd.get(), &st) != 0) fail(errno_text(errno));
  if (!S_ISREG(st.st_mode)) not_regular(st.st_mode);
  const auto too_large = [&](const std::string& size) {
    fail("it is " + size + ", more than the " + std::to_string(max_bytes) + " bytes a " + what +
         " may have");
  };
  if (st.st_size < 0 || static_cast<unsigned long long>(st.st_size) > max_bytes)
    too_large(std::to_string(st.st_size) + " bytes");

  std::string text;
  text.reserve(static_cast<std::size_t>(st.st_size));
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd.get(), buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(errno_text(errno));
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    if (text.size() > max_bytes) too_large("growing past that");
  }
  return text;
}

void check_output_file(const std::string& path, const OutputFile& o) {
  OutputChecker(path, o).check(true);
}

void write_file_atomically(const std::string& path, const std::string& contents,
                           const OutputFile& o) {
  const OutputChecker checker(path, o);
  const Target target = checker.check(false);
  const fs::path resolved(target.path);
  const std::string dir = OutputChecker::directory(target.path);

  // Same directory as the target: rename() is atomic only within one file system.
  // Built by appending: GCC 12 reports a false -Wrestrict for "." + std::string here.
  std::string leaf = ".";
  leaf.append(resolved.filename().string()).append(".tmp-XXXXXX");
  std::string name = (fs::path(dir) / leaf).string();
  const int fd = ::mkstemp(name.data());
  if (fd < 0) checker.cannot("creating a temporary file in " + quoted(dir), errno);
  TempFile tmp(fd, name);

  // Keep an existing file's permissions; mkstemp's 0600 would otherwise replace them.
  if (::fchmod(tmp.fd(), target.exists ? target.mode : 0644) != 0)
    checker.cannot("setting permissions", errno);

  const char* p = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(tmp.fd(), p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      checker.cannot("writing", errno);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(tmp.fd()) != 0) checker.cannot("flushing to disk", errno);
  if (tmp.close() != 0) checker.cannot("closing", errno);
  // The target may have changed while the contents were written: check it once more.
  if (checker.check(false).path != target.path)
    checker.cannot("following the symbolic link", ESTALE);
  if (::rename(tmp.path().c_str(), target.path.c_str()) != 0)
    checker.cannot("replacing the file", errno);
  tmp.release();

  // Persist the rename itself; the data is already safe, so a failure here is not reported.
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace dualcrane
