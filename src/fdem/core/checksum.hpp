#pragma once
/// \file FNV-1a, the 64-bit checksum of checkpoints and case fingerprints.
#include <cstdint>
#include <string_view>

namespace fdem {

/// The FNV-1a 64 hash of `bytes`, continuing from `hash` (start from the
/// default, the FNV offset basis, for a fresh hash). Not cryptographic: it
/// detects truncation and flipped bits, not deliberate forgery.
uint64_t fnv1a64(std::string_view bytes, uint64_t hash = 0xcbf29ce484222325ULL);

}  // namespace fdem
