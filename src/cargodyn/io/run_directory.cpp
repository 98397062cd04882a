// Write-then-rename result folders and files; see run_directory.hpp.

#include "cargodyn/io/run_directory.hpp"

#include "cargodyn/core/error.hpp"

#include <fmt/format.h>

#include <fstream>
#include <cerrno>
#include <csignal>
#include <fstream>
#include <unistd.h>

namespace cargodyn::io {
namespace {

namespace fs = std::filesystem;

/// `path` with `suffix` appended to its last component ("runs/a" -> "runs/a.tmp-12").
fs::path with_suffix(const fs::path& path, const std::string& suffix) {
    fs::path p = path;
    p += suffix;
    return p;
}

std::string pid_suffix(const char* kind) { return fmt::format(".{}-{}", kind, ::getpid()); }

/// The target without trailing separators, so "runs/a/" names the folder "runs/a".
fs::path normalised_target(const fs::path& target) {
    fs::path p = target.lexically_normal();
    if (!p.has_filename()) p = p.parent_path();
    if (p.empty() || p == "." || p == ".." || p.filename() == "..")
        throw IoError(fmt::format("{}: not a valid run directory name", target.string()));
    return p;
}

}  // namespace

RunDirectory::RunDirectory(fs::path target, bool overwrite)
    : target_(normalised_target(target)), overwrite_(overwrite) {
    temporary_ = with_suffix(target_, pid_suffix("tmp"));
    std::error_code ec;

    // fail before any work is done rather than at the end of a long run
    if (fs::exists(target_, ec) && !overwrite_)
        throw IoError(
            fmt::format("{}: the run directory already exists (choose another one, or "
                        "ask to overwrite it)",
                        target_.string()));
    remove_abandoned_temporaries();
    if (fs::exists(temporary_, ec))
        throw IoError(
            fmt::format("{}: the temporary run directory already exists (left by "
                        "another run with the same process id?); remove it",
                        temporary_.string()));

    if (target_.has_parent_path()) {
        fs::create_directories(target_.parent_path(), ec);
        if (ec)
            throw IoError(fmt::format("{}: cannot create the folder: {}",
                                      target_.parent_path().string(), ec.message()));
    }
    if (!fs::create_directory(temporary_, ec) || ec)
        throw IoError(fmt::format("{}: cannot create the temporary run directory: {}",
                                  temporary_.string(), ec ? ec.message() : "it exists"));
}

namespace {
/// Whether process `pid` may still write: it exists and is not a zombie (killed, not yet reaped
/// by its parent: a Dask nanny or a test that started it).
bool may_still_write(long pid) {
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) return false;
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string line;
    if (!std::getline(stat, line)) return true;  // no /proc: assume it runs
    const auto close = line.rfind(')');         // "pid (name) state ...": the name may hold spaces
    return close == std::string::npos || close + 2 >= line.size() || line[close + 2] != 'Z';
}
}  // namespace

void RunDirectory::remove_abandoned_temporaries() const {
    // "<target>.tmp-<pid>" of a run that was killed (SIGKILL, power loss): its process is gone,
    // so nothing will commit it; a live process's folder is another run's and is left alone
    const fs::path folder = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
    const std::string prefix = target_.filename().string() + ".tmp-";
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind(prefix, 0) != 0) continue;
        const std::string digits = name.substr(prefix.size());
        if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) continue;
        const long pid = std::stol(digits);
        if (pid == ::getpid() || may_still_write(pid)) continue;
        std::error_code remove_ec;
        fs::remove_all(entry.path(), remove_ec);
    }
}

RunDirectory::~RunDirectory() {
    if (committed_) return;
    std::error_code ec;
    fs::remove_all(temporary_, ec);
}

fs::path RunDirectory::path(const std::string& name) const {
    if (committed_)
        throw IoError(
            fmt::format("{}: the run directory is committed; '{}' can no longer be "
                        "written into it",
                        target_.string(), name));
    const fs::path relative = fs::path(name).lexically_normal();
    if (name.empty() || relative.is_absolute() || *relative.begin() == "..")
        throw IoError(fmt::format("{}: expected a file name inside the run directory, found '{}'",
                                  target_.string(), name));

    const fs::path p = temporary_ / relative;
    std::error_code ec;
    fs::create_directories(p.parent_path(), ec);
    if (ec)
        throw IoError(fmt::format("{}: cannot create the folder: {}", p.parent_path().string(),
                                  ec.message()));
    return p;
}

void RunDirectory::commit() {
    if (committed_) return;
    std::error_code ec;
    const bool target_exists = fs::exists(target_, ec);
    if (target_exists && !overwrite_)
        throw IoError(
            fmt::format("{}: the run directory appeared while the run was going; the "
                        "results are not moved there",
                        target_.string()));

    // move an old result aside, put the new one in place, then delete the old one
    fs::path old;
    if (target_exists) {
        old = with_suffix(target_, pid_suffix("old"));
        fs::remove_all(old, ec);
        fs::rename(target_, old, ec);
        if (ec)
            throw IoError(fmt::format("{}: cannot move the old run directory aside to {}: {}",
                                      target_.string(), old.string(), ec.message()));
    }
    fs::rename(temporary_, target_, ec);
    if (ec) {
        const std::string reason = ec.message();
        if (!old.empty()) fs::rename(old, target_, ec);
        throw IoError(fmt::format("{}: cannot rename the finished run directory {} to it: {}",
                                  target_.string(), temporary_.string(), reason));
    }
    committed_ = true;
    if (!old.empty()) fs::remove_all(old, ec);
}

void write_file_atomically(const fs::path& file, const std::function<void(std::ostream&)>& write) {
    const fs::path temporary = with_suffix(file, pid_suffix("tmp"));
    std::error_code ec;

    // a failed write leaves no temporary file behind
    struct RemoveOnFailure {
        const fs::path& path;
        bool done = false;
        ~RemoveOnFailure() {
            std::error_code ignored;
            if (!done) fs::remove(path, ignored);
        }
    } guard{temporary};

    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) throw IoError(fmt::format("{}: cannot create the file", temporary.string()));
        write(out);
        out.flush();
        if (!out) throw IoError(fmt::format("{}: writing the file failed", temporary.string()));
    }
    fs::rename(temporary, file, ec);
    if (ec)
        throw IoError(fmt::format("{}: cannot rename {} to it: {}", file.string(),
                                  temporary.string(), ec.message()));
    guard.done = true;
}

}  // namespace cargodyn::io
