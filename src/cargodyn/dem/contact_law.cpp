#include "cargodyn/dem/contact_law.hpp"

#include "cargodyn/core/error.hpp"

#include <fmt/format.h>

namespace cargodyn::dem {

std::vector<std::string> contact_law_keywords() {
    std::vector<std::string> out;
    ContactLaws::for_each([&]<class Law>() { out.emplace_back(Law::keyword); });
    return out;
}

void throw_unknown_contact_law(const std::string& keyword) {
    throw ScenarioError(fmt::format("unknown contact law '{}'; known: {}", keyword,
                                    fmt::join(contact_law_keywords(), ", ")));
}

ContactLawTable make_contact_law(const std::string& keyword, const std::vector<Material>& materials) {
    ContactLawTable table;
    with_contact_law(keyword, [&]<class Law>() { table = make_pair_table<Law>(materials); });
    return table;
}

std::string keyword_of(const ContactLawTable& law) {
    return std::visit([](const auto& t) { return std::string(std::decay_t<decltype(t)>::law::keyword); }, law);
}

}  // namespace cargodyn::dem
