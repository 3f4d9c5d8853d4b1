#include "fdem/io/binary_stream.hpp"

#include <algorithm>

#include "fdem/core/error.hpp"

namespace fdem {

void BinaryWriter::append(const char* data, std::size_t n) {
  size_ += n;
  while (n > 0) {
    // The first piece grows as a string does, so that a small writer stays
    // small; the next ones are reserved whole.
    if (pieces_.empty()) pieces_.emplace_back();
    if (pieces_.back().size() == kPieceBytes) pieces_.emplace_back().reserve(kPieceBytes);
    std::string& piece = pieces_.back();
    const std::size_t take = std::min(n, kPieceBytes - piece.size());
    piece.append(data, take);
    data += take;
    n -= take;
  }
}

std::string BinaryWriter::bytes() const {
  std::string all;
  all.reserve(size_);
  for (const std::string& piece : pieces_) all += piece;
  return all;
}

BinaryReader::BinaryReader(std::string_view bytes, std::string source)
    : bytes_(bytes), source_(std::move(source)) {}

const char* BinaryReader::take(std::size_t n) {
  if (n > bytes_.size() - at_) fail("ends before its last value");
  const char* p = bytes_.data() + at_;
  at_ += n;
  return p;
}

std::string BinaryReader::get_string() {
  const uint64_t n = get<uint64_t>();
  if (n > bytes_.size() - at_) fail("a string is longer than the rest of the file");
  return std::string(take(std::size_t(n)), std::size_t(n));
}

void BinaryReader::expect(uint64_t expected, const char* what) {
  const uint64_t got = get<uint64_t>();
  if (got != expected) mismatch(what, std::size_t(got), std::size_t(expected));
}

void BinaryReader::finish() const {
  if (at_ != bytes_.size()) fail("holds more data than this case's state");
}

void BinaryReader::fail(const std::string& what) const { throw InputError(source_ + ": " + what); }

void BinaryReader::mismatch(const char* what, std::size_t got, std::size_t expected) const {
  fail(std::string("holds ") + std::to_string(got) + " " + what + " where this case has " +
       std::to_string(expected));
}

}  // namespace fdem
