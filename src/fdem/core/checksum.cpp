#include "fdem/core/checksum.hpp"

namespace fdem {

// FNV-1a (Fowler, Noll, Vo): for each byte b, h = (h xor b) * p with the
// 64-bit prime p = 2^40 + 2^8 + 0xb3; arithmetic modulo 2^64.
uint64_t fnv1a64(std::string_view bytes, uint64_t hash) {
  constexpr uint64_t prime = 0x100000001b3ULL;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= prime;
  }
  return hash;
}

}  // namespace fdem
