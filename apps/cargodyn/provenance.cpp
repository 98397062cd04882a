#include "provenance.hpp"

#include <fmt/core.h>

#include <unistd.h>

namespace cargodyn::app {

namespace {
std::string host_name() {
    char name[256] = {};
    return gethostname(name, sizeof name - 1) == 0 ? std::string(name) : std::string("unknown");
}
}  // namespace

std::string version_line() { return fmt::format("cargodyn {} (commit {})", version(), commit()); }

io::JsonValue provenance(int threads) {
    io::JsonValue o = io::JsonValue::object();
    o["version"] = version();
    o["commit"] = commit();
    o["host"] = host_name();
    o["threads"] = threads;
    return o;
}

std::string provenance_json(int threads) {
    return fmt::format("{{\"version\": \"{}\", \"commit\": \"{}\", \"host\": \"{}\", \"threads\": {}}}", version(),
                       commit(), host_name(), threads);
}

}  // namespace cargodyn::app
