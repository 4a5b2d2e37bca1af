// The run-time choice of contact law (physics key contact_law): a std::variant of the law
// structs, resolved once per call of the engine's kernel (std::visit around pass A, never per
// pair), so each law runs its own fully inlined instantiation of the kernel.
// Adding a law (ARCHITECTURE.md "Adding things"): its struct (like hertz_spring.hpp), an
// alternative here, its name in io/key_table.cpp's contact_law choices and one instantiation
// line in spring_law_batch.cpp.
#pragma once
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

#include "yieldscale/contact/hertz_spring.hpp"
#include "yieldscale/contact/linear_spring.hpp"

namespace ys::contact {

using ContactLaw = std::variant<LinearSpring, HertzSpring>;

// The law named `name` (a Law::name) with stiffness K.
inline ContactLaw make_law(const std::string& name, double K) {
  ContactLaw out = LinearSpring{K};
  bool found = false;
  auto try_one = [&]<class L>(L) {
    if (!found && name == L::name) {
      out = L{K};
      found = true;
    }
  };
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (try_one(std::variant_alternative_t<I, ContactLaw>{K}), ...);
  }
  (std::make_index_sequence<std::variant_size_v<ContactLaw>>{});
  if (!found) throw std::invalid_argument("unknown contact law '" + name + "'");
  return out;
}

inline const char* law_name(const ContactLaw& law) {
  return std::visit([](const auto& l) { return std::decay_t<decltype(l)>::name; }, law);
}

}  // namespace ys::contact
