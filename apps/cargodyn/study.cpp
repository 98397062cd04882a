// `cargodyn study`: the studies live in the Python package (python/cargodyn/study.py), which a
// Dask cluster's workers import too; the program hands the command line to it, finding the
// package in the build tree (python/ beside the program) or where it was installed.
#include "commands.hpp"

#include "cargodyn/core/error.hpp"

#include <fmt/core.h>

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace cargodyn::app {

int study(const StudyOptions& o, const CommonOptions& options) {
    std::error_code ec;
    const auto exe_dir = std::filesystem::read_symlink("/proc/self/exe", ec).parent_path();
    if (std::filesystem::is_regular_file(exe_dir / "python" / "cargodyn" / "__init__.py")) {
        std::string path = (exe_dir / "python").string();
        if (const char* old = std::getenv("PYTHONPATH"); old && *old) path += std::string(":") + old;
        setenv("PYTHONPATH", path.c_str(), 1);
    }
    const char* python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    std::vector<std::string> args = {python, "-m", "cargodyn.study", o.study.string(), "-o", o.out.string()};
    if (o.workers > 0) args.insert(args.end(), {"--workers", std::to_string(o.workers)});
    if (!o.scheduler.empty()) args.insert(args.end(), {"--scheduler", o.scheduler});
    if (o.retry_failed) args.push_back("--retry-failed");
    if (options.quiet) args.push_back("--quiet");
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::fflush(stdout);
    execvp(argv[0], argv.data());
    throw IoError(fmt::format("{}: cannot be started for `cargodyn study` ({}); the studies need Debian's "
                              "python3 (scripts/install-deps)",
                              python, std::strerror(errno)));
}

}  // namespace cargodyn::app
