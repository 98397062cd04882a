#include "cargodyn/sph/kernel.hpp"

#include "cargodyn/core/error.hpp"

#include <fmt/core.h>
#include <fmt/format.h>

#include <cmath>

namespace cargodyn::sph {

namespace {

template <std::size_t I = 0>
bool make_by_keyword(std::string_view keyword, double h, Kernel& out) {
    if constexpr (I < std::variant_size_v<Kernel>) {
        using K = std::variant_alternative_t<I, Kernel>;
        if (keyword == K::keyword) {
            out = K(h);
            return true;
        }
        return make_by_keyword<I + 1>(keyword, h, out);
    }
    return false;
}

template <std::size_t... I>
std::vector<std::string_view> keywords(std::index_sequence<I...>) {
    return {std::variant_alternative_t<I, Kernel>::keyword...};
}

}  // namespace

std::vector<std::string_view> kernel_keywords() {
    return keywords(std::make_index_sequence<std::variant_size_v<Kernel>>{});
}

Kernel make_kernel(std::string_view keyword, double smoothing_length) {
    if (!(smoothing_length > 0.0) || !std::isfinite(smoothing_length))
        throw SimulationError(fmt::format(
            "SPH kernel: smoothing length must be positive and finite, found {}",
            smoothing_length));
    Kernel k = WendlandC2(smoothing_length);
    if (!make_by_keyword(keyword, smoothing_length, k))
        throw SimulationError(fmt::format("SPH kernel: unknown kernel '{}', expected one of: {}",
                                          keyword, fmt::join(kernel_keywords(), ", ")));
    return k;
}

}  // namespace cargodyn::sph
