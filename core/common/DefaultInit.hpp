#pragma once
// An allocator whose value-less construction leaves a trivial element uninitialised: a vector
// resized only to be written in full (the coupling's weight arrays, refilled every fluid step)
// then skips the zero-filling pass, megabytes a step for a 10 000-grain bed.
#include <memory>
#include <type_traits>
#include <utility>

namespace bedshear {

template <class T, class A = std::allocator<T>>
class DefaultInit : public A {
  using Traits = std::allocator_traits<A>;

 public:
  template <class U>
  struct rebind {
    using other = DefaultInit<U, typename Traits::template rebind_alloc<U>>;
  };
  using A::A;
  DefaultInit() = default;
  // Implicit, as the standard allocators' converting constructors are.
  template <class U, class B>
  DefaultInit(const DefaultInit<U, B>& other) noexcept : A(other) {}

  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;  // default-, not value-initialised
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    Traits::construct(static_cast<A&>(*this), p, std::forward<Args>(args)...);
  }
};

}  // namespace bedshear
