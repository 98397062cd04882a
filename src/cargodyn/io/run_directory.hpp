// A run's result folder, written under a temporary name next to the target and renamed into
// place when the run is complete, so a failed run never leaves a partial result folder
// (architecture.md, "Runs write into a temporary directory and rename it when done").
#pragma once

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>

namespace cargodyn::io {

/// Owns `<target>.tmp-<pid>` until commit() renames it to `<target>`.
///
/// Design note: with `overwrite`, commit() moves the old target aside to `<target>.old-<pid>`,
/// renames the new folder into place and only then deletes the old one; if the second rename
/// fails the old folder is put back. The target is thus never missing for longer than between
/// two renames, and never half-written. Linux's renameat2(RENAME_EXCHANGE) would close that gap
/// but is not portable.
class RunDirectory {
  public:
    /// Create the temporary folder (and the target's parent folders), first removing the
    /// temporary folders of the same target whose process is gone or a zombie (a run killed
    /// outright leaves its `<target>.tmp-<pid>`). Throws IoError when the target exists and `overwrite` is
    /// false, or when the temporary folder cannot be created.
    explicit RunDirectory(std::filesystem::path target, bool overwrite = false);
    /// Removes the temporary folder and everything in it unless commit() succeeded.
    ~RunDirectory();

    RunDirectory(const RunDirectory&) = delete;
    RunDirectory& operator=(const RunDirectory&) = delete;

    /// Where `name` (a relative path such as "timeseries.csv" or "particles/frame_0001.vtp")
    /// lives now, in the temporary folder; its parent folders are created. Throws IoError for an
    /// absolute name, one that leaves the folder (".."), or after commit().
    std::filesystem::path path(const std::string& name) const;

    /// Rename the temporary folder to the target (replacing it when `overwrite` was given).
    /// Throws IoError naming both paths; the temporary folder is then still removed on
    /// destruction.
    void commit();

    bool committed() const { return committed_; }
    const std::filesystem::path& target() const { return target_; }
    const std::filesystem::path& temporary() const { return temporary_; }

  private:
    void remove_abandoned_temporaries() const;

    std::filesystem::path target_;
    std::filesystem::path temporary_;
    bool overwrite_;
    bool committed_ = false;
};

/// Write a file by calling `write` on a binary stream to `<file>.tmp-<pid>`, then renaming it
/// to `file`, so readers never see a half-written file. Throws IoError naming the file when it
/// cannot be created, written or renamed; the temporary file is removed on any failure.
void write_file_atomically(const std::filesystem::path& file,
                           const std::function<void(std::ostream&)>& write);

}  // namespace cargodyn::io
