// The look-up every registry of the core makes (forms, Annex B tables,
// errata, a derivation's cells, the paper's tables): the first element whose
// key member equals a key, or nullptr.
//
//     const FormSpec* form = findBy(forms(), &FormSpec::id, "throw-searle");
#pragma once

#include <algorithm>
#include <memory>
#include <ranges>
#include <string_view>

namespace crashspeed {

template <std::ranges::forward_range Items, class Member>
const std::ranges::range_value_t<Items>* findBy(const Items& items, Member key, std::string_view value) {
    const auto it = std::ranges::find_if(items, [value](std::string_view k) { return k == value; }, key);
    return it == std::ranges::end(items) ? nullptr : std::addressof(*it);
}

} // namespace crashspeed
