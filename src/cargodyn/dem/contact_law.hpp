// The contact-law family (house-style B.6, B.14). A law is whole in its leaf header: keyword,
// its own parameters with their declaration (`parameters`, read by the scenario loader), its
// pair table entry, the normal force, its time scale. ContactLaws is the one list; adding a law
// is a new leaf plus one line there. The step visits the table variant once and runs a loop
// templated on the concrete law.
#pragma once

#include "cargodyn/dem/hertz_mindlin.hpp"
#include "cargodyn/dem/hertz_sjkr.hpp"
#include "cargodyn/dem/linear_spring_dashpot.hpp"
#include "cargodyn/dem/material.hpp"

#include <string>
#include <tuple>
#include <variant>
#include <vector>

namespace cargodyn::dem {

template <class... Laws>
struct LawList {
    /// One pair table per run, of whichever law it uses.
    using Table = std::variant<PairTable<Laws>...>;
    /// Every law's own parameters, so that a material can be run with any law.
    using ParameterSet = std::tuple<typename Laws::Parameters...>;
    /// Calls f.template operator()<Law>() for each law, in list order.
    template <class F>
    static void for_each(F&& f) {
        (f.template operator()<Laws>(), ...);
    }
};

/// The contact laws a scenario can name.
using ContactLaws = LawList<LinearSpringDashpot, HertzMindlin, HertzSjkr>;

using ContactLawTable = ContactLaws::Table;

/// A granular material: what every law reads, and each law's own parameters (the run's law reads
/// its own; the others are carried unread).
struct Material : GrainProperties {
    ContactLaws::ParameterSet laws;

    template <class Law>
    typename Law::Parameters& parameters() {
        return std::get<typename Law::Parameters>(laws);
    }
    template <class Law>
    const typename Law::Parameters& parameters() const {
        return std::get<typename Law::Parameters>(laws);
    }
};

/// The pair entry of two materials, and of a material against the wall.
template <class Law>
typename Law::Pair make_pair(const Material& a, const Material& b) {
    return Law::make_pair(a, a.parameters<Law>(), b, b.parameters<Law>());
}
template <class Law>
typename Law::Pair make_wall_pair(const Material& a) {
    return Law::make_wall_pair(a, a.parameters<Law>());
}

/// The table of every pair of `materials` and of each against the wall.
template <class Law>
PairTable<Law> make_pair_table(const std::vector<Material>& materials) {
    PairTable<Law> t;
    t.materials = materials.size();
    const std::size_t n = materials.size() + 1;
    t.pairs.resize(n * n);
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = 0; b < n; ++b) {
            if (a < t.materials && b < t.materials)
                t.pairs[a * n + b] = make_pair<Law>(materials[a], materials[b]);
            else if (a < t.materials)
                t.pairs[a * n + b] = make_wall_pair<Law>(materials[a]);
            else if (b < t.materials)
                t.pairs[a * n + b] = make_wall_pair<Law>(materials[b]);
        }
    return t;
}

/// Keywords of all laws, in list order (for scenario messages).
std::vector<std::string> contact_law_keywords();
/// Pair table of the law named `keyword`; throws ScenarioError for an unknown one.
ContactLawTable make_contact_law(const std::string& keyword, const std::vector<Material>& materials);
/// Keyword of the law held.
std::string keyword_of(const ContactLawTable& law);

[[noreturn]] void throw_unknown_contact_law(const std::string& keyword);

/// Calls f.template operator()<Law>() for the law named `keyword`; throws ScenarioError listing
/// the known keywords for an unknown one.
template <class F>
void with_contact_law(const std::string& keyword, F&& f) {
    bool found = false;
    ContactLaws::for_each([&]<class Law>() {
        if (!found && keyword == Law::keyword) {
            found = true;
            f.template operator()<Law>();
        }
    });
    if (!found) throw_unknown_contact_law(keyword);
}

/// Calls f(declaration, value) for each parameter of the law named `keyword`, read from `set`.
template <class F>
void for_each_law_parameter(const std::string& keyword, const ContactLaws::ParameterSet& set,
                            F&& f) {
    with_contact_law(keyword, [&]<class Law>() {
        for_each_parameter(Law::parameters, std::get<typename Law::Parameters>(set), f);
    });
}

}  // namespace cargodyn::dem
