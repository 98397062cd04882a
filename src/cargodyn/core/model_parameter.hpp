// A number a model reads from its scenario table, declared in the model's own header next to
// the model (house-style B.6, B.14: a model is whole in its leaf, as LAMMPS' granular sub-models
// declare their coefficients). The scenario reader, `cargodyn check`'s description and the
// settled-state fingerprint walk these declarations, so a new model's parameters need no line
// anywhere else.
#pragma once

#include <array>
#include <cstddef>

namespace cargodyn {

/// One parameter of a model's parameter struct `P`: its key in the scenario, the member it fills,
/// its unit and its allowed interval. An optional one defaults to the member's initial value.
template <class P>
struct NumberParameter {
    const char* key;
    double P::*member;
    const char* unit = "";
    double min = 0.0;
    double max = 1e300;
    bool min_open = true;   ///< the value must be > min (not >=)
    bool max_open = false;  ///< the value must be < max
    bool required = false;
};

/// Calls f(declaration, value) for each parameter `declared` of `p`, in declaration order.
template <class P, std::size_t N, class F>
void for_each_parameter(const std::array<NumberParameter<P>, N>& declared, const P& p, F&& f) {
    for (const NumberParameter<P>& d : declared) f(d, p.*d.member);
}

}  // namespace cargodyn
