#pragma once
// Asserting on bad input: the error type and that its message names the key.
#include <gtest/gtest.h>

#include <string>

#include "fdem/core/error.hpp"

namespace fdem::test {

/// Expects `f` to throw InputError whose message contains `text`.
template <class F>
void expect_input_error(F f, const std::string& text) {
  try {
    f();
    ADD_FAILURE() << "no InputError; expected one mentioning '" << text << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

}  // namespace fdem::test
