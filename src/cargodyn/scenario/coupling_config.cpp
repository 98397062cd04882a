#include "cargodyn/scenario/coupling_config.hpp"

#include "cargodyn/scenario/table_reader.hpp"

namespace cargodyn::scenario {

CouplingConfig read_coupling(const toml::table& top, const std::filesystem::path& file) {
    CouplingConfig c;
    const toml::node* node = top.get("coupling");
    if (!node) return c;
    TableReader root(top, file, "");
    auto r = *root.table("coupling");
    c.exchange_interval = r.number("exchange_interval", c.exchange_interval, Range::closed(1e-5, 0.1, "s"));
    c.transport = r.keyword("transport", "in_process", {"in_process", "tcp"}) == "tcp" ? Transport::tcp
                                                                                        : Transport::in_process;
    c.host = r.string("host", c.host);
    c.port = static_cast<int>(r.integer("port", c.port, 0, 65535));
    c.token = r.string("token", c.token);
    c.timeout = r.number("timeout", c.timeout, Range::closed(0.1, 3600.0, "s"));
    c.rigid_split = r.boolean("rigid_split", c.rigid_split);
    if (c.transport == Transport::tcp && c.port == 0)
        r.fail("port", "an integer in [1, 65535] for transport = \"tcp\"", "nothing");
    r.finish();
    return c;
}

}  // namespace cargodyn::scenario
