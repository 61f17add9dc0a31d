// std::visit with one lambda per alternative: std::visit(Cases{[](const A&) {...}, [](const B&) {...}}, v).
#pragma once

namespace vj {

template <class... F>
struct Cases : F... {
  using F::operator()...;
};
template <class... F>
Cases(F...) -> Cases<F...>;

}  // namespace vj
