#pragma once
/// \file A non-owning reference to a callable, for work handed to a pass
/// without a template or an allocation.
#include <type_traits>
#include <utility>

namespace fdem {

template <class Signature>
class FunctionRef;

/// Refers to any callable with the signature R(Args...), which must outlive
/// the reference. Copying it is copying two pointers; calling it is one
/// indirect call. Unlike std::function it never allocates.
template <class R, class... Args>
class FunctionRef<R(Args...)> {
 public:
  template <class F, class = std::enable_if_t<!std::is_same_v<std::decay_t<F>, FunctionRef>>>
  FunctionRef(F&& f)  // NOLINT(google-explicit-constructor): a view, as std::string_view
      : callable_(const_cast<void*>(static_cast<const void*>(&f))),
        call_([](void* callable, Args... args) -> R {
          return (*static_cast<std::remove_reference_t<F>*>(callable))(
              std::forward<Args>(args)...);
        }) {}

  R operator()(Args... args) const { return call_(callable_, std::forward<Args>(args)...); }

 private:
  void* callable_;
  R (*call_)(void*, Args...);
};

}  // namespace fdem
