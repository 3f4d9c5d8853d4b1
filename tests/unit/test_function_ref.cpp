// The allocation-free callable reference (core/function_ref.hpp): it calls
// what it refers to, with its arguments and its result, and sees the
// callable's state as it is at the call, not as it was when referred to.
#include <gtest/gtest.h>

#include "fdem/core/function_ref.hpp"

namespace fdem {
namespace {

int twice(FunctionRef<int(int)> f, int x) { return f(f(x)); }

TEST(FunctionRef, CallsTheCallableWithItsArgumentsAndResult) {
  EXPECT_EQ(twice([](int x) { return 3 * x + 1; }, 2), 22);
  int calls = 0;
  const auto count = [&] { ++calls; };
  const FunctionRef<void()> ref = count;
  ref();
  ref();
  EXPECT_EQ(calls, 2);
}

TEST(FunctionRef, SeesTheCallablesCurrentState) {
  struct Counter {
    int step = 1;
    int operator()(int x) const { return x + step; }
  } counter;
  const FunctionRef<int(int)> ref = counter;
  counter.step = 10;
  EXPECT_EQ(ref(5), 15);
}

}  // namespace
}  // namespace fdem
