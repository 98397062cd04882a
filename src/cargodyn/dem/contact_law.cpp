#include "cargodyn/dem/contact_law.hpp"

#include "cargodyn/core/error.hpp"

namespace cargodyn::dem {

namespace {
template <std::size_t I = 0>
void collect(std::vector<std::string>& out) {
    if constexpr (I < std::variant_size_v<ContactLawTable>) {
        using Law = typename LawOf<std::variant_alternative_t<I, ContactLawTable>>::type;
        out.emplace_back(Law::keyword);
        collect<I + 1>(out);
    }
}
template <std::size_t I = 0>
ContactLawTable make(const std::string& keyword, const std::vector<Material>& materials) {
    if constexpr (I < std::variant_size_v<ContactLawTable>) {
        using Law = typename LawOf<std::variant_alternative_t<I, ContactLawTable>>::type;
        if (keyword == Law::keyword) return make_pair_table<Law>(materials);
        return make<I + 1>(keyword, materials);
    } else {
        throw ScenarioError("unknown contact law '" + keyword + "'");
    }
}
}  // namespace

std::vector<std::string> contact_law_keywords() {
    std::vector<std::string> out;
    collect(out);
    return out;
}

ContactLawTable make_contact_law(const std::string& keyword, const std::vector<Material>& materials) {
    return make(keyword, materials);
}

std::string keyword_of(const ContactLawTable& law) {
    return std::visit([](const auto& t) { return std::string(LawOf<std::decay_t<decltype(t)>>::type::keyword); }, law);
}

}  // namespace cargodyn::dem
