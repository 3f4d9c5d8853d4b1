#pragma once
/// \file The checkpoint file: a run's complete state, with a format
/// version, the fingerprint of its case and a checksum.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fdem/io/binary_stream.hpp"

namespace fdem {

/// Version of the checkpoint layout; a file of another version is refused.
inline constexpr uint32_t kCheckpointVersion = 5;

/// A checkpoint as read back: the case fingerprint it was written for and
/// the state (a BinaryWriter's bytes, read with a BinaryReader).
struct Checkpoint {
  uint64_t fingerprint = 0;  ///< checkpoint_fingerprint() of the case
  std::string payload;       ///< the run's state
};

/// The fingerprint of a case: FNV-1a 64 of its case.resolved.toml text,
/// which holds every key after the overrides.
uint64_t checkpoint_fingerprint(const std::string& resolved_toml);

/// Writes `path` atomically (temporary file, fsync, rename): a reader finds
/// the previous checkpoint or this one, whole. Layout, native byte order:
///   "FDEMCKPT" (8 bytes), version (u32), 0 (u32), fingerprint (u64),
///   payload length (u64), payload, FNV-1a 64 of all the preceding bytes (u64).
/// Returns the file's size [bytes]. Throws OutputError naming the file.
std::size_t write_checkpoint(const std::string& path, uint64_t fingerprint,
                             const BinaryWriter& payload);

/// Reads and verifies `path`. Throws InputError naming the file when it
/// cannot be read, is no regular file of at most kMaxCheckpointBytes
/// (input_file.hpp), is not a checkpoint, is truncated or longer than its
/// header says, fails its checksum (a flipped bit), is of another format
/// version, or was written for another case (its fingerprint is not
/// `fingerprint`).
Checkpoint read_checkpoint(const std::string& path, uint64_t fingerprint);

}  // namespace fdem
