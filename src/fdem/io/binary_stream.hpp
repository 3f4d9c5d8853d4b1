#pragma once
/// \file The byte layout of a checkpoint's payload: values and arrays
/// appended in order, and read back in the same order with every length
/// checked.
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace fdem {

/// Appends values to a byte sequence in the machine's native layout. A
/// checkpoint is read back by the same build on the same kind of machine;
/// the file's magic number (checkpoint.hpp) catches another byte order.
class BinaryWriter {
 public:
  /// One trivially copyable value (a number, a POD struct).
  template <typename T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  /// An array: its length, then its elements.
  template <typename T>
  void put(const std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    put(uint64_t(values.size()));
    append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  }
  /// A string: its length, then its characters.
  void put(const std::string& text) {
    put(uint64_t(text.size()));
    append(text.data(), text.size());
  }
  /// Everything written so far, in order, in pieces of kPieceBytes but the
  /// last: a large payload (a checkpoint's) goes to its file piece by piece
  /// and never needs one buffer of its size, nor the copy of a growing one.
  const std::vector<std::string>& pieces() const { return pieces_; }
  /// Everything written so far, in one string (a copy).
  std::string bytes() const;
  /// Bytes written so far.
  std::size_t size() const { return size_; }

  static constexpr std::size_t kPieceBytes = std::size_t(1) << 20;

 private:
  void append(const char* data, std::size_t n);

  std::vector<std::string> pieces_;
  std::size_t size_ = 0;
};

/// Reads what a BinaryWriter wrote. Every read checks that the bytes are
/// there, and a failure throws InputError "<source>: <what>", so a payload
/// that does not fit the case is refused, never half-loaded silently.
class BinaryReader {
 public:
  /// Reads `bytes`, which must outlive the reader; `source` names the file.
  BinaryReader(std::string_view bytes, std::string source);

  /// One value.
  template <typename T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    std::memcpy(&value, take(sizeof value), sizeof value);
    return value;
  }
  /// An array of any length into `values`.
  template <typename T>
  void get(std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    const uint64_t n = get<uint64_t>();
    if (n > (bytes_.size() - at_) / sizeof(T)) fail("an array is longer than the rest of the file");
    values.resize(std::size_t(n));
    if (n > 0) std::memcpy(values.data(), take(std::size_t(n) * sizeof(T)), n * sizeof(T));
  }
  /// An array that must hold `expected` elements; `what` names it in the
  /// message otherwise.
  template <typename T>
  void get(std::vector<T>& values, std::size_t expected, const char* what) {
    get(values);
    if (values.size() != expected) mismatch(what, values.size(), expected);
  }
  /// A string.
  std::string get_string();
  /// A count that must equal `expected`; `what` names it.
  void expect(uint64_t expected, const char* what);
  /// Throws unless every byte has been read.
  void finish() const;
  /// Throws InputError "<source>: <what>".
  [[noreturn]] void fail(const std::string& what) const;

 private:
  const char* take(std::size_t n);
  [[noreturn]] void mismatch(const char* what, std::size_t got, std::size_t expected) const;

  std::string_view bytes_;
  std::size_t at_ = 0;
  std::string source_;
};

}  // namespace fdem
