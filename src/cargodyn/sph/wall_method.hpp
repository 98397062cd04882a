// The SPH wall methods a scenario can name (`wall = "..."` in [cargo.liquid]), each a leaf with
// its keyword and the declaration of its parameters (house-style B.6): the loader, check's
// description, the writer and the cache key walk this list. A method's stage code lives in
// SphStep (boundary particles take part in the pair loops, which is an algorithm, not a formula),
// so a new method is its leaf, one line here and its stage there.
#pragma once

#include "cargodyn/sph/boundary_particles.hpp"
#include "cargodyn/sph/penalty_wall.hpp"

#include <string>
#include <tuple>
#include <vector>

namespace cargodyn::sph {

template <class... Methods>
struct WallMethodList {
    /// Every method's parameters (the run's method reads its own).
    using ParameterSet = std::tuple<typename Methods::Parameters...>;
    /// Calls f.template operator()<Method>() for each method, in list order.
    template <class F>
    static void for_each(F&& f) {
        (f.template operator()<Methods>(), ...);
    }
};

using WallMethods = WallMethodList<BoundaryParticles, PenaltyWall>;

/// The keywords of the list, in order.
inline std::vector<std::string> wall_method_keywords() {
    std::vector<std::string> out;
    WallMethods::for_each([&]<class M>() { out.emplace_back(M::keyword); });
    return out;
}

/// Calls f.template operator()<Method>() for the method named `keyword`; false if none is.
template <class F>
bool with_wall_method(const std::string& keyword, F&& f) {
    bool found = false;
    WallMethods::for_each([&]<class M>() {
        if (!found && keyword == M::keyword) {
            found = true;
            f.template operator()<M>();
        }
    });
    return found;
}

/// Calls f(declaration, value) for each parameter of the wall method named `keyword`, read from
/// `set`.
template <class F>
void for_each_wall_parameter(const std::string& keyword, const WallMethods::ParameterSet& set,
                             F&& f) {
    with_wall_method(keyword, [&]<class Method>() {
        for_each_parameter(Method::parameters, std::get<typename Method::Parameters>(set), f);
    });
}

}  // namespace cargodyn::sph
