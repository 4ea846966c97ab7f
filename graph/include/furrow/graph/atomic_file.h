#pragma once
// All-or-nothing file output: every file Furrow writes (rigs, glTF/GLB, OBJ, SVG, JSON, pose files)
// goes to a temporary file in the target's own folder and is renamed onto the target only once it
// is complete, so a failure (disk full, unwritable folder, a later file of the same command
// failing) never leaves a half-written or partial set of files behind.
//
// The temporary file keeps the target's extension (writers that dispatch on the extension, such
// as writeGltf's .glb / .gltf choice, see the same one) and is hidden: ".<name>.furrow-tmp-<pid>-<n><ext>".
// A replaced file keeps its permissions; a symbolic link as target is replaced by the new file
// (what it pointed to is left as it was). No fsync: the rename makes the file appear complete or not at all to other readers of
// the file system, which is what a crash of the writer needs; it does not survive a power loss.
//
// Threading: an AtomicFileSet belongs to one thread; separate sets may be used concurrently.

#include <filesystem>
#include <functional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace furrow::graph {

/// A group of output files committed together. stage() checks a target and returns the
/// temporary path to write it to; commit() renames every staged file onto its target. A set
/// destroyed (or failing) before commit() removes every temporary file it staged.
class AtomicFileSet {
 public:
  AtomicFileSet() = default;
  AtomicFileSet(const AtomicFileSet&) = delete;
  AtomicFileSet& operator=(const AtomicFileSet&) = delete;
  ~AtomicFileSet();

  /// Checks `target` up front and returns where to write it. Errors (FileError naming the
  /// target): the target is a directory ("is a directory") or an existing non-regular file such
  /// as /dev/full ("not a regular file": it cannot be replaced atomically), its folder does not
  /// exist or is not a folder, the temporary file cannot be created (unwritable folder), or the
  /// same target is staged twice.
  std::filesystem::path stage(const std::filesystem::path& target);

  /// Stages `target` and calls `writer` with the temporary path; a FileError the writer throws
  /// about the temporary file is rethrown naming `target` (the user never sees temporary names).
  void write(const std::filesystem::path& target, const std::function<void(const std::filesystem::path&)>& writer);

  /// Renames every staged file onto its target, in staging order. Each staged file must have been
  /// written (FileError naming the target if one is missing). On a failure the temporary files
  /// not yet renamed are removed and FileError names the target; targets renamed before it stay.
  /// (All checks that can fail are in stage() and in the writers, so a commit only fails when the
  /// file system changes under it.)
  void commit();

  /// Removes every temporary file not yet committed (what the destructor does).
  void discard() noexcept;

  const std::vector<std::filesystem::path>& targets() const { return targets_; }

 private:
  std::vector<std::filesystem::path> targets_, temporaries_;
  std::set<std::filesystem::path> canonical_;  // every staged target, to refuse one staged twice
};

/// The checks of AtomicFileSet::stage() without creating anything: lets a command refuse every
/// target of a long job (e.g. one OBJ per frame) before it starts. Errors as stage().
void checkWritableTarget(const std::filesystem::path& target);

/// Writes `bytes` to `path` atomically (a one-file AtomicFileSet). Errors: FileError naming
/// `path` (see stage(); "write failed" for a short write, e.g. a full disk).
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

/// Writes `bytes` to an already staged temporary path (what writers call with stage()'s result);
/// `target` only names the file in the error. Errors: FileError naming `target`.
void writeBytes(const std::filesystem::path& temporary, std::string_view bytes, const std::filesystem::path& target);

}  // namespace furrow::graph
