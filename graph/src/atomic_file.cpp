#include "furrow/graph/atomic_file.h"

#include "furrow/graph/errors.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include <fcntl.h>
#include <unistd.h>

namespace furrow::graph {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void fail(const fs::path& target, const std::string& why) { throw FileError(target.string(), why); }

std::string systemError() { return std::strerror(errno); }

// The folder a relative file name without a folder lives in is the current one.
fs::path folderOf(const fs::path& target) { return target.has_parent_path() ? target.parent_path() : fs::path("."); }

void checkTarget(const fs::path& target) {
  if (target.empty() || !target.has_filename()) fail(target, "not a file name");
  std::error_code ec;
  const auto status = fs::status(target, ec);
  if (fs::is_directory(status)) fail(target, "is a directory");
  if (fs::exists(status) && !fs::is_regular_file(status))
    fail(target, "not a regular file (a device or pipe cannot be replaced atomically)");
  const fs::path folder = folderOf(target);
  const auto folder_status = fs::status(folder, ec);
  if (!fs::exists(folder_status)) fail(target, "cannot write: the folder " + folder.string() + " does not exist");
  if (!fs::is_directory(folder_status)) fail(target, "cannot write: " + folder.string() + " is not a folder");
}

// Creates a new, empty temporary file beside `target` (O_EXCL: never an existing file).
fs::path createTemporary(const fs::path& target) {
  static std::atomic<unsigned long> counter{0};
  const fs::path folder = folderOf(target);
  const std::string name = "." + target.stem().string() + ".furrow-tmp-" + std::to_string(::getpid()) + "-";
  for (int attempt = 0; attempt < 100; ++attempt) {
    const fs::path candidate = folder / (name + std::to_string(counter++) + target.extension().string());
    const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd >= 0) {
      ::close(fd);
      return candidate;
    }
    if (errno != EEXIST) fail(target, "cannot write (" + systemError() + ")");
  }
  fail(target, "cannot create a temporary file beside it");
}

}  // namespace

void checkWritableTarget(const fs::path& target) { checkTarget(target); }

AtomicFileSet::~AtomicFileSet() { discard(); }

fs::path AtomicFileSet::stage(const fs::path& target) {
  checkTarget(target);
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(target, ec);
  if (!canonical_.insert(ec ? target.lexically_normal() : canonical).second) fail(target, "is written twice by the same command");
  temporaries_.push_back(createTemporary(target));
  targets_.push_back(target);
  // A replaced file keeps its permissions (the temporary has the default ones).
  if (const auto status = fs::status(target, ec); !ec && fs::is_regular_file(status))
    fs::permissions(temporaries_.back(), status.permissions(), ec);
  return temporaries_.back();
}

void AtomicFileSet::write(const fs::path& target, const std::function<void(const fs::path&)>& writer) {
  const fs::path temporary = stage(target);
  try {
    writer(temporary);
  } catch (const FileError& e) {
    if (e.path() != temporary.string()) throw;
    const std::string what = e.what();
    fail(target, what.substr(std::min(what.size(), e.path().size() + 2)));  // "<temporary>: " dropped
  }
}

void AtomicFileSet::commit() {
  for (size_t i = 0; i < temporaries_.size(); ++i) {
    std::error_code ec;
    if (!fs::is_regular_file(temporaries_[i], ec)) {
      const fs::path target = targets_[i];
      discard();
      fail(target, "was not written (its temporary file is gone)");
    }
    fs::rename(temporaries_[i], targets_[i], ec);
    if (ec) {
      const fs::path target = targets_[i];
      temporaries_.erase(temporaries_.begin(), temporaries_.begin() + static_cast<std::ptrdiff_t>(i));
      targets_.erase(targets_.begin(), targets_.begin() + static_cast<std::ptrdiff_t>(i));
      discard();
      fail(target, "cannot replace the file (" + ec.message() + ")");
    }
  }
  temporaries_.clear();
}

void AtomicFileSet::discard() noexcept {
  for (const auto& t : temporaries_) {
    std::error_code ec;
    fs::remove(t, ec);
  }
  temporaries_.clear();
}

void writeBytes(const fs::path& temporary, std::string_view bytes, const fs::path& target) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> out(std::fopen(temporary.c_str(), "wb"), &std::fclose);
  if (!out) fail(target, "cannot write (" + systemError() + ")");
  if (std::fwrite(bytes.data(), 1, bytes.size(), out.get()) != bytes.size() || std::fflush(out.get()) != 0)
    fail(target, "write failed (" + systemError() + ")");
  if (std::fclose(out.release()) != 0) fail(target, "write failed (" + systemError() + ")");
}

void writeFileAtomically(const fs::path& path, std::string_view bytes) {
  AtomicFileSet files;
  writeBytes(files.stage(path), bytes, path);
  files.commit();
}

}  // namespace furrow::graph
