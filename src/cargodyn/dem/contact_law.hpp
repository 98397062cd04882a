// The contact-law family: one std::variant of pair tables, one alternative per law. Adding a law
// is one new header plus one line in ContactLawTable (house-style B.6). The step visits the
// variant once and runs a loop templated on the concrete law.
#pragma once

#include "cargodyn/dem/hertz_mindlin.hpp"
#include "cargodyn/dem/linear_spring_dashpot.hpp"
#include "cargodyn/dem/material.hpp"

#include <string>
#include <variant>
#include <vector>

namespace cargodyn::dem {

/// The list of laws.
using ContactLawTable = std::variant<PairTable<LinearSpringDashpot::Pair>, PairTable<HertzMindlin::Pair>>;

/// Keywords of all laws, in variant order (for scenario messages).
std::vector<std::string> contact_law_keywords();
/// Pair table of the law named `keyword`; throws ScenarioError for an unknown one.
ContactLawTable make_contact_law(const std::string& keyword, const std::vector<Material>& materials);
/// Keyword of the law held.
std::string keyword_of(const ContactLawTable& law);

/// Maps a pair table type back to its law.
template <class Table>
struct LawOf;
template <>
struct LawOf<PairTable<LinearSpringDashpot::Pair>> {
    using type = LinearSpringDashpot;
};
template <>
struct LawOf<PairTable<HertzMindlin::Pair>> {
    using type = HertzMindlin;
};

}  // namespace cargodyn::dem
